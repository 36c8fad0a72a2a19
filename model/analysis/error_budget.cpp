#include "error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include "model/acos_frontend.hpp"
#include "model/core_spec.hpp"
#include "model/golden.hpp"
#include "model/reference.hpp"

namespace brdf {
namespace {

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

void take(StageError& s, double err, int n, int code) {
  if (err > s.max_abs) s = {err, n, code};
}

void join(StageError& into, const StageError& o) {
  // Ties go to the smaller n, so the result does not depend on thread timing.
  if (o.max_abs > into.max_abs || (o.max_abs == into.max_abs && o.at_n < into.at_n)) into = o;
}

}  // namespace

ErrorBudget measure_error_budget(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Exact and fixed-point angles of every code, shared by all n.
  std::vector<double> psi_exact(kCosOne + 1), psi_fx(kCosOne + 1);
  ErrorBudget total{};
  for (int c = 1; c <= kCosOne; ++c) {
    psi_exact[c] = std::acos(ref_t(c));
    psi_fx[c] = decode(psi_of_cos(c), kPsi);
    const double e = std::fabs(psi_fx[c] - psi_exact[c]);
    if (e > total.psi_max_abs_rad) total.psi_max_abs_rad = e, total.psi_at_code = c;
  }
  std::mutex mu;
  auto work = [&](unsigned tid) {
    ErrorBudget b{};
    for (int n = kNMin + static_cast<int>(tid); n <= kNMax; n += static_cast<int>(threads)) {
      const Quadratic exact = paper_coeffs(n);
      const Quadratic quant = spec::paper_coef(n).real();
      for (int c = 1; c <= kCosOne; ++c) {
        const double ref = ref_pow(ref_t(c), n);
        const double y0 = clamp01(exact.at(psi_exact[c]));
        const double y1 = clamp01(exact.at(psi_fx[c]));
        const double y2 = clamp01(quant.at(psi_fx[c]));
        const double y3 = decode(eval(c, static_cast<std::uint32_t>(n)).spec, kOut);
        take(b.model, std::fabs(y0 - ref), n, c);
        take(b.front_end, std::fabs(y1 - y0), n, c);
        take(b.coeffs, std::fabs(y2 - y1), n, c);
        take(b.rounding, std::fabs(y3 - y2), n, c);
        take(b.total, std::fabs(y3 - ref), n, c);
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    join(total.model, b.model);
    join(total.front_end, b.front_end);
    join(total.coeffs, b.coeffs);
    join(total.rounding, b.rounding);
    join(total.total, b.total);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& t : pool) t.join();
  return total;
}

}  // namespace brdf
