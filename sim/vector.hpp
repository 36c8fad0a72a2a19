// One input of the unit, as raw codes: what the harness streams and `brdfsim eval` parses.
// Apart from sim/harness.hpp so that parsers (and their fuzzers) need no Verilated headers.
#pragma once

#include <cstdint>

namespace brdf::sim {

struct Vector {
  std::int32_t cos_code;
  std::uint32_t n_code;
};

}  // namespace brdf::sim
