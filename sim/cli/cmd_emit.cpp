// brdfsim emit: one configuration's RTL as self-contained IP (sim/flow/emit.hpp).
#include <iostream>

#include "sim/cli/command.hpp"
#include "sim/flow/emit.hpp"

namespace brdf::cli {

Runner add_emit(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "emit",
      "Writes one configuration's RTL as self-contained IP into --out: only the modules and tables "
      "it "
      "elaborates (brdf.f lists them, paths relative to the folder), brdf_unit with the "
      "configuration's "
      "parameters as defaults and a header of its ports, formats, latency and II, the lint "
      "waivers, "
      "README.md, a vector file with the golden outputs and the self-checking test bench "
      "tb_brdf_unit.sv (prints PASS or FAIL). Needs yosys. Vectors: " +
          sim::emit::vector_rule() + ".");
  auto arch = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  add_arch_option(sub, *arch, "The configuration")->required();
  sub->add_option("--out", *out,
                  "Folder to write (new, empty, or an earlier emit's, which is replaced)")
      ->required();
  return [arch, out] {
    const arch::Config& a = arch_option(*arch);
    const sim::emit::Result r = sim::emit::emit_ip(a, *out);
    std::cout << "emit: " << a.name << " into " << r.dir << " (" << r.vectors
              << " vectors; modules:";
    for (const std::string& m : r.modules) std::cout << " " << m;
    std::cout << ")\n";
    for (const sim::emit::EmittedFile& f : r.files)
      std::cout << "  " << f.bytes << "\t" << f.path << "\n";
    return 0;
  };
}

}  // namespace brdf::cli
