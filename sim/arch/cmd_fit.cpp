// brdfsim gen-fit-tables: rerun the offline fits of minimax and segmented (model/fit_search.cpp)
// and write model/mmx_table.inc and model/seg_table.inc, which the golden models read.
#include <iostream>

#include "model/fit_search.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {

Runner add_gen_fit_tables(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-fit-tables",
      "Fit minimax's A, B, C and segmented's join psi1 for n = 1..1000 and write DIR/mmx_table.inc "
      "and DIR/seg_table.inc (then run gen-arch-rtl for the ROMs); tests/arch checks them.");
  auto dir = std::make_shared<std::string>("model");
  auto threads = std::make_shared<unsigned>(0);
  sub->add_option("--dir", *dir, "Output directory")->capture_default_str();
  sub->add_option("--threads", *threads, "Threads (0: all cores); the result does not depend on it")
      ->capture_default_str();
  return [dir, threads] {
    util::ensure_dir(*dir);
    const std::pair<const char*, std::string (*)(unsigned)> tables[] = {
        {"mmx_table.inc", &arch::mmx_table_source}, {"seg_table.inc", &arch::seg_table_source}};
    for (const auto& [name, source] : tables) {
      const std::string path = *dir + "/" + name;
      util::check_writable(path);
      std::cerr << "gen-fit-tables: fitting " << name << "...\n";
      util::write_file_atomic(path, source(*threads));
      std::cerr << "gen-fit-tables: wrote " << path << "\n";
    }
    return 0;
  };
}

}  // namespace brdf::cli
