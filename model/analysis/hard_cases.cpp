#include "hard_cases.hpp"

#include <cmath>

#include "model/core_spec.hpp"
#include "model/paper_fit.hpp"

namespace brdf {
namespace {
constexpr double kFrontEndErrorRad = 3e-5;  // measured bound, tests/model/test_golden.cpp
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
  const Quadratic q = spec::paper_coef(n).real();
  // A < 0 < C: one positive root; the form below does not cancel (B < 0).
  const double psi = 2 * q.C / (-q.B + std::sqrt(q.B * q.B - 4 * q.A * q.C));
  const auto code = static_cast<std::int32_t>(std::floor(std::cos(psi) * kCosOne));
  return {psi, code};
}

double root_tolerance_rad(int n) {
  const Quadratic q = spec::paper_coef(n).real();
  const double slope = std::fabs(2 * q.A * root_codes(n).psi + q.B);
  return kFrontEndErrorRad + 1.0 / (kOutOne * slope);
}

}  // namespace brdf
