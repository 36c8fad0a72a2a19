// brdfsim gen-rtl: writes the generated RTL (package and ROMs) from the model.
#include <iostream>

#include "model/rtl_gen.hpp"
#include "sim/cli/command.hpp"
#include "sim/cli/io.hpp"

namespace brdf::cli {

Runner add_gen_rtl(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-rtl", "Write rtl/brdf_pkg.sv, rtl/brdf_acos_rom.sv and rtl/brdf_bcoef_rom.sv from the model");
  auto dir = std::make_shared<std::string>("rtl");
  sub->add_option("--out", *dir, "Directory to write into")->capture_default_str();
  return [dir] {
    ensure_dir(*dir);
    for (const auto& [name, text] : generate_rtl_sources()) {
      write_file_atomic(*dir + "/" + name, text);
      std::cerr << "gen-rtl: wrote " << *dir << "/" << name << "\n";
    }
    return 0;
  };
}

}  // namespace brdf::cli
