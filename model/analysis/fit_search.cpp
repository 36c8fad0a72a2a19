#include "fit_search.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#include "model/chebyshev.hpp"
#include "model/core_spec.hpp"
#include "model/formats.hpp"

namespace brdf::arch {
namespace {
constexpr double kHalfPi = 1.5707963267948966;
constexpr int kFitGrid = 1024;  // per part of the grid while searching; kDenseGrid to report

// psi in [0, pi/2] and cos^n there, computed once per n and grid size.
struct Grid {
  std::vector<double> x, g;
  Grid(int n, int points) {
    const double w = std::min(kHalfPi, 6.0 / std::sqrt(static_cast<double>(n)));
    for (double span : {kHalfPi, w}) {
      for (int i = 0; i < points; ++i) x.push_back(span * i / (points - 1));
    }
    for (double v : x) g.push_back(cos_pow(v, n));
  }
};

// Roots of q(x) = level in [0, pi/2] (numerically stable form), appended to out.
void roots_at(const Quadratic& q, double level, std::vector<double>& out) {
  const double a = q.A, b = q.B, c = q.C - level;
  auto keep = [&](double r) {
    if (r >= 0 && r <= kHalfPi) out.push_back(r);
  };
  if (a == 0) {
    if (b != 0) keep(-c / b);
    return;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return;
  const double t = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  keep(t / a);
  if (t != 0) keep(c / t);
}

// Max |f - g| over both ascending parts of the grid, for an f that stays 0 from the first
// point where stays_zero(x) holds: cos^n falls with psi, so that point bounds the rest.
template <class F, class Z>
double grid_error(const Grid& grid, F f, Z stays_zero) {
  double m = 0;
  const std::size_t part = grid.x.size() / 2;
  for (std::size_t lo : {std::size_t{0}, part}) {
    for (std::size_t i = lo; i < lo + part; ++i) {
      const double y = f(grid.x[i]);
      m = std::max(m, std::fabs(y - grid.g[i]));
      if (y == 0 && stays_zero(grid.x[i])) break;
    }
  }
  return m;
}

double mmx_error(const Quadratic& q, int n, const Grid& grid) {
  // Once f is 0 it stays 0 if q opens upwards (the vertex rule) or is already falling.
  double m = grid_error(
      grid, [&](double x) { return mmx_value(q, x); },
      [&](double x) { return q.A > 0 || 2 * q.A * x + q.B <= 0; });
  std::vector<double> kinks;
  roots_at(q, 1.0, kinks);
  roots_at(q, 0.0, kinks);
  if (q.A != 0) kinks.push_back(std::clamp(-q.B / (2 * q.A), 0.0, kHalfPi));
  for (double x : kinks) {
    // Both sides of a kink: the rule switches at the vertex itself.
    for (double y : {x, std::nextafter(x, 0.0)}) {
      m = std::max(m, std::fabs(mmx_value(q, y) - cos_pow(y, n)));
    }
  }
  return m;
}

using Vec3 = std::array<double, 3>;

// Nelder-Mead (reflection 1, expansion 2, contraction and shrink 1/2) from x0 with initial
// steps `step`; stops when the simplex's values agree to 1e-13 or after 600 iterations.
template <class F>
Vec3 nelder_mead(F f, Vec3 x0, const Vec3& step, double* fbest) {
  std::array<Vec3, 4> v;
  std::array<double, 4> fv;
  v[0] = x0;
  for (int i = 0; i < 3; ++i) {
    v[i + 1] = x0;
    v[i + 1][i] += step[i];
  }
  for (int i = 0; i < 4; ++i) fv[i] = f(v[i]);
  for (int it = 0; it < 600; ++it) {
    std::array<int, 4> o = {0, 1, 2, 3};
    // Ties by index: the same order on every run.
    std::sort(o.begin(), o.end(),
              [&](int a, int b) { return fv[a] < fv[b] || (fv[a] == fv[b] && a < b); });
    const auto v0 = v;
    const auto f0 = fv;
    for (int i = 0; i < 4; ++i) v[i] = v0[o[i]], fv[i] = f0[o[i]];
    if (fv[3] - fv[0] <= 1e-13) break;
    Vec3 c{};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) c[k] += v[i][k] / 3;
    auto along = [&](double t) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = c[k] + t * (v[3][k] - c[k]);
      return p;
    };
    const Vec3 r = along(-1);
    const double fr = f(r);
    if (fr < fv[0]) {
      const Vec3 e = along(-2);
      const double fe = f(e);
      if (fe < fr)
        v[3] = e, fv[3] = fe;
      else
        v[3] = r, fv[3] = fr;
    } else if (fr < fv[2]) {
      v[3] = r, fv[3] = fr;
    } else {
      const Vec3 k = along(fr < fv[3] ? -0.5 : 0.5);
      const double fk = f(k);
      if (fk < std::min(fr, fv[3])) {
        v[3] = k, fv[3] = fk;
      } else {
        for (int i = 1; i < 4; ++i) {
          for (int j = 0; j < 3; ++j) v[i][j] = v[0][j] + 0.5 * (v[i][j] - v[0][j]);
          fv[i] = f(v[i]);
        }
      }
    }
  }
  int b = 0;
  for (int i = 1; i < 4; ++i) {
    if (fv[i] < fv[b]) b = i;
  }
  *fbest = fv[b];
  return v[b];
}

// One n: restarted Nelder-Mead from each start, in scaled coefficients s = (A/n, B/sqrt n, C).
Vec3 mmx_fit_scaled(int n, const std::vector<Vec3>& starts) {
  const Grid grid(n, kFitGrid);
  const double sn = std::sqrt(static_cast<double>(n));
  auto unscale = [&](const Vec3& s) { return Quadratic{s[0] * n, s[1] * sn, s[2]}; };
  auto f = [&](const Vec3& s) { return mmx_error(unscale(s), n, grid); };
  Vec3 best{};
  double fbest = 1e300;
  for (const Vec3& s0 : starts) {
    Vec3 x = s0;
    double fx = f(x);
    for (int r = 0; r < 12; ++r) {
      const double scale = r == 0 ? 0.05 : 0.01;
      const Vec3 step = {scale * std::max(std::fabs(x[0]), 0.02),
                         scale * std::max(std::fabs(x[1]), 0.1), scale * 0.5};
      double fy;
      const Vec3 y = nelder_mead(f, x, step, &fy);
      const bool better = fy < fx - 1e-12;
      if (fy < fx) x = y, fx = fy;
      if (!better) break;
    }
    if (fx < fbest) best = x, fbest = fx;
  }
  return best;
}

template <class Work>
void run_chunks(int chunks, unsigned threads, Work work) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<int> next{0};
  auto loop = [&] {
    for (int c = next++; c < chunks; c = next++) work(c);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
}
}  // namespace

double mmx_value(const Quadratic& q, double psi) {
  if (q.A > 0 && 2 * q.A * psi + q.B >= 0) return 0.0;  // at or past the vertex
  return std::clamp(q.at(psi), 0.0, 1.0);
}

double mmx_max_error(const Quadratic& q, int n, int points) {
  return mmx_error(q, n, Grid(n, points));
}

std::vector<MmxFit> mmx_fit_all(unsigned threads) {
  // Fixed starts: near the optima of n = 1 (concave), n = 2 (straight line) and n >= 30 (convex,
  // nearly n-independent in these units).
  const std::vector<Vec3> fixed = {
      {-0.31, -0.175, 1.03}, {0.0, -0.59, 1.15}, {0.0867, -0.682, 1.181}};
  constexpr int kChunk = 25;  // fixed chunks: the result does not depend on the thread count
  std::vector<MmxFit> out(kNMax);
  run_chunks((kNMax + kChunk - 1) / kChunk, threads, [&](int c) {
    Vec3 prev{};
    for (int n = c * kChunk + 1; n <= std::min(kNMax, (c + 1) * kChunk); ++n) {
      // The first n of a chunk tries every fixed start; the others continue from n - 1.
      const std::vector<Vec3> starts = n == c * kChunk + 1 ? fixed : std::vector<Vec3>{prev};
      prev = mmx_fit_scaled(n, starts);
      const double sn = std::sqrt(static_cast<double>(n));
      const Quadratic q{prev[0] * n, prev[1] * sn, prev[2]};
      out[static_cast<std::size_t>(n - 1)] = {q, mmx_max_error(q, n, kDenseGrid)};
    }
  });
  return out;
}

std::string mmx_table_source(unsigned threads) {
  std::string s =
      "// GENERATED by `brdfsim gen` from model/analysis/fit_search.cpp (Nelder-Mead on the max\n"
      "// abs error over [0, pi/2], the vertex rule included). Do not edit. Per n = 1..1000:\n"
      "// A, B, C as hexadecimal doubles, then the max error on the dense grid.\n";
  char buf[160];
  int n = 1;
  for (const MmxFit& f : mmx_fit_all(threads)) {
    std::snprintf(buf, sizeof buf, "{%a, %a, %a, %a},  // n = %d: max err %.5f\n", f.q.A, f.q.B,
                  f.q.C, f.max_err, n, f.max_err);
    s += buf;
    ++n;
  }
  return s;
}

// ---- segmented ---------------------------------------------------------------------------
namespace {
double seg_error(const SegShape& s, const Grid& grid) {
  return grid_error(
      grid, [&](double x) { return seg_value(s, x); }, [&](double x) { return x >= s.psi1; });
}
}  // namespace

double seg_max_error(const SegShape& s, int n, int points) { return seg_error(s, Grid(n, points)); }

double seg_root(const Quadratic& q) {
  std::vector<double> r;
  roots_at(q, 0.0, r);
  double first = kHalfPi;
  for (double x : r) {
    if (x > 0) first = std::min(first, x);
  }
  return first;
}

Quadratic paper_quantised(int n) { return spec::paper_coef(n).real(); }

SegFit seg_fit(int n) {
  const Quadratic q = paper_quantised(n);
  const double r = seg_root(q);
  const Grid grid(n, kFitGrid);
  auto e = [&](double s) { return seg_error(seg_shape(q, s * r), grid); };
  constexpr int kSteps = 200;
  int best = kSteps;  // s = 1: no tail, the paper's unit
  double ebest = e(1.0);
  for (int i = 1; i < kSteps; ++i) {
    const double ei = e(static_cast<double>(i) / kSteps);
    if (ei < ebest) best = i, ebest = ei;
  }
  // Golden section inside the neighbouring grid cells.
  double lo = static_cast<double>(best - 1) / kSteps;
  double hi = std::min(1.0, static_cast<double>(best + 1) / kSteps);
  const double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double e1 = e(x1), e2 = e(x2);
  for (int it = 0; it < 40; ++it) {
    if (e1 <= e2) {
      hi = x2, x2 = x1, e2 = e1;
      x1 = hi - g * (hi - lo), e1 = e(x1);
    } else {
      lo = x1, x1 = x2, e1 = e2;
      x2 = lo + g * (hi - lo), e2 = e(x2);
    }
  }
  double s = e1 <= e2 ? x1 : x2;
  if (std::min(e1, e2) > ebest) s = static_cast<double>(best) / kSteps;
  const double psi1 = s * r;
  return {psi1, seg_max_error(seg_shape(q, psi1), n, kDenseGrid)};
}

std::string seg_table_source(unsigned threads) {
  std::vector<SegFit> fits(kNMax);
  constexpr int kChunk = 25;
  run_chunks((kNMax + kChunk - 1) / kChunk, threads, [&](int c) {
    for (int n = c * kChunk + 1; n <= std::min(kNMax, (c + 1) * kChunk); ++n) {
      fits[static_cast<std::size_t>(n - 1)] = seg_fit(n);
    }
  });
  std::string s =
      "// GENERATED by `brdfsim gen` from model/analysis/fit_search.cpp (grid search and golden\n"
      "// section on the max abs error over [0, pi/2]). Do not edit. Per n = 1..1000: the join\n"
      "// psi1 as a hexadecimal double, then the max error of the real-valued shape.\n";
  char buf[128];
  for (int n = 1; n <= kNMax; ++n) {
    const SegFit& f = fits[static_cast<std::size_t>(n - 1)];
    std::snprintf(buf, sizeof buf, "{%a, %a},  // n = %d: max err %.5f\n", f.psi1, f.max_err, n,
                  f.max_err);
    s += buf;
  }
  return s;
}

}  // namespace brdf::arch
