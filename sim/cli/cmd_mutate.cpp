// brdfsim mutate: the quick RTL suite graded by mutation (sim/flow/mutate.hpp).
#include <iostream>

#include "sim/cli/command.hpp"
#include "sim/flow/mutate.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

Runner add_mutate(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "mutate",
      "Grades the quick RTL suite by mutation, as MCY does: Yosys lists N mutations of the "
      "configuration's flattened brdf_unit and builds one netlist holding them all behind mutsel; "
      "each mutant streams the regression's vector sets against the golden model. A survivor is "
      "equivalent when the exhaustive sweep and a long back-pressure stream find no difference, "
      "otherwise a test gap. Writes OUT/mutation.json and OUT/mutation.txt (the netlist and its "
      "build in OUT/work). score = killed / (mutants - equivalent). Exits 1 when there is a test "
      "gap.");
  auto o = std::make_shared<sim::mutate::Options>();
  auto arch_name = std::make_shared<std::string>("paper");
  add_arch_option(sub, *arch_name, "Configuration")->capture_default_str();
  sub->add_option("--mutants", o->mutants, "How many mutations")
      ->capture_default_str()
      ->check(CLI::Range(1, 4000));
  sub->add_option("--seed", o->seed, "Seed of Yosys' choice of mutations")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 30));
  sub->add_option("--out", o->out, "Output directory")->required();
  sub->add_option("--threads", o->threads, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag(
      "--no-classify", [o](std::int64_t) { o->classify = false; },
      "Leave survivors unclassified (no exhaustive sweeps)");
  sub->add_flag("--resume", o->resume,
                "Reuse the verdicts of survivors an interrupted run into the same --out already "
                "classified (OUT/work/verdicts, kept only for the same netlist); after a change to "
                "a golden model, use a new --out");
  return [o, arch_name] {
    o->arch = &arch_option(*arch_name);
    util::ensure_dir(o->out);
    util::check_writable(o->out + "/mutation.json");
    const auto r = sim::mutate::run(
        *o, [](const std::string& line) { std::cerr << "mutate: " << line << "\n"; });
    util::write_file_atomic(o->out + "/mutation.json", sim::mutate::to_json(r));
    const std::string table = sim::mutate::to_table(r);
    util::write_file_atomic(o->out + "/mutation.txt", table);
    std::cout << table << "report: " << o->out << "/mutation.json, mutation.txt\n";
    return r.test_gaps > 0 ? 1 : 0;
  };
}

}  // namespace brdf::cli
