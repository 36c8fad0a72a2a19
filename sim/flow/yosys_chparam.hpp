// The one piece of a Yosys script that the trade-off, formal and mutate flows share: a
// configuration's parameters set on its top, after its sources are read.
#pragma once

#include <string>

#include "model/arch.hpp"

namespace brdf::sim {

/// "chparam -set Arch 2 -set CosWidth 16 brdf_unit; ": the parameters of `a` on its top.
inline std::string yosys_chparam(const arch::ArchInfo& a) {
  std::string s = "chparam";
  for (const auto& [k, v] : a.params) s += " -set " + k + " " + std::to_string(v);
  return s + " " + a.top + "; ";
}

}  // namespace brdf::sim
