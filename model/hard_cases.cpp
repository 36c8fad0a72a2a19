#include "hard_cases.hpp"

#include <cmath>

#include "core_spec.hpp"
#include "paper_fit.hpp"

namespace brdf {
namespace {
constexpr double kFrontEndErrorRad = 3e-5;  // measured bound, tests/model/test_golden.cpp

struct QuantisedParabola {
  double a, b, c;
};
QuantisedParabola quantised(int n) {
  const int i = b_interval(n);
  const double one = static_cast<double>(pow2(kCoefFrac));
  return {static_cast<double>(spec::kA1 * n + spec::kA0) / one,
          static_cast<double>(spec::kBSlope[i] * n + spec::kBIcpt[i]) / one,
          static_cast<double>(spec::kC) / one};
}
}  // namespace

std::vector<std::uint32_t> hard_n_codes() {
  std::vector<std::uint32_t> v = {0, 1, 31, 32, 63, 64, 255, 256, 1000};
  for (std::uint32_t n = kNMax + 1; n < kNCodes; ++n) v.push_back(n);
  return v;
}

std::vector<std::int32_t> cos_corner_codes() {
  return {kCosMinCode, -kCosOne, -1, 0, 1, kCosOne - 1, kCosOne, kCosOne + 1, kCosMaxCode};
}

RootCodes root_codes(int n) {
  const QuantisedParabola q = quantised(n);
  // a < 0 < c: one positive root; the form below does not cancel (b < 0).
  const double psi = 2 * q.c / (-q.b + std::sqrt(q.b * q.b - 4 * q.a * q.c));
  const auto code = static_cast<std::int32_t>(std::floor(std::cos(psi) * kCosOne));
  return {psi, code};
}

double root_tolerance_rad(int n) {
  const QuantisedParabola q = quantised(n);
  const double slope = std::fabs(2 * q.a * root_codes(n).psi + q.b);
  return kFrontEndErrorRad + 1.0 / (kOutOne * slope);
}

}  // namespace brdf
