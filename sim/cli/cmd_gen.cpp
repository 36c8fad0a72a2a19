// brdfsim gen [--check]: every generated file of the repository (model/gen/generated.hpp lists
// them) written, or compared with a fresh generation. The older commands gen-rtl, gen-btable,
// gen-arch-rtl and gen-fit-tables stay as names for a subset of it, with their options.
#include <filesystem>
#include <iostream>

#include "model/gen/generated.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/fs.hpp"

namespace brdf::cli {
namespace {

namespace fs = std::filesystem;

// Writes the generated files whose path starts with one of `prefixes` (all when empty) into
// `root`, or, with `into` set, under their file names into that directory, or, with `file` set,
// the one selected file as `file`.
int write_generated(const std::string& root, const std::vector<std::string>& prefixes,
                    const std::string& into, bool fast, unsigned threads, const char* cmd,
                    const std::string& file = "") {
  for (const gen::GeneratedFile& g : gen::generated_files()) {
    bool wanted = prefixes.empty();
    for (const auto& p : prefixes) wanted = wanted || g.path.compare(0, p.size(), p) == 0;
    if (!wanted || (fast && g.slow)) continue;
    std::string path =
        into.empty() ? root + "/" + g.path : into + "/" + fs::path(g.path).filename().string();
    if (!file.empty()) path = file;
    const std::string dir = fs::path(path).parent_path().string();
    if (!dir.empty()) util::ensure_dir(dir);
    util::check_writable(path);
    if (g.slow) std::cerr << cmd << ": solving " << g.from << "...\n";
    util::write_file_atomic(path, g.text(threads));
    std::cerr << cmd << ": wrote " << path << "\n";
  }
  return 0;
}

int check_generated(const std::string& root, bool fast, unsigned threads) {
  const gen::CheckResult r = gen::check(root, fast, threads);
  for (const auto& f : r.differ) std::cout << "differs: " << f << "\n";
  for (const auto& f : r.orphans) std::cout << "orphan: " << f << "\n";
  for (const auto& f : r.skipped) std::cout << "skipped (--fast): " << f << "\n";
  std::cout << "gen --check: " << gen::generated_files().size() - r.skipped.size()
            << " generated files " << (r.ok() ? "match" : "do not match") << ", "
            << r.orphans.size() << " orphans\n";
  if (!r.ok())
    std::cout << "run `brdfsim gen --root " << root
              << "` to regenerate; remove or list the orphans\n";
  return r.ok() ? 0 : 1;
}

}  // namespace

Runner add_gen(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen",
      "Write every generated file (rtl/common/brdf_pkg.sv, rtl/common/brdf_rom_pkg.sv, the "
      "model/*.inc fit caches); --check compares them with a fresh generation and looks for "
      "orphans instead, and exits 1 on any difference");
  struct Opts {
    std::string root = ".";
    bool check = false, fast = false;
    unsigned threads = 0;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("--root", o->root, "Repository root")->capture_default_str();
  sub->add_flag("--check", o->check,
                "Compare instead of writing; exit 1 on a difference or an orphan");
  sub->add_flag("--fast", o->fast, "Leave out the fits (model/*.inc: seconds to minutes to solve)");
  sub->add_option("--threads", o->threads,
                  "Threads for the fits (0: all cores); the result does not depend on it")
      ->capture_default_str();
  return [o] {
    if (!fs::is_directory(o->root + "/rtl") || !fs::is_directory(o->root + "/model")) {
      throw InputError("--root " + o->root + ": not a brdfsim tree (no rtl/ and model/)");
    }
    if (o->check) return check_generated(o->root, o->fast, o->threads);
    return write_generated(o->root, {}, "", o->fast, o->threads, "gen");
  };
}

Runner add_gen_rtl(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-rtl",
      "Write rtl/common/brdf_pkg.sv and brdf_rom_pkg.sv from the model (part of `brdfsim gen`)");
  auto dir = std::make_shared<std::string>("rtl/common");
  sub->add_option("--out", *dir, "Directory to write into")->capture_default_str();
  return [dir] { return write_generated(".", {"rtl/"}, *dir, false, 0, "gen-rtl"); };
}

Runner add_gen_arch_rtl(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-arch-rtl",
      "Write the tables of every architecture, rtl/common/brdf_rom_pkg.sv, into DIR "
      "(part of `brdfsim gen`)");
  auto dir = std::make_shared<std::string>("rtl/common");
  sub->add_option("--dir", *dir, "Output directory")->capture_default_str();
  return [dir] {
    return write_generated(".", {"rtl/common/brdf_rom_pkg.sv"}, *dir, false, 0, "gen-arch-rtl");
  };
}

Runner add_gen_btable(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-btable",
      "Solve b(n) for n = 1..1000 and write model/b_table.inc (part of `brdfsim gen`)");
  auto path = std::make_shared<std::string>("model/b_table.inc");
  sub->add_option("--out", *path, "File to write")->capture_default_str();
  return [path] {
    return write_generated(".", {"model/b_table.inc"}, "", false, 0, "gen-btable", *path);
  };
}

Runner add_gen_fit_tables(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "gen-fit-tables",
      "Fit minimax's A, B, C and segmented's join psi1 for n = 1..1000 and write "
      "DIR/mmx_table.inc and DIR/seg_table.inc (part of `brdfsim gen`)");
  auto dir = std::make_shared<std::string>("model");
  auto threads = std::make_shared<unsigned>(0);
  sub->add_option("--dir", *dir, "Output directory")->capture_default_str();
  sub->add_option("--threads", *threads, "Threads (0: all cores); the result does not depend on it")
      ->capture_default_str();
  return [dir, threads] {
    return write_generated(".", {"model/mmx_table.inc", "model/seg_table.inc"}, *dir, false,
                           *threads, "gen-fit-tables");
  };
}

}  // namespace brdf::cli
