// Generator of rtl/common/brdf_rom_pkg.sv: every table of every architecture as data, each
// distinct table once, for the one ROM primitive rtl/common/brdf_rom.sv.
#pragma once

#include <string>

namespace brdf::gen {

/// The text of rtl/common/brdf_rom_pkg.sv.
std::string rom_package();

}  // namespace brdf::gen
