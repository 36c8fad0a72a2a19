#include "sim/models/config_rtl.hpp"

#include <filesystem>

#include "model/gen/generated.hpp"
#include "model/gen/rom_pkg.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"

#ifndef BRDF_SOURCE_DIR
#error "BRDF_SOURCE_DIR: the source tree the RTL is read from"
#endif

namespace brdf::sim {

std::string rtl_dir() { return std::string(BRDF_SOURCE_DIR) + "/rtl"; }

std::vector<std::string> rtl_paths(const std::string& rtl) {
  const std::string root = rtl + "/..";
  std::vector<std::string> files = gen::rtl_file_list(root);
  if (files.empty()) throw InputError("cannot read the RTL file list " + rtl + "/brdf.f");
  for (auto& f : files) f = root + "/" + f;
  return files;
}

std::vector<SourceFile> config_rtl(const arch::Config& a) {
  const std::string root = std::string(BRDF_SOURCE_DIR);
  const std::vector<std::string> list = gen::rtl_file_list(root);
  if (list.empty()) throw InputError("cannot read the RTL file list " + rtl_dir() + "/brdf.f");
  std::vector<SourceFile> out;
  for (const std::string& rel : list) {  // "rtl/common/brdf_pkg.sv"
    const std::string path = rel.substr(4);
    out.push_back({path, path == "common/brdf_rom_pkg.sv" ? gen::rom_package({&a})
                                                          : util::read_file(root + "/" + rel)});
  }
  return out;
}

std::vector<SourceFile> tool_rtl(const arch::Config& a) {
  std::vector<const arch::Config*> tables;
  for (const arch::Config& m : arch::all()) tables.push_back(&m);
  if (!a.in_manifest) tables.push_back(&a);
  std::vector<SourceFile> files = config_rtl(a);
  for (SourceFile& f : files) {
    if (f.path == "common/brdf_rom_pkg.sv") f.text = gen::rom_package(tables);
  }
  return files;
}

SourceFile rtl_waivers() {
  return {"lint/waivers.vlt", util::read_file(rtl_dir() + "/lint/waivers.vlt")};
}

std::vector<std::string> write_sources(const std::vector<SourceFile>& files,
                                       const std::string& dir) {
  std::vector<std::string> paths;
  for (const SourceFile& f : files) {
    const std::string p = dir + "/" + f.path;
    util::ensure_dir(std::filesystem::path(p).parent_path().string());
    util::write_file_atomic(p, f.text);
    paths.push_back(p);
  }
  return paths;
}

}  // namespace brdf::sim
