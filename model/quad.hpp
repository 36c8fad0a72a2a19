// A function by per-segment quadratics, the one quadratic interpolator of the golden models
// (rtl/common/brdf_interp.sv on a {c2, c1, c0} table, bit for bit): correct's g(x) and its exp2.
//
// Segment i of 2^bits covers [lo + i h, lo + (i + 1) h); r = 0..2^rest - 1 is the position in it,
// u = r / 2^rest. With c0, c1, c2 >= 0 at Q.frac (the fitted f on the segment is
// c0 + c1 u + c2 u^2):
//   inner = c1 + round(c2 r / 2^rest),  value = c0 + round(inner r / 2^rest).
// The fit interpolates f at the three Chebyshev nodes of the segment, near minimax for a smooth
// f: |f - p| <= h^3 max|f'''| / 192 on the segment (the nodes' product is at most 1/32 in u).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fixed.hpp"

namespace brdf::arch {

struct QuadTable {
  int bits = 0;                          ///< index bits: 2^bits segments
  int rest = 0;                          ///< bits of the position inside a segment
  int frac = 0;                          ///< fraction bits of the coefficients and of the value
  std::vector<std::int64_t> c0, c1, c2;  ///< per segment, unsigned
  int c0_w = 0, c1_w = 0, c2_w = 0;      ///< their widths
  /// Bound on |value - f| over every position, in units of 2^-frac: the interpolation bound
  /// plus the rounding of the three coefficients and of the two products.
  double bound = 0;
  std::int64_t table_bits() const { return (std::int64_t{1} << bits) * (c0_w + c1_w + c2_w); }
};

/// f on [lo, lo + 2^bits h) with `d3`, an upper bound of |f'''| on [a, b]. Throws
/// std::invalid_argument (naming `what`) when a coefficient comes out negative.
QuadTable quad_fit(const std::function<long double(long double)>& f,
                   const std::function<long double(long double, long double)>& d3, long double lo,
                   long double h, int bits, int rest, int frac, const std::string& what);

/// The interpolated value of segment i at position r, Q.frac.
inline std::int64_t quad_eval(const QuadTable& t, std::size_t i, std::int64_t r) {
  const std::int64_t inner = t.c1[i] + round_shift(t.c2[i] * r, t.rest);
  return t.c0[i] + round_shift(inner * r, t.rest);
}

}  // namespace brdf::arch
