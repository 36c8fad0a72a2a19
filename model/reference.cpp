#include "reference.hpp"

#include <algorithm>
#include <cmath>

#include "formats.hpp"

namespace brdf {

double ref_t(std::int32_t cos_code) { return ref_t_q(cos_code, kCos.frac); }

double ref_t_q(double code, int frac) {
  // Scaling by a power of two is exact, so this is code / 2^frac rounded once, clamped.
  return std::clamp(std::ldexp(code, -frac), 0.0, 1.0);
}

double ref_pow(double t, int n) {
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return 1.0;
  // n*log2(t) < -1000 means the result is below 2^-1000: return 0 before pow can go denormal.
  if (static_cast<double>(n) * std::log2(t) < -1000.0) return 0.0;
  return std::pow(t, n);
}

}  // namespace brdf
