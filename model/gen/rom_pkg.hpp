// Generator of rtl/common/brdf_rom_pkg.sv: every table of every architecture as data, each
// distinct table once, for the one ROM primitive rtl/common/brdf_rom.sv.
#pragma once

#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf::gen {

/// The text of rtl/common/brdf_rom_pkg.sv: the tables of every configuration of the manifest.
std::string rom_package();
/// The same package holding only the tables of `configs` (an on-demand model, emitted IP).
std::string rom_package(const std::vector<const arch::Config*>& configs);

}  // namespace brdf::gen
