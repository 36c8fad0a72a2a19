#include "sim/report/paper_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "model/chebyshev.hpp"
#include "model/formats.hpp"
#include "model/paper_fit.hpp"
#include "sim/util/fs.hpp"
#include "sim/report/plot.hpp"

namespace brdf::report {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTarget = 0.02;  // the paper's 2 % claim, and b(n)'s definition

// One colour per role across all figures: exact eq. 3.5 blue, paper fit orange, cos^n black.
const char* const kExactColor = "#1f77b4";
const char* const kFitColor = "#e8710a";
const char* const kRefColor = "black";
const char* const kNColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::vector<double> linspace(double lo, double hi, int count) {
  std::vector<double> v(count);
  for (int i = 0; i < count; ++i) v[i] = lo + (hi - lo) * i / (count - 1);
  return v;
}

Series make_series(std::string name, std::vector<double> x, std::vector<double> y, Style style,
                   std::string color, double width = 2.0) {
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = style;
  s.color = std::move(color);
  s.width = width;
  return s;
}

/// Rows by n, so that figures can pick single n.
class Rows {
 public:
  explicit Rows(const std::vector<CoeffRow>& rows) {
    for (const CoeffRow& r : rows) by_n_[r.n] = &r;
  }
  const CoeffRow& at(int n) const {
    const auto it = by_n_.find(n);
    if (it == by_n_.end())
      throw std::logic_error("paper report: no row for n = " + std::to_string(n));
    return *it->second;
  }
  /// The rows in increasing n.
  std::vector<const CoeffRow*> sorted() const {
    std::vector<const CoeffRow*> v;
    for (const auto& [n, r] : by_n_) v.push_back(r);
    return v;
  }

 private:
  std::map<int, const CoeffRow*> by_n_;
};

/// Least-squares line y = slope n + intercept over rows with lo <= n <= hi.
template <class Get>
LinearFit least_squares(const Rows& rows, int lo, int hi, Get get) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (const CoeffRow* r : rows.sorted()) {
    if (r->n < lo || r->n > hi) continue;
    const double x = r->n, y = get(*r);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++m;
  }
  const double d = m * sxx - sx * sx;
  if (m < 2 || d == 0) return {0.0, m ? sy / m : 0.0};
  const double slope = (m * sxy - sx * sy) / d;
  return {slope, (sy - slope * sx) / m};
}

// ---- Figures ---------------------------------------------------------------------------

Figure fig1_cosn() {
  Plot p;
  p.title = "Fig. 1: cos^n(ψ) for several specular exponents n";
  p.xlabel = "ψ (rad)";
  p.ylabel = "cos^n(ψ)";
  p.xrange = Range{0.0, kPi / 2};
  p.yrange = Range{0.0, 1.02};
  const std::vector<double> x = linspace(0.0, kPi / 2, 3001);
  const int ns[] = {1, 2, 5, 10, 50, 100, 500, 1000};
  for (size_t i = 0; i < std::size(ns); ++i) {
    std::vector<double> y;
    for (double xi : x) y.push_back(cos_pow(xi, ns[i]));
    p.series.push_back(
        make_series("n = " + std::to_string(ns[i]), x, y, Style::kLines, kNColors[i]));
  }
  Figure f;
  f.panels = {p};
  return f;
}

/// Upper panel: the exact coefficient and the fit; lower panel: fit minus exact.
Figure coefficient_figure(const Rows& rows, const std::string& title, const std::string& symbol,
                          double (*exact)(const CoeffRow&), double (*fit)(const CoeffRow&),
                          const std::string& fit_name, bool split_at_b_intervals) {
  std::vector<double> n, ye, resid;
  for (const CoeffRow* r : rows.sorted()) {
    n.push_back(r->n);
    ye.push_back(exact(*r));
    resid.push_back(fit(*r) - exact(*r));
  }
  Plot top;
  top.title = title;
  top.xlabel = "n";
  top.ylabel = symbol;
  top.key = "top right";
  top.series.push_back(make_series(symbol + " exact (eq. 3.5 on [0, b(n)])", n, ye, Style::kLines,
                                   kExactColor, 2.5));
  // A piecewise fit is drawn piece by piece so that its jumps are not drawn as curve.
  const int n_pieces = split_at_b_intervals ? kBIntervals : 1;
  for (int k = 0; k < n_pieces; ++k) {
    const int lo = split_at_b_intervals ? kBIntervalLo[k] : kNMin;
    const int hi = (split_at_b_intervals && k + 1 < kBIntervals) ? kBIntervalLo[k + 1] - 1 : kNMax;
    std::vector<double> xs, ys;
    for (const CoeffRow* r : rows.sorted()) {
      if (r->n < lo || r->n > hi) continue;
      xs.push_back(r->n);
      ys.push_back(fit(*r));
    }
    if (xs.empty()) continue;
    top.series.push_back(
        make_series(k == 0 ? fit_name : "", xs, ys, Style::kDashed, kFitColor, 2.5));
  }
  Plot bottom;
  bottom.title = "fit - exact";
  bottom.xlabel = "n";
  bottom.ylabel = "Δ" + symbol;
  bottom.key = "off";
  bottom.hlines.push_back({0.0, "", "gray30"});
  bottom.series.push_back(make_series("", n, resid, Style::kLines, kFitColor, 2.0));
  if (split_at_b_intervals) {
    for (int k = 1; k < kBIntervals; ++k) {
      const std::string label = "n = " + std::to_string(kBIntervalLo[k]);
      // Labels low down: the curve and the key occupy the top of the panel.
      top.vlines.push_back(
          {static_cast<double>(kBIntervalLo[k]), label, "gray40", 0.08 + 0.08 * (k - 1)});
      bottom.vlines.push_back({static_cast<double>(kBIntervalLo[k]), ""});
    }
  }
  Figure f;
  f.rows = 2;
  f.panels = {top, bottom};
  f.height_px = 800;
  return f;
}

Figure fig5_C(const Rows& rows) {
  std::vector<double> n, c;
  for (const CoeffRow* r : rows.sorted()) n.push_back(r->n), c.push_back(r->cheb.C);
  Plot p;
  p.title = "Fig. 5: C(n), exact eq. 3.5 versus the paper's C = 1";
  p.xlabel = "n";
  p.ylabel = "C";
  p.key = "bottom right";
  p.yrange = Range{0.998, 1.010};
  p.series.push_back(
      make_series("C exact (eq. 3.5 on [0, b(n)])", n, c, Style::kLines, kExactColor, 2.5));
  p.series.push_back(make_series("paper fit C = 1", {1.0, double(kNMax)}, {kPaperC, kPaperC},
                                 Style::kDashed, kFitColor, 2.5));
  Figure f;
  f.panels = {p};
  return f;
}

Figure fig6_parabola(const Rows& rows) {
  Figure f;
  f.title =
      "Fig. 6: the parabola A ψ^2 + B ψ + C against cos^n(ψ), output clamped at 0 as the "
      "unit does";
  f.rows = 2;
  f.cols = 2;
  f.height_px = 800;
  f.font_pt = 12;
  for (int n : {1, 10, 100, 1000}) {
    const CoeffRow& r = rows.at(n);
    const double x_hi = std::min(2.0 * r.b, kPi / 2);
    const std::vector<double> x = linspace(0.0, x_hi, 801);
    std::vector<double> yc, ye, yp;
    for (double xi : x) {
      yc.push_back(cos_pow(xi, n));
      ye.push_back(std::max(0.0, r.cheb.at(xi)));
      yp.push_back(std::max(0.0, r.paper.at(xi)));
    }
    Plot p;
    p.title = "n = " + std::to_string(n);
    p.xlabel = "ψ (rad)";
    p.ylabel = "intensity";
    p.xrange = Range{0.0, x_hi};
    p.yrange = Range{0.0, 1.08};
    p.key = "bottom left";
    p.series.push_back(make_series("cos^n(ψ)", x, yc, Style::kLines, kRefColor, 3.0));
    p.series.push_back(make_series("exact eq. 3.5", x, ye, Style::kLines, kExactColor, 2.0));
    p.series.push_back(make_series("paper fit", x, yp, Style::kDashed, kFitColor, 2.0));
    p.vlines.push_back({r.b, "b(n) = " + fmt("%.4f", r.b)});
    f.panels.push_back(p);
  }
  return f;
}

Figure fig7_relerr(const Rows& rows) {
  Figure f;
  f.title = "Fig. 7: relative error |q - cos^n| / cos^n inside the 2 % interval [0, b(n)]";
  f.cols = 2;
  f.font_pt = 12;
  Plot exact, paper;
  exact.title = "exact eq. 3.5 parabola";
  paper.title = "paper fit A(n), B(n), C = 1 (log scale)";
  for (Plot* p : {&exact, &paper}) {
    p->xlabel = "ψ / b(n)";
    p->ylabel = "relative error (%)";
    p->xrange = Range{0.0, 1.0};
    p->hlines.push_back({100 * kTarget, "2 %", "gray30"});
  }
  exact.yrange = Range{0.0, 2.6};
  exact.key = "top left";
  paper.logy = true;
  paper.yrange = Range{0.01, 300.0};
  paper.key = "top left";
  const int ns[] = {1, 2, 10, 100, 1000};
  for (size_t i = 0; i < std::size(ns); ++i) {
    const int n = ns[i];
    const CoeffRow& r = rows.at(n);
    const std::vector<double> s = linspace(0.0, 1.0, 2001);
    std::vector<double> ee, ep;
    for (double si : s) {
      const double x = si * r.b, ref = cos_pow(x, n);
      ee.push_back(100 * std::fabs(r.cheb.at(x) - ref) / ref);
      ep.push_back(100 * std::fabs(r.paper.at(x) - ref) / ref);
    }
    const std::string name = "n = " + std::to_string(n);
    exact.series.push_back(make_series(name, s, ee, Style::kLines, kNColors[i]));
    paper.series.push_back(make_series(name, s, ep, Style::kLines, kNColors[i]));
  }
  f.panels = {exact, paper};
  return f;
}

Figure maxrel_vs_n(const Rows& rows) {
  std::vector<double> n, ec, ep;
  for (const CoeffRow* r : rows.sorted()) {
    n.push_back(r->n);
    ec.push_back(100 * r->cheb_max_rel);
    ep.push_back(100 * r->paper_max_rel);
  }
  Plot p;
  p.title = "Max relative error inside [0, b(n)] versus n: where the published fits miss 2 %";
  p.xlabel = "n";
  p.ylabel = "max relative error in [0, b(n)] (%)";
  p.logx = true;
  p.logy = true;
  p.xrange = Range{1.0, double(kNMax)};
  p.yrange = Range{1.0, 100.0};
  p.key = "top right";
  p.series.push_back(
      make_series("paper fit A(n), B(n), C = 1", n, ep, Style::kLines, kFitColor, 2.5));
  p.series.push_back(
      make_series("exact eq. 3.5 (defines b(n))", n, ec, Style::kLines, kExactColor, 2.5));
  p.hlines.push_back({100 * kTarget, "2 % claim", "gray30"});
  for (int k = 1; k < kBIntervals; ++k) {
    p.vlines.push_back(
        {double(kBIntervalLo[k]), "n = " + std::to_string(kBIntervalLo[k]), "gray40", 0.04});
  }
  Figure f;
  f.panels = {p};
  return f;
}

}  // namespace

// ---- Summary ---------------------------------------------------------------------------

std::vector<RangeMiss> fit_misses(const std::vector<CoeffRow>& rows, double target) {
  const int bounds[][2] = {{1, 1}, {2, 2}, {3, 10}, {11, 31}, {32, 63}, {64, 255}, {256, kNMax}};
  std::vector<RangeMiss> out;
  for (const auto& b : bounds) {
    RangeMiss m{b[0], b[1], 0, 0.0, 0, INFINITY, 0, 0.0, 0};
    for (const CoeffRow& r : rows) {
      if (r.n < b[0] || r.n > b[1]) continue;
      ++m.count;
      if (r.paper_max_rel > m.paper_max) m.paper_max = r.paper_max_rel, m.paper_worst_n = r.n;
      m.paper_min = std::min(m.paper_min, r.paper_max_rel);
      if (r.paper_max_rel > target) ++m.paper_over;
      if (r.cheb_max_rel > m.cheb_max) m.cheb_max = r.cheb_max_rel, m.cheb_worst_n = r.n;
    }
    if (m.count) out.push_back(m);
  }
  return out;
}

std::string paper_summary_markdown(const std::vector<CoeffRow>& rows_in,
                                   const std::string& command) {
  const Rows rows(rows_in);
  std::ostringstream o;
  auto pct = [](double v) { return fmt("%.2f %%", 100 * v); };
  auto range_name = [](int lo, int hi) {
    return lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
  };

  o << "# The paper's fits against its own 2 % claim\n\n"
    << "Romanyuk et al. (2022) replace cos^n(ψ) by A ψ^2 + B ψ + C, with A, B, C from a 3-term "
       "Chebyshev expansion (eq. 3.5) on [0, b(n)], b(n) being the largest bound where that "
       "parabola stays within 2 % relative error. They then publish fits over n: "
       "A(n) = -0.272 n - 0.16, B(n) linear on 1..31, 32..63, 64..255, 256..1000, C = 1. "
       "This table measures the fits' relative error |q - cos^n| / cos^n inside [0, b(n)] "
       "(20,001-point grid), next to the exact per-n eq. 3.5 parabola's.\n\n";

  int over = 0, total = 0;
  for (const CoeffRow& r : rows_in) {
    if (r.n < kNMin || r.n > kNMax) continue;
    ++total;
    if (r.paper_max_rel > kTarget) ++over;
  }
  o << "## Max relative error inside [0, b(n)], by range of n\n\n"
    << "| n | paper fit: max | at n | paper fit: best n of range | n over 2 % "
       "| exact eq. 3.5: max | at n |\n"
    << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const RangeMiss& m : fit_misses(rows_in, kTarget)) {
    o << "| " << range_name(m.lo, m.hi) << " | " << pct(m.paper_max) << " | " << m.paper_worst_n
      << " | " << pct(m.paper_min) << " | " << m.paper_over << " of " << m.count << " | "
      << fmt("%.3f %%", 100 * m.cheb_max) << " | " << m.cheb_worst_n << " |\n";
  }
  o << "\nThe paper fit exceeds 2 % for **" << over << " of " << total << " n** ("
    << fmt("%.1f", total ? 100.0 * over / total : 0.0) << " %) in 1.." << kNMax
    << ". The exact eq. 3.5 parabola stays within 2 % by construction of b(n) (up to the "
       "bisection tolerance).\n\n";

  o << "## b(n) and the coefficients at a few n\n\n"
    << "| n | b(n) rad | 1.155/sqrt(n) | cos^n(b) | exact A | exact B | exact C "
       "| fit A | fit B | fit max rel |\n"
    << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int n : {1, 2, 10, 31, 32, 63, 64, 100, 255, 256, 1000}) {
    const CoeffRow& r = rows.at(n);
    o << "| " << n << " | " << fmt("%.4f", r.b) << " | " << fmt("%.4f", 1.155 / std::sqrt(n))
      << " | " << fmt("%.3f", cos_pow(r.b, n)) << " | " << fmt("%.4f", r.cheb.A) << " | "
      << fmt("%.4f", r.cheb.B) << " | " << fmt("%.4f", r.cheb.C) << " | " << fmt("%.3f", r.paper.A)
      << " | " << fmt("%.3f", r.paper.B) << " | " << pct(r.paper_max_rel) << " |\n";
  }

  // Our own least-squares lines through the exact coefficients, for comparison with the paper's.
  o << "\n## Least-squares lines through the exact coefficients (for comparison)\n\n"
    << "| coefficient | n | paper | least squares |\n|---|---|---|---|\n";
  auto line = [](const LinearFit& l) {
    return fmt("%.4f", l.slope) + " n " + (l.intercept < 0 ? "- " : "+ ") +
           fmt("%.4f", std::fabs(l.intercept));
  };
  o << "| A | 1..1000 | " << line(kPaperA) << " | "
    << line(least_squares(rows, kNMin, kNMax, [](const CoeffRow& r) { return r.cheb.A; }))
    << " |\n";
  for (int k = 0; k < kBIntervals; ++k) {
    const int lo = kBIntervalLo[k], hi = k + 1 < kBIntervals ? kBIntervalLo[k + 1] - 1 : kNMax;
    o << "| B | " << lo << ".." << hi << " | " << line(kPaperB[k]) << " | "
      << line(least_squares(rows, lo, hi, [](const CoeffRow& r) { return r.cheb.B; })) << " |\n";
  }
  double cmin = INFINITY, cmax = -INFINITY;
  for (const CoeffRow* r : rows.sorted())
    cmin = std::min(cmin, r->cheb.C), cmax = std::max(cmax, r->cheb.C);
  o << "| C | 1..1000 | 1 | exact C spans " << fmt("%.4f", cmin) << ".." << fmt("%.4f", cmax)
    << " |\n";

  o << "\n## Files\n\n"
    << "- `fig1_cosn.png`: cos^n(ψ) on [0, π/2] for n = 1, 2, 5, 10, 50, 100, 500, 1000 (paper "
       "Fig. 1)\n"
    << "- `fig3_A.png`: A(n) exact versus -0.272 n - 0.16, and the difference (Fig. 3)\n"
    << "- `fig4_B.png`: B(n) exact versus the 4-piece fit, borders 32, 64, 256 (Fig. 4)\n"
    << "- `fig5_C.png`: C(n) exact versus C = 1 (Fig. 5)\n"
    << "- `fig6_parabola.png`: both parabolas against cos^n for n = 1, 10, 100, 1000 (Fig. 6)\n"
    << "- `fig7_relerr.png`: relative error over [0, b(n)] for both parabolas (Fig. 7)\n"
    << "- `maxrel_vs_n.png`: max relative error in [0, b(n)] versus n, both parabolas\n\n"
    << "Produced by:\n\n```\n"
    << command << "\n```\n";
  return o.str();
}

void write_paper_report(const std::string& out_dir) {
  namespace fs = std::filesystem;
  util::ensure_dir(out_dir);
  auto emit = [&](const std::string& name, const Figure& fig) {
    Figure f = fig;
    f.enhanced = true;  // cos^n, ψ^2: the titles use superscripts, and no name has an underscore
    render_png(f, (fs::path(out_dir) / name).string());
    std::cerr << "paper: wrote " << name << "\n";
  };
  // Fig. 1 needs no table: drawing it first reports a missing gnuplot before seconds of work.
  emit("fig1_cosn.png", fig1_cosn());

  std::vector<int> ns;
  for (int n = kNMin; n <= kNMax; ++n) ns.push_back(n);
  std::cerr << "paper: computing b(n) for " << ns.size() << " n...\n";
  const std::vector<CoeffRow> table = coeff_table(ns, kTarget);
  const Rows rows(table);
  emit("fig3_A.png",
       coefficient_figure(
           rows, "Fig. 3: A(n), exact eq. 3.5 versus the paper's fit", "A",
           [](const CoeffRow& r) { return r.cheb.A; }, [](const CoeffRow& r) { return r.paper.A; },
           "paper fit A = -0.272 n - 0.16", false));
  emit("fig4_B.png",
       coefficient_figure(
           rows, "Fig. 4: B(n), exact eq. 3.5 versus the paper's 4-piece linear fit", "B",
           [](const CoeffRow& r) { return r.cheb.B; }, [](const CoeffRow& r) { return r.paper.B; },
           "paper fit (linear on 1..31, 32..63, 64..255, 256..1000)", true));
  emit("fig5_C.png", fig5_C(rows));
  emit("fig6_parabola.png", fig6_parabola(rows));
  emit("fig7_relerr.png", fig7_relerr(rows));
  emit("maxrel_vs_n.png", maxrel_vs_n(rows));

  const std::string summary = paper_summary_markdown(table, "brdfsim paper --out " + out_dir);
  util::write_file_atomic((fs::path(out_dir) / "summary.md").string(), summary);
  std::cerr << "paper: wrote summary.md\npaper: done, 8 files in " << out_dir << "\n";
}

}  // namespace brdf::report
