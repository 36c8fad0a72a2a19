#include "error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "model/acos_frontend.hpp"
#include "model/core_spec.hpp"
#include "model/correct.hpp"
#include "model/faithful.hpp"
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

// Runs `one_n(n, errs)` for every legal n over `threads` threads, each n filling `rows` stage
// errors; returns them joined.
std::vector<StageError> over_n(std::size_t rows, unsigned threads,
                               const std::function<void(int, std::vector<StageError>&)>& one_n) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<StageError> total(rows);
  std::mutex mu;
  auto work = [&](unsigned tid) {
    std::vector<StageError> b(rows);
    for (int n = kNMin + static_cast<int>(tid); n <= kNMax; n += static_cast<int>(threads))
      one_n(n, b);
    std::lock_guard<std::mutex> lock(mu);
    for (std::size_t i = 0; i < rows; ++i) join(total[i], b[i]);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& t : pool) t.join();
  return total;
}

ErrorBudget paper_budget(unsigned threads) {
  // Exact and fixed-point angles of every code, shared by all n.
  std::vector<double> psi_exact(kCosOne + 1), psi_fx(kCosOne + 1);
  ErrorBudget out{};
  for (int c = 1; c <= kCosOne; ++c) {
    psi_exact[c] = std::acos(ref_t(c));
    psi_fx[c] = decode(psi_of_cos(c), kPsi);
    const double e = std::fabs(psi_fx[c] - psi_exact[c]);
    if (e > out.psi_max_abs_rad) out.psi_max_abs_rad = e, out.psi_at_code = c;
  }
  out.rows = {{"front_end", "fixed-point psi (brdf_acos) instead of exact acos", {}},
              {"coeffs", "A, B, C quantised to Q.16", {}},
              {"rounding", "h1 and f rounded (the golden model itself)", {}},
              {"model", "ideal paper unit (exact angle and decimals) vs cos^n", {}},
              {"total", "golden model vs cos^n", {}}};
  const auto e = over_n(out.rows.size(), threads, [&](int n, std::vector<StageError>& b) {
    const Quadratic exact = paper_coeffs(n);
    const Quadratic quant = spec::paper_coef(n).real();
    for (int c = 1; c <= kCosOne; ++c) {
      const double ref = ref_pow(ref_t(c), n);
      const double y0 = clamp01(exact.at(psi_exact[c]));
      const double y1 = clamp01(exact.at(psi_fx[c]));
      const double y2 = clamp01(quant.at(psi_fx[c]));
      const double y3 = decode(eval(c, static_cast<std::uint32_t>(n)).spec, kOut);
      take(b[0], std::fabs(y1 - y0), n, c);
      take(b[1], std::fabs(y2 - y1), n, c);
      take(b[2], std::fabs(y3 - y2), n, c);
      take(b[3], std::fabs(y0 - ref), n, c);
      take(b[4], std::fabs(y3 - ref), n, c);
    }
  });
  for (std::size_t i = 0; i < e.size(); ++i) out.rows[i].e = e[i];
  return out;
}

// g(x) = -log2(1 - x) / x, its limit 1/ln 2 at 0 (the function faithful's table holds).
double g_exact(double x) { return x == 0.0 ? 1.0 / std::log(2.0) : -std::log2(1.0 - x) / x; }

// One code of a faithful configuration: the outputs y1..y6 of model/analysis/error_budget.hpp's
// rows, from the golden model's own intermediates (fai_trace) with each stage made exact.
void fai_code(const arch::FaiDerived& d, std::int32_t c, int n, std::vector<StageError>& b) {
  const int f = d.cos_frac, q = d.cfg.frac;
  const arch::FaiTrace tr = arch::fai_trace(d, c, n);
  const double ref = ref_pow(ref_t_q(c, f), n);
  const double x = std::ldexp(static_cast<double>(tr.x), -f);
  const double h = std::ldexp(1.0, -(d.cfg.log_bits + 1));  // g segment width
  const double g0 = g_exact(tr.gi * h), g1 = g_exact((tr.gi + 1) * h);
  const double g_lin = g0 + (g1 - g0) * std::ldexp(static_cast<double>(tr.gr), -d.g_rest);
  const double y1 = std::exp2(-n * (tr.e + x * g_lin));
  const double y2 = std::exp2(-n * (tr.e + x * std::ldexp(static_cast<double>(tr.g), -q)));
  const double big_l = std::ldexp(static_cast<double>(tr.big_l), -q);
  const double y3 = std::exp2(-big_l);
  // The exp2 stage on the golden model's L: y = -L = yi + yf.
  const std::int64_t y = -tr.big_l, yi = y >> q, yf = y & (pow2(q) - 1);
  const auto ei = yf >> d.exp.rest;
  const double er = std::ldexp(static_cast<double>(yf & (pow2(d.exp.rest) - 1)), -d.exp.rest);
  const double v0 = std::exp2(std::ldexp(static_cast<double>(ei), -d.exp.bits));
  const double v1 = std::exp2(std::ldexp(static_cast<double>(ei + 1), -d.exp.bits));
  const double scale = std::ldexp(1.0, static_cast<int>(yi));
  const double y4 = (v0 + (v1 - v0) * er) * scale;
  const double y5 = std::ldexp(static_cast<double>(arch::exp2_frac(d.exp, yf)), -q) * scale;
  const double y6 = decode(tr.spec, kOut);
  const double ys[] = {ref, y1, y2, y3, y4, y5, y6};
  for (int i = 0; i < 6; ++i) take(b[i], std::fabs(ys[i + 1] - ys[i]), n, c);
  take(b[6], std::fabs(y5 - ref), n, c);
  take(b[7], std::fabs(y6 - ref), n, c);
}

ErrorBudget fai_budget(const arch::Config& a, unsigned threads) {
  const arch::FaiDerived& d = arch::fai_derived(a.e2l);
  ErrorBudget out{};
  out.rows = {{"g_approx", "g(x) by linear interpolation of exact table entries", {}},
              {"g_round",
               "g table entries and interpolation rounded to Q." + std::to_string(a.e2l.frac),
               {}},
              {"l_round",
               "x g rounded to Q." + std::to_string(a.e2l.frac + arch::kFaiGuard) + ", n l to Q." +
                   std::to_string(a.e2l.frac),
               {}},
              {"exp_approx", "2^yf by linear interpolation of exact table entries", {}},
              {"exp_round", "exp2 table entries and interpolation rounded", {}},
              {"final", "rounded to Q1.15 (0 below 2^-17): the golden model", {}},
              {"before_final", "everything but the final rounding vs cos^n (< 2^-16 suffices)", {}},
              {"total", "golden model vs cos^n (< 2^-15 = 3.0518e-05 needed)", {}}};
  const auto one = static_cast<std::int32_t>(pow2(d.cos_frac));
  const auto e = over_n(out.rows.size(), threads, [&](int n, std::vector<StageError>& b) {
    for (std::int32_t c = 1; c <= one; ++c) fai_code(d, c, n, b);
  });
  for (std::size_t i = 0; i < e.size(); ++i) out.rows[i].e = e[i];
  return out;
}

// One code of a correct configuration: the measured rows (the value v before the final rounding
// and the output, against t^n in long double, within 2^-60 relative).
void cor_code(const arch::CorDerived& d, std::int32_t c, int n, std::vector<StageError>& b) {
  const arch::CorTrace tr = arch::cor_trace(d, c, n);
  const long double ref = std::pow(std::ldexp(static_cast<long double>(c), -d.cos_frac), n);
  if (tr.yi >= arch::kE2lMinExp) {
    const long double v = std::ldexp(static_cast<long double>(tr.e2), tr.yi - d.cfg.frac);
    take(b[0], static_cast<double>(std::fabs(v - ref)), n, c);
  }
  take(b[1],
       static_cast<double>(
           std::fabs(std::ldexp(static_cast<long double>(tr.spec), -kOut.frac) - ref)),
       n, c);
}

ErrorBudget cor_budget(const arch::Config& a, unsigned threads) {
  const arch::CorDerived& d = arch::cor_derived(a.e2l);
  const arch::CorBound& bd = d.bound;
  ErrorBudget out{};
  const std::string q = std::to_string(a.e2l.frac);
  out.rows = {{"l_rel",
               "-log2 t = e + x g, quadratic g: relative error, every t (bound; n = 1)",
               {bd.l_rel, 1, bd.l_rel_at}},
              {"l_round", "n l rounded to Q." + q + ": its error in L (bound)", {bd.l_round, 0, 0}},
              {"exp2",
               "2^yf by quadratic segments at Q1." + q + ": interpolation + roundings (bound)",
               {bd.exp_abs, 0, 0}},
              {"eps",
               "bound on |v - t^n|, v before the final rounding, every input",
               {bd.eps, bd.eps_at_n, bd.eps_at_t}},
              {"before_final", "measured |v - t^n| (v >= 2^-17; below, the output 0 is right)", {}},
              {"total", "golden model vs t^n (the nearest code is within 2^-16)", {}}};
  const auto one = static_cast<std::int32_t>(pow2(d.cos_frac));
  const auto e = over_n(2, threads, [&](int n, std::vector<StageError>& b) {
    for (std::int32_t c = 1; c <= one; ++c) cor_code(d, c, n, b);
  });
  out.rows[4].e = e[0];
  out.rows[5].e = e[1];
  out.eps = bd.eps;
  out.closest_outside = bd.closest_outside;
  out.closest_is_floor = bd.margin_is_floor;
  out.exceptions = d.table.size();
  return out;
}

}  // namespace

const StageError& ErrorBudget::row(const std::string& name) const {
  for (const BudgetRow& r : rows) {
    if (r.name == name) return r.e;
  }
  throw std::out_of_range("error budget of " + arch + ": no row " + name);
}

ErrorBudget measure_error_budget(const arch::Config& a, unsigned threads) {
  ErrorBudget b;
  if (a.family_id == arch::Family::kPaper) {
    b = paper_budget(threads);
  } else if (a.family_id == arch::Family::kFaithful) {
    b = fai_budget(a, threads);
  } else if (a.family_id == arch::Family::kCorrect) {
    b = cor_budget(a, threads);
  } else {
    throw std::invalid_argument("no error budget for " + a.name +
                                " (paper, the faithful and the correct configurations have one)");
  }
  b.arch = a.name;
  return b;
}

}  // namespace brdf
