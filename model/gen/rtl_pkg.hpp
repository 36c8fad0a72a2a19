// Generator of rtl/common/brdf_pkg.sv: the formats, widths, constants, port types and
// architecture ids of the RTL, from the model (the RTL never restates a number by hand).
#pragma once

#include <string>

namespace brdf::gen {

/// The text of rtl/common/brdf_pkg.sv.
std::string rtl_package();

}  // namespace brdf::gen
