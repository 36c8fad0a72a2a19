// Writes the generated part of rtl/: the package of formats and widths, and the two ROMs.
// The RTL never restates a width or a table value by hand; tests/rtl/test_rtl_tables.cpp
// regenerates these files and fails on any difference with the committed ones.
#pragma once

#include <map>
#include <string>

namespace brdf {

/// File name -> contents, for brdf_pkg.sv, brdf_acos_rom.sv and brdf_bcoef_rom.sv.
std::map<std::string, std::string> generate_rtl_sources();

}  // namespace brdf
