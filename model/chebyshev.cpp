#include "chebyshev.hpp"

#include <algorithm>
#include <cmath>

namespace brdf {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kNa = 3;
}  // namespace

double cos_pow(double x, double n) {
  // Below pi/4, 1 - cos x = 2 sin^2(x/2) is computed without cancellation; above it, cos x
  // itself is well conditioned and 1 - 2 sin^2 would cancel instead.
  if (x > 0.7853981633974483) return std::pow(std::cos(x), n);
  const double s = std::sin(0.5 * x);
  return std::exp(n * std::log1p(-2.0 * s * s));
}

ChebTerms cheb_terms(double n, double b) {
  const double a = 0.0;
  double c[3] = {0, 0, 0};
  for (int j = 0; j < 3; ++j) {
    double sum = 0.0;
    for (int k = 1; k <= kNa; ++k) {
      const double node = std::cos(kPi * (k - 0.5) / kNa) * (b - a) / 2 + (b + a) / 2;
      // The paper's f: cos^n of the node, evaluated literally.
      sum += std::pow(std::cos(node), n) * std::cos(kPi * j * (k - 0.5) / kNa);
    }
    c[j] = 2.0 / kNa * sum;
  }
  return {c[0], c[1], c[2]};
}

Quadratic cheb_eq35(double n, double b) {
  const ChebTerms t = cheb_terms(n, b);
  const double a = 0.0;
  const double tm = (b - a) / 2, tp = (b + a) / 2;
  Quadratic q;
  q.A = 2 * t.c2 / (tm * tm);
  q.B = (t.c1 * tm - 4 * t.c2 * tp) / (tm * tm);
  q.C = (2 * t.c2 * tp * tp - t.c1 * tp * tm) / (tm * tm) + t.c0 / 2 - t.c2;
  return q;
}

Quadratic cheb_stable(double n, double b) {
  // The 3-term Chebyshev expansion is the quadratic through f at the 3 Chebyshev nodes.
  double s[3], f[3];
  for (int k = 0; k < 3; ++k) {
    s[k] = 0.5 * (1.0 + std::cos(kPi * (k + 0.5) / kNa));
    f[k] = cos_pow(s[k] * b, n);
  }
  const double d01 = (f[1] - f[0]) / (s[1] - s[0]);
  const double d12 = (f[2] - f[1]) / (s[2] - s[1]);
  const double d012 = (d12 - d01) / (s[2] - s[0]);
  // q(s) = f0 + d01 (s - s0) + d012 (s - s0)(s - s1) = alpha s^2 + beta s + gamma
  const double alpha = d012;
  const double beta = d01 - d012 * (s[0] + s[1]);
  const double gamma = f[0] - d01 * s[0] + d012 * s[0] * s[1];
  return {alpha / (b * b), beta / b, gamma};
}

double max_rel_error(const Quadratic& q, double n, double b, int grid) {
  double m = 0.0;
  for (int i = 0; i < grid; ++i) {
    const double x = b * static_cast<double>(i) / static_cast<double>(grid - 1);
    const double f = cos_pow(x, n);
    m = std::max(m, std::fabs(q.at(x) - f) / f);
  }
  return m;
}

BSolve solve_b(double n, double target, int grid) {
  int evals = 0;
  auto g = [&](double b) {
    ++evals;
    return max_rel_error(cheb_stable(n, b), n, b, grid) - target;
  };
  // b(n) is close to 1.155/sqrt(n) for large n: bracket around it, clipped to (0, pi/2].
  const double hi_cap = kPi / 2;
  double lo = std::min(0.25 / std::sqrt(n), hi_cap / 4);
  double hi = std::min(4.0 / std::sqrt(n), hi_cap);
  double glo = g(lo), ghi = g(hi);
  while (glo > 0 && lo > 1e-12) {  // widen downwards (never needed for n >= 1, kept for safety)
    hi = lo, ghi = glo;
    lo *= 0.5, glo = g(lo);
  }
  if (ghi <= 0) return {hi, evals};
  // A few bisection steps make the bracket tight enough for regula falsi to converge fast.
  for (int i = 0; i < 6; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double gm = g(mid);
    (gm <= 0 ? lo : hi) = mid;
    (gm <= 0 ? glo : ghi) = gm;
  }
  int side = 0;
  for (int i = 0; i < 60 && hi - lo > 1e-13 * hi; ++i) {
    const double x = (lo * ghi - hi * glo) / (ghi - glo);
    const double gx = g(x);
    if (gx <= 0) {
      lo = x, glo = gx;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = x, ghi = gx;
      if (side == 1) glo *= 0.5;
      side = 1;
    }
    if (gx == 0) break;
  }
  return {lo, evals};
}

}  // namespace brdf
