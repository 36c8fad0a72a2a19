// brdfsim gen-rtl and gen-btable: write the generated files (RTL package and ROMs, the b(n)
// table) from the model; tests regenerate both and fail on any difference.
#include <iostream>

#include "model/coeff_table.hpp"
#include "model/rtl_gen.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

Runner add_gen_rtl(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-rtl", "Write rtl/brdf_pkg.sv, rtl/brdf_acos_rom.sv and rtl/brdf_bcoef_rom.sv from the model");
  auto dir = std::make_shared<std::string>("rtl");
  sub->add_option("--out", *dir, "Directory to write into")->capture_default_str();
  return [dir] {
    util::ensure_dir(*dir);
    for (const auto& [name, text] : generate_rtl_sources()) {
      util::write_file_atomic(*dir + "/" + name, text);
      std::cerr << "gen-rtl: wrote " << *dir << "/" << name << "\n";
    }
    return 0;
  };
}

Runner add_gen_btable(CLI::App& app) {
  auto* sub = app.add_subcommand("gen-btable",
                                 "Solve b(n) for n = 1..1000 and write model/b_table.inc");
  auto path = std::make_shared<std::string>("model/b_table.inc");
  sub->add_option("--out", *path, "File to write")->capture_default_str();
  return [path] {
    util::check_writable(*path);
    std::cerr << "gen-btable: solving b(n) for 1000 n...\n";
    util::write_file_atomic(*path, b_table_source());
    std::cerr << "gen-btable: wrote " << *path << "\n";
    return 0;
  };
}

}  // namespace brdf::cli
