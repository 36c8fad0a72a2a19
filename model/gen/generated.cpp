#include "model/gen/generated.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/coeff_table.hpp"
#include "model/analysis/fit_search.hpp"
#include "model/gen/rom_pkg.hpp"
#include "model/gen/rtl_pkg.hpp"

namespace brdf::gen {
namespace fs = std::filesystem;

const std::vector<GeneratedFile>& generated_files() {
  static const std::vector<GeneratedFile> v = {
      {"model/b_table.inc", "b(n) solved for n = 1..1000 (model/coeff_table.cpp)",
       [](unsigned t) { return b_table_source(t); }, true},
      {"model/mmx_table.inc", "the minimax fits (model/analysis/fit_search.cpp)",
       [](unsigned t) { return arch::mmx_table_source(t); }, true},
      {"model/seg_table.inc", "the segmented joins (model/analysis/fit_search.cpp)",
       [](unsigned t) { return arch::seg_table_source(t); }, true},
      {"rtl/common/brdf_pkg.sv", "the formats (model/gen/rtl_pkg.cpp)",
       [](unsigned) { return rtl_package(); }},
      {"rtl/common/brdf_rom_pkg.sv", "the golden models' tables (model/gen/rom_pkg.cpp)",
       [](unsigned) { return rom_package(); }},
  };
  return v;
}

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::set<std::string> listed(const fs::path& root) {
  const std::vector<std::string> v = rtl_file_list(root.string());
  return {v.begin(), v.end()};
}

// Files under rtl/ and model/*.inc that are neither generated nor in `listed` (rtl/brdf.f).
std::vector<std::string> orphans(const fs::path& root, const std::set<std::string>& listed) {
  std::set<std::string> known = listed;
  for (const GeneratedFile& g : generated_files()) known.insert(g.path);
  known.insert("rtl/brdf.f");
  known.insert("rtl/lint/waivers.vlt");
  std::vector<std::string> out;
  auto scan = [&](const fs::path& dir, const std::string& ext) {
    if (!fs::exists(root / dir)) return;
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      if (!e.is_regular_file()) continue;
      const std::string rel = fs::relative(e.path(), root).generic_string();
      if ((ext.empty() || e.path().extension() == ext) && !known.count(rel)) out.push_back(rel);
    }
  };
  scan("rtl", "");
  scan("model", ".inc");
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::string> rtl_file_list(const std::string& root) {
  std::vector<std::string> out;
  std::istringstream in(read(fs::path(root) / "rtl/brdf.f"));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') out.push_back("rtl/" + line);
  }
  return out;
}

CheckResult check(const std::string& root, bool fast, unsigned threads) {
  CheckResult r;
  for (const GeneratedFile& g : generated_files()) {
    if (fast && g.slow) {
      r.skipped.push_back(g.path);
      continue;
    }
    if (read(fs::path(root) / g.path) != g.text(threads)) r.differ.push_back(g.path);
  }
  const std::set<std::string> in_list = listed(root);
  r.orphans = orphans(root, in_list);
  // A listed source that does not exist is an error of the list, reported with the orphans.
  for (const std::string& f : in_list) {
    if (!fs::exists(fs::path(root) / f))
      r.orphans.push_back(f + " (listed in rtl/brdf.f, missing)");
  }
  return r;
}

}  // namespace brdf::gen
