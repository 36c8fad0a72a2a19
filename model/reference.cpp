#include "reference.hpp"

#include <cmath>

#include "formats.hpp"

namespace brdf {

double ref_t(std::int32_t cos_code) {
  if (cos_code <= 0) return 0.0;
  if (cos_code >= kCosOne) return 1.0;
  return static_cast<double>(cos_code) / static_cast<double>(kCosOne);
}

double ref_pow(double t, int n) {
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return 1.0;
  // n*log2(t) < -1000 means the result is below 2^-1000: return 0 before pow can go denormal.
  if (static_cast<double>(n) * std::log2(t) < -1000.0) return 0.0;
  return std::pow(t, n);
}

}  // namespace brdf
