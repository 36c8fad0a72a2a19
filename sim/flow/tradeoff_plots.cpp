// The Pareto plots of `brdfsim tradeoff` (write_plots): one colour per architecture family,
// labelled points, a staircase through the frontier, the 1/1024 target; split from tradeoff.cpp,
// which runs the sweeps, synthesis and place and route and writes the tables.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "model/formats.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/tradeoff.hpp"
#include "sim/report/plot.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::tradeoff {
namespace {

struct Label {
  double x, y;
  std::string text;
};

double decade_below(double v) { return std::pow(10.0, std::floor(std::log10(v))); }
double decade_above(double v) { return std::pow(10.0, std::ceil(std::log10(v))); }

// Label placement: gnuplot has none, so each label takes the first of a few positions around
// its point whose box (estimated from the panel's size and ranges) overlaps no label placed
// before it. Label font 9 pt: about 6.3 px a character, 14 px a line.
constexpr double kLabelCharPx = 6.3, kLabelLinePx = 14.0;

std::vector<std::string> label_commands(const std::vector<Label>& labels, const report::Plot& p,
                                        const report::Figure& fig) {
  std::vector<std::string> cmds;
  if (!p.xrange || !p.yrange) return cmds;
  // Plot area: the panel less fixed margins (11 + 3 characters of 13 pt), titles and tick rows.
  const double w = fig.width_px / double(fig.cols) - 14 * 0.7 * fig.font_pt;
  const double h = fig.height_px / double(fig.rows) - 150.0;
  auto frac = [](double v, double lo, double hi, bool lg) {
    return lg ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
  };
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> taken;
  for (const report::Series& sr : p.series) {  // every point is in the way too (about 8 px)
    if (sr.style != report::Style::kPoints) continue;
    for (size_t i = 0; i < sr.x.size(); ++i) {
      const double px = frac(sr.x[i], p.xrange->lo, p.xrange->hi, p.logx) * w;
      const double py = frac(sr.y[i], p.yrange->lo, p.yrange->hi, p.logy) * h;
      taken.push_back({px - 4, py - 4, px + 4, py + 4});
    }
  }
  // (dx, dy) in label characters / lines from the point; right: the text ends there.
  struct Spot {
    double dx, dy;
    bool right;
  };
  static const Spot kSpots[] = {{0.8, 0.0, false}, {0.8, 0.9, false},  {0.8, -0.9, false},
                                {-0.8, 0.0, true}, {-0.8, 0.9, true},  {-0.8, -0.9, true},
                                {0.8, 1.8, false}, {0.8, -1.8, false}, {-0.8, 1.8, true},
                                {-0.8, -1.8, true}};
  for (const Label& l : labels) {
    const double px = frac(l.x, p.xrange->lo, p.xrange->hi, p.logx) * w;
    const double py = frac(l.y, p.yrange->lo, p.yrange->hi, p.logy) * h;
    const double tw = kLabelCharPx * static_cast<double>(l.text.size());
    const Spot* pick = &kSpots[0];
    Box pick_box{};
    for (const Spot& s : kSpots) {
      const double ax = px + s.dx * kLabelCharPx;
      const double cy = py + s.dy * kLabelLinePx;
      const Box b{s.right ? ax - tw : ax, cy - 0.5 * kLabelLinePx, s.right ? ax : ax + tw,
                  cy + 0.5 * kLabelLinePx};
      bool clash = b.x0 < 0 || b.x1 > w;
      for (const Box& t : taken) {
        clash |= b.x0 < t.x1 && t.x0 < b.x1 && b.y0 < t.y1 && t.y0 < b.y1;
      }
      if (&s == &kSpots[0]) pick_box = b;
      if (!clash) {
        pick = &s;
        pick_box = b;
        break;
      }
    }
    taken.push_back(pick_box);
    char buf[160];
    // gnuplot's "offset char" counts characters of the terminal font (13 pt): scale the label's.
    const double k = 9.0 / fig.font_pt;
    std::snprintf(buf, sizeof buf, " at first %.9g, first %.9g offset char %.2f,%.2f %s", l.x, l.y,
                  pick->dx * k, pick->dy * k, pick->right ? "right" : "left");
    cmds.push_back("set label " + report::gp_quote(l.text) + buf +
                   " front font ',9' textcolor rgb '#333333'");
  }
  return cmds;
}

// gnuplot puts only decade tics on a log axis: a short axis gets the finest of a few mantissa
// sets whose tic labels (13 pt digits, about 9 px each) keep apart.
std::string log_xtics(const report::Plot& p, const report::Figure& fig) {
  if (!p.logx || !p.xrange) return "";
  const double lo = p.xrange->lo, hi = p.xrange->hi;
  const double w = fig.width_px / double(fig.cols) - 14 * 0.7 * fig.font_pt;
  static const std::vector<std::vector<double>> kSets = {
      {1, 1.5, 2, 3, 4, 5, 7}, {1, 2, 3, 5}, {1, 2, 5}, {1, 3}, {1}};
  for (const auto& set : kSets) {
    std::vector<double> tics;
    for (double dec = decade_below(lo); dec <= hi; dec *= 10) {
      for (double m : set) {
        if (m * dec >= lo && m * dec <= hi) tics.push_back(m * dec);
      }
    }
    bool apart = true;
    for (size_t i = 1; i < tics.size(); ++i) {
      char a[32], b[32];
      const int la = std::snprintf(a, sizeof a, "%g", tics[i - 1]),
                lb = std::snprintf(b, sizeof b, "%g", tics[i]);
      const double gap = std::log(tics[i] / tics[i - 1]) / std::log(hi / lo) * w;
      apart &= gap > 0.7 * fig.font_pt * (0.5 * (la + lb) + 1.5);
    }
    if (!apart && set.size() > 1) continue;
    std::string t;
    for (double v : tics) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s'%g' %.9g", t.empty() ? "" : ", ", v, v);
      t += buf;
    }
    return t.empty() ? "" : "\nset xtics (" + t + ")";
  }
  return "";
}

// report::Plot has no point labels and no tick format: both go into report::gnuplot_script()'s
// output just before each panel's plot command ("plot $p<panel>s0 "), after that panel's
// `unset label`.
void render_labelled(const report::Figure& fig, const std::vector<std::vector<Label>>& labels,
                     const std::string& png) {
  const std::string tmp = png + ".tmp.png";
  std::string script = report::gnuplot_script(fig, tmp);
  for (size_t pi = 0; pi < fig.panels.size(); ++pi) {
    const std::string anchor = "\nplot $p" + std::to_string(pi) + "s0 ";
    const size_t at = script.find(anchor);
    if (at == std::string::npos) continue;  // the script's form changed: draw without labels
    std::string ls = "\nset format y '%g'" + log_xtics(fig.panels[pi], fig);
    if (pi < labels.size()) {
      for (const std::string& c : label_commands(labels[pi], fig.panels[pi], fig)) ls += "\n" + c;
    }
    script.insert(at, ls);
  }
  const std::string gp = png + ".tmp.gp";
  util::write_file_atomic(gp, script);
  const util::CmdResult r = util::run_cmd("gnuplot " + util::shell_quote(gp) + " 2>&1");
  std::remove(gp.c_str());
  if (r.status != 0 || !util::exists(tmp)) {
    std::remove(tmp.c_str());
    throw std::runtime_error("gnuplot failed for " + png + ": " + r.out);
  }
  util::replace_file(tmp, png);
}

// The part of a configuration's name that tells it from its family: "exp2log2-w16-l8-e6-f22"
// -> "w16-l8-e6-f22"; a family's own name stays.
std::string short_name(const Row& r) {
  const std::string pre = r.family + "-";
  return r.arch.compare(0, pre.size(), pre) == 0 ? r.arch.substr(pre.size()) : r.arch;
}

}  // namespace

void write_plots(const std::vector<Row>& rows, const std::string& dir) {
  // One colour per architecture family (its key entry names the family and, for a family of
  // several configurations, their count) on a log error axis; left max abs, right rms (which
  // separates paper and cheb-rom, equal in max abs: both cut the tail); a staircase through the
  // Pareto points. Labels: every point of a one-row family, and in a family of configurations
  // the family's default and the points on the panel's frontier (the rest are in tradeoff.md).
  static const char* const kFamilyColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                               "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                               "#bcbd22", "#17becf"};
  std::vector<std::string> families;
  std::map<std::string, int> family_rows;
  for (const Row& r : rows) {
    if (r.cos_width != kCos.width) continue;  // not drawn (see panel)
    if (family_rows[r.family]++ == 0) families.push_back(r.family);
  }
  auto colour = [&](const std::string& fam) {
    const auto i = std::find(families.begin(), families.end(), fam) - families.begin();
    return std::string(kFamilyColours[i % 10]);
  };

  using XOf = double (*)(const Row&);
  auto panel = [&](const std::string& xlabel, XOf xof, bool logx, bool rms,
                   std::vector<Label>& labels) {
    report::Plot p;
    p.xlabel = xlabel;
    p.ylabel = rms ? "rms error against cos^n" : "max abs error against cos^n";
    p.title = rms ? "rms error" : "max abs error";
    p.logy = true;
    p.logx = logx;
    // The key, two columns, sits in the max-abs panel's bottom left, kept empty by a y range
    // that leaves the lowest quarter of the panel below every point; the rms panel uses the
    // same colours.
    p.key = rms ? "off" : "bottom left maxrows 5 font ',11'";
    std::vector<std::pair<double, double>> pts;
    std::set<std::string> keyed;
    std::vector<const Row*> shown;
    for (const Row& r : rows) {
      const double x = xof(r);
      // Other input widths answer another question (knobs.png, input_width.png).
      if (!(x > 0) || r.cos_width != kCos.width) continue;
      const double y = std::max(rms ? r.rms : r.max_abs, 1e-7);
      report::Series s;
      if (keyed.insert(r.family).second) {
        const int n = family_rows[r.family];
        s.name = r.family + (n > 1 ? " (" + std::to_string(n) + " configs)" : "");
      }
      s.x = {x};
      s.y = {y};
      s.style = report::Style::kPoints;
      s.color = colour(r.family);
      s.width = r.arch == r.family ? 3.0 : 2.2;  // a family's default slightly larger
      p.series.push_back(s);
      pts.push_back({x, y});
      shown.push_back(&r);
    }
    if (!pts.empty()) {
      double lo = INFINITY, hi = 0;
      for (const auto& pt : pts) lo = std::min(lo, pt.second), hi = std::max(hi, pt.second);
      // rms: a third of the lowest point, so rows just above a decade are not on the axis.
      p.yrange = rms ? report::Range{decade_below(lo / 3), decade_above(hi)}
                     : report::Range{decade_below(std::pow(10.0, std::log10(lo) / 0.75)), 1.0};
    }
    std::vector<std::pair<double, double>> sorted = pts;
    std::sort(sorted.begin(), sorted.end());
    report::Series f;
    f.name = "Pareto frontier";
    f.style = report::Style::kDashed;
    f.color = "gray50";
    f.width = 1.5;
    double best = INFINITY;
    std::set<std::pair<double, double>> frontier;
    for (const auto& [x, y] : sorted) {
      if (y < best) {
        if (!f.x.empty()) f.x.push_back(x), f.y.push_back(best);  // the step down happens at x
        f.x.push_back(x);
        f.y.push_back(y);
        frontier.insert({x, y});
        best = y;
      }
    }
    if (f.x.size() > 1) p.series.push_back(f);
    if (!rms) p.hlines.push_back({kTargetMaxAbs, "1/1024", "gray40", 0.02});
    if (!rms) p.hlines.push_back({kFaithfulMaxAbs, "2^-15", "gray40", 0.02});
    // Frontier labels first: they get the best spots.
    for (int pass = 0; pass < 2; ++pass) {
      for (size_t i = 0; i < shown.size(); ++i) {
        const Row& r = *shown[i];
        const bool on = frontier.count(pts[i]) > 0;
        if ((pass == 0) != on) continue;
        if (r.recommended || r.recommended_faithful) {
          labels.push_back(
              {pts[i].first, pts[i].second,
               (r.recommended ? "recommended: " : "recommended faithful: ") + short_name(r)});
        } else if (on || family_rows[r.family] == 1 || r.arch == r.family) {
          labels.push_back({pts[i].first, pts[i].second, short_name(r)});
        }
      }
    }
    return p;
  };
  auto figure = [&](const std::string& title, const std::string& xlabel, XOf xof, bool logx,
                    std::optional<report::Range> xr, const std::string& png) {
    report::Figure fig;
    fig.title = title;
    fig.cols = 2;
    fig.width_px = 1600;
    fig.height_px = 760;
    std::vector<std::vector<Label>> labels(2);
    fig.panels = {panel(xlabel, xof, logx, false, labels[0]),
                  panel(xlabel, xof, logx, true, labels[1])};
    // Room right of the largest x for its label.
    if (!xr) {
      double lo = INFINITY, hi = 0;
      for (const Row& r : rows) {
        const double x = xof(r);
        if (x > 0) lo = std::min(lo, x), hi = std::max(hi, x);
      }
      if (hi > 0) xr = logx ? report::Range{lo / 1.3, hi * 1.8} : report::Range{0, hi * 1.25};
    }
    for (auto& p : fig.panels) p.xrange = xr;
    if (fig.panels[0].series.empty()) return;  // nothing has this x
    render_labelled(fig, labels, dir + "/" + png);
  };

  std::string unplaced, primary;
  bool have_ns = false;
  for (const Row& r : rows) {
    if (!r.pnr.empty()) primary = pnr::find_device(r.pnr.front().device)->label;
    if (r.latency_ns) {
      have_ns = true;
    } else if (!r.pnr.empty()) {
      unplaced += (unplaced.empty() ? "" : ", ") + r.arch;
    }
  }
  const std::string cycles_title =
      "Accuracy vs latency in cycles (every architecture fully pipelined, 1 result per clock)";
  if (have_ns) {
    figure(
        "Accuracy vs latency at the iCE40 " + primary +
            " Fmax (register-wrapped unit, post-route)" +
            (unplaced.empty() ? "" : "; no Fmax, not shown: " + unplaced),
        "latency (ns) = latency cycles x 1000 / Fmax MHz on iCE40 " + primary,
        [](const Row& r) { return r.latency_ns ? *r.latency_ns : 0.0; }, true, std::nullopt,
        "pareto_latency.png");
    figure(
        cycles_title, "latency (cycles)", [](const Row& r) { return double(r.latency_cycles); },
        false, report::Range{0, 12}, "pareto_latency_cycles.png");
  } else {
    std::remove((dir + "/pareto_latency_cycles.png").c_str());  // a previous run's, now stale
    figure(
        cycles_title, "latency (clock cycles; no place and route, so no Fmax and no ns)",
        [](const Row& r) { return double(r.latency_cycles); }, false, report::Range{0, 12},
        "pareto_latency.png");
  }
  bool have_cells = false;
  for (const Row& r : rows) have_cells |= r.yosys_cells.has_value();
  if (have_cells) {
    figure(
        "Accuracy vs area (Yosys generic cells after synth -flatten)", "Yosys generic cells",
        [](const Row& r) { return r.yosys_cells ? double(*r.yosys_cells) : 0.0; }, true,
        std::nullopt, "pareto_area.png");
  }
  bool have_asic = false;
  for (const Row& r : rows) have_asic |= r.asic_area_um2.has_value();
  if (have_asic) {
    figure(
        "Accuracy vs ASIC area (OSU 0.18 um, academic library, typical corner; no wires: for "
        "ranking)",
        "area (mm2), OSU 0.18 um standard cells",
        [](const Row& r) { return r.asic_area_um2 ? *r.asic_area_um2 * 1e-6 : 0.0; }, true,
        std::nullopt, "pareto_asic_area.png");
  }
  bool have_energy = false;
  for (const Row& r : rows) have_energy |= r.energy_pj.has_value();
  if (have_energy) {
    figure(
        "Accuracy vs energy per fragment (OSU 0.18 um, 1.8 V; zero-delay toggles over 1 M random "
        "fragments: a lower bound)",
        "pJ per fragment, OSU 0.18 um",
        [](const Row& r) { return r.energy_pj ? *r.energy_pj : 0.0; }, true, std::nullopt,
        "pareto_energy.png");
  }
}

}  // namespace brdf::sim::tradeoff
