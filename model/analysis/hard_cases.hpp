// The unit's hard inputs, shared by the golden-model and RTL tests and by the border report:
// the n codes at the clamps and the B(n) borders, the listed cos corners, and the cos codes
// around the root of each n's quantised parabola.
#pragma once

#include <cstdint>
#include <vector>

namespace brdf {

/// 0, 1, both sides of each B(n) border (31/32, 63/64, 255/256), 1000 and 1001..1023.
std::vector<std::uint32_t> hard_n_codes();

/// The cos corners that hold for every n: the most negative code, -1.0, -1 LSB, 0, the smallest
/// positive code, just below 1.0, 1.0, one above 1.0 and the largest code.
std::vector<std::int32_t> cos_corner_codes();

/// The positive root of the parabola the RTL evaluates for legal n, with A, B and C exactly as
/// quantised in model/core_spec.hpp, in the exact angle; and `code`, the largest cos code whose
/// exact angle acos(code / 2^14) is at or past it (code + 1 is the first one before it).
struct RootCodes {
  double psi;
  std::int32_t code;
};
RootCodes root_codes(int n);

/// How far (rad) the output's zero crossing may sit from the root: the front end's psi error
/// bound (3e-5 rad) plus one output LSB turned into an angle by the parabola's slope there.
double root_tolerance_rad(int n);

}  // namespace brdf
