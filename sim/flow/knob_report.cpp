#include "sim/flow/knob_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "model/formats.hpp"
#include "sim/report/plot.hpp"

namespace brdf::sim::tradeoff {
namespace {

std::optional<int> knob(const Row& r, const std::string& k) {
  for (const auto& [name, v] : r.knobs) {
    if (name == k) return v;
  }
  return std::nullopt;
}

// The other knobs' values: rows with equal keys lie on one series of knob k.
std::string others(const Row& r, const std::string& k) {
  std::string key = r.family;
  for (const auto& [name, v] : r.knobs) {
    if (name != k) key += " " + name + "=" + std::to_string(v);
  }
  return key;
}

// Table knobs are drawn against their entry count; the others against their value.
bool is_table(const std::string& k) { return k == "log_bits" || k == "exp_bits"; }
double knob_x(const Row& r, const std::string& k) {
  const int v = *knob(r, k);
  return is_table(k) ? std::ldexp(1.0, v) : double(v);
}
std::string knob_short(const std::string& k) {
  if (k == "log_bits") return "log2 table";
  if (k == "exp_bits") return "exp2 table";
  if (k == "frac") return "fraction bits";
  if (k == "cos_width") return "input width";
  return k;
}
// The fixed knobs of a series, without the family name: "exp_bits=6 frac=22".
std::string fixed_knobs(const Row& r, const std::string& k) {
  const std::string o = others(r, k);
  return o.size() > r.family.size() ? o.substr(r.family.size() + 1) : o;
}
std::string knob_label(const std::string& k) {
  if (k == "log_bits") return "log2 table entries";
  if (k == "exp_bits") return "exp2 table entries";
  if (k == "frac") return "fraction bits of log2 t and n log2 t";
  if (k == "cos_width") return "input width (bits), cos Q1.(w-2)";
  return k;
}

constexpr double kLossless = 1.0 / 1024;  // visually lossless target of the issue
const double kOutHalfLsb = std::ldexp(1.0, -(kOut.frac + 1));  // output rounding alone

}  // namespace

namespace {
// Every series of knob k: rows whose other knobs (and family) agree, 3 rows at least, each
// sorted by k.
std::vector<KnobSeries> knob_groups(const std::vector<Row>& rows, const std::string& k) {
  std::map<std::string, std::vector<const Row*>> groups;
  for (const Row& r : rows) {
    if (knob(r, k)) groups[others(r, k)].push_back(&r);
  }
  std::vector<KnobSeries> out;
  for (const auto& [key, g] : groups) {
    if (g.size() < 3) continue;
    KnobSeries s{k, g};
    std::sort(s.rows.begin(), s.rows.end(),
              [&](const Row* a, const Row* b) { return *knob(*a, k) < *knob(*b, k); });
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace

std::vector<KnobSeries> knob_series(const std::vector<Row>& rows) {
  std::vector<std::string> order;
  for (const Row& r : rows) {
    for (const auto& kv : r.knobs) {
      if (std::find(order.begin(), order.end(), kv.first) == order.end()) order.push_back(kv.first);
    }
  }
  std::vector<KnobSeries> out;
  for (const std::string& k : order) {
    std::vector<KnobSeries> g = knob_groups(rows, k);
    const KnobSeries* best = nullptr;  // the longest series (the first of equal ones)
    for (const KnobSeries& s : g) {
      if (best == nullptr || s.rows.size() > best->rows.size()) best = &s;
    }
    if (best != nullptr) out.push_back(*best);
  }
  return out;
}

void write_knob_plots(const std::vector<Row>& rows, const std::string& dir) {
  const auto series = knob_series(rows);
  if (series.empty()) return;
  report::Figure fig;
  fig.title = "exp2log2: error against each knob (the others fixed)";
  fig.cols = 2;
  fig.rows = static_cast<int>((series.size() + 1) / 2);
  fig.width_px = 1500;
  fig.height_px = 520 * fig.rows;
  for (const KnobSeries& s : series) {
    report::Plot p;
    p.title = knob_short(s.knob) + " (" + fixed_knobs(*s.rows.front(), s.knob) + ")";
    p.xlabel = knob_label(s.knob);
    p.ylabel = "error against cos^n";
    p.logx = is_table(s.knob);
    p.logy = true;
    p.key = "top right";
    auto curve = [&](const std::string& name, double Row::*field, report::Style st) {
      report::Series c;
      c.name = name;
      c.style = st;
      for (const Row* r : s.rows)
        c.x.push_back(knob_x(*r, s.knob)), c.y.push_back(std::max(r->*field, 1e-7));
      p.series.push_back(c);
    };
    curve("max abs (exact input code)", &Row::max_abs, report::Style::kLinesPoints);
    curve("rms (exact input code)", &Row::rms, report::Style::kLinesPoints);
    if (s.knob == "cos_width") {
      // Against the continuous cos a code stands for: here the input's quantisation shows.
      curve("max abs (continuous input)", &Row::max_abs_cell, report::Style::kLinesPoints);
      curve("ideal unit (continuous input): the floor", &Row::max_abs_cell_ideal,
            report::Style::kDashed);
    }
    p.hlines.push_back({kLossless, "1/1024", "gray40", 0.02});
    p.hlines.push_back({kOutHalfLsb, "output 1/2 LSB", "gray60", 0.02});
    // The input-width panel reaches 0.4 (12 bits, continuous input): room above it for the key.
    p.yrange = report::Range{5e-7, s.knob == "cos_width" ? 500.0 : 0.05};
    fig.panels.push_back(p);
  }
  report::render_png(fig, dir + "/knobs.png");

  // Error against n per input width, every family with an input-width series (exp2log2 and
  // faithful): the unit against the continuous input, and the floor.
  const std::vector<KnobSeries> widths = knob_groups(rows, "cos_width");
  if (!widths.empty()) {
    report::Plot p;
    std::string fixed;
    for (const KnobSeries& s : widths)
      fixed += (fixed.empty() ? "" : "; ") + others(*s.rows.front(), s.knob);
    p.title =
        "Input width: max abs error against cos^n of the continuous cos, per n (" + fixed + ")";
    p.xlabel = "n";
    p.ylabel = "max abs error";
    p.logx = p.logy = true;
    p.key = "top left";
    for (const KnobSeries& s : widths) {
      for (const Row* r : s.rows) {
        report::Series unit, ideal;
        unit.name = std::to_string(*knob(*r, "cos_width")) + "-bit input: " + r->family;
        ideal.name = std::to_string(*knob(*r, "cos_width")) + "-bit input: ideal unit (floor)";
        ideal.style = report::Style::kDashed;
        for (const auto& [n, e] : r->per_n_err) {
          unit.x.push_back(n), unit.y.push_back(std::max(e[1], 1e-7));
          ideal.x.push_back(n), ideal.y.push_back(std::max(e[2], 1e-7));
        }
        if (unit.x.empty()) continue;
        const std::size_t colour = p.series.size() / 2;
        static const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                         "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
        unit.color = ideal.color = kColours[colour % 8];
        if (&s != &widths.front()) ideal.name.clear();  // one floor per width: in the legend once
        p.series.push_back(unit);
        p.series.push_back(ideal);
      }
    }
    p.hlines.push_back({kLossless, "1/1024", "gray40", 0.9});
    p.hlines.push_back({std::ldexp(1.0, -kOut.frac), "2^-15", "gray60", 0.9});
    p.yrange = report::Range{1e-6, 1.0};
    if (!p.series.empty()) {
      report::Figure f;
      f.panels = {p};
      f.width_px = 1200;
      f.height_px = 750;
      report::render_png(f, dir + "/input_width.png");
    }
  }
}

std::string knob_markdown(const std::vector<Row>& rows) {
  std::ostringstream s;
  char buf[256];
  for (const KnobSeries& ks : knob_series(rows)) {
    s << "\n### " << knob_label(ks.knob) << " (" << others(*ks.rows.front(), ks.knob) << ")\n\n"
      << "| " << ks.knob
      << " | arch | mismatches | max abs | rms | max abs, continuous input | "
         "ideal unit, continuous input | table bits | Yosys cells "
         "|\n|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row* r : ks.rows) {
      std::snprintf(buf, sizeof buf, "| %d | %s | %llu | %.3g | %.3g | %.3g | %.3g | %lld | ",
                    *knob(*r, ks.knob), r->arch.c_str(),
                    static_cast<unsigned long long>(r->mismatches), r->max_abs, r->rms,
                    r->max_abs_cell, r->max_abs_cell_ideal, static_cast<long long>(r->table_bits));
      s << buf << (r->yosys_cells ? std::to_string(*r->yosys_cells) : "-") << " |\n";
    }
  }
  return s.str();
}

}  // namespace brdf::sim::tradeoff
