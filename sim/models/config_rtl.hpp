// The RTL of one configuration: rtl/brdf.f's files, read once, with brdf_rom_pkg.sv generated to
// hold that configuration's tables only (model/gen/rom_pkg.hpp). The one reader of the file list
// for the model cache, the trade-off, formal, mutate and emit.
#pragma once

#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::sim {

/// One source file: its path relative to rtl/ ("common/brdf_pkg.sv") and its text.
struct SourceFile {
  std::string path;
  std::string text;
};

/// The repository's rtl/ folder (compiled in: BRDF_SOURCE_DIR).
std::string rtl_dir();

/// The files of `rtl`/brdf.f (this build's rtl_dir(), or another tree: formal's --rtl-dir) as
/// `rtl`/../rtl/<file>, in compile order. Throws InputError naming that brdf.f when it cannot
/// be read.
std::vector<std::string> rtl_paths(const std::string& rtl);

/// rtl/brdf.f's files in compile order, common/brdf_rom_pkg.sv holding `a`'s tables alone.
/// Throws InputError naming rtl/brdf.f when the tree cannot be read.
std::vector<SourceFile> config_rtl(const arch::Config& a);

/// The RTL the Yosys flows read (trade-off, formal, mutate): config_rtl(a) with
/// brdf_rom_pkg.sv holding every manifest configuration's tables, and a's when it is off the
/// manifest. For a manifest configuration that is the committed package byte for byte, so the
/// netlists stay as they were: ABC's result depends on the package's text (a configuration's own
/// package moved lyon from 6,518 to 6,605 generic cells).
std::vector<SourceFile> tool_rtl(const arch::Config& a);

/// rtl/lint/waivers.vlt, the Verilator waivers every build of the RTL reads.
SourceFile rtl_waivers();

/// Writes every file under `dir` (dir/<path>) and returns their paths, in order.
std::vector<std::string> write_sources(const std::vector<SourceFile>& files,
                                       const std::string& dir);

}  // namespace brdf::sim
