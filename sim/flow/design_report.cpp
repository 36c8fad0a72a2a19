// The report of `brdfsim design`: design.json and the table on stdout.
#include <cstdio>
#include <sstream>

#include "sim/flow/design.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/util/provenance.hpp"

namespace brdf::sim::design {
namespace {

constexpr double kLsb = 1.0 / 32768;  // one Q1.15 output LSB

template <class T>
nlohmann::ordered_json opt(const std::optional<T>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

nlohmann::ordered_json candidate_json(const Candidate& c) {
  nlohmann::ordered_json j;
  j["arch"] = c.arch->name;
  j["family"] = c.arch->family;
  j["manifest_line"] = manifest_line(*c.arch);
  const nlohmann::ordered_json none;  // exhaustive golden sweep:
  j["max_abs"] = c.swept ? nlohmann::ordered_json(c.swept->max_abs) : none;
  j["max_abs_lsb"] = c.swept ? nlohmann::ordered_json(c.swept->max_abs / kLsb) : none;
  j["not_nearest"] = c.swept ? nlohmann::ordered_json(c.swept->not_nearest) : none;
  j["multipliers"] = arch::multiplier_count(*c.arch);
  j["table_bits"] = c.arch->table_bits;
  j["latency_cycles"] = c.arch->latency_cycles;
  j["predicted_cost"] = opt(c.predicted);
  j["yosys_cells"] = opt(c.cells);
  j["lcs"] = opt(c.lcs);
  j["dsps"] = opt(c.dsps);
  j["rams"] = opt(c.rams);
  j["fmax_mhz"] = opt(c.fmax_mhz);
  j["rtl_vectors"] = opt(c.rtl_vectors);
  j["rtl_mismatches"] = opt(c.rtl_mismatches);
  j["note"] = c.note;
  return j;
}

std::string num(const std::optional<long>& v) { return v ? tradeoff::with_commas(*v) : "-"; }

}  // namespace

nlohmann::ordered_json to_json(const Result& r, const Options& o) {
  nlohmann::ordered_json j;
  j["provenance"] = util::provenance();
  j["target"] = {{"max_abs", o.target.max_abs},
                 {"strict", o.target.strict},
                 {"nearest", o.target.nearest},
                 {"text", o.target.text}};
  j["cos_width"] = o.cos_width;
  j["device"] = o.device;
  j["min_fmax_mhz"] = opt(o.min_fmax);
  j["winner"] = r.winner ? candidate_json(r.ranked[*r.winner]) : nlohmann::ordered_json();
  nlohmann::ordered_json others = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.ranked.size(); ++k) {
    if (!r.winner || k != *r.winner) others.push_back(candidate_json(r.ranked[k]));
  }
  j["runners_up"] = others;
  j["why_none"] = r.why_none;
  j["families_dropped"] = r.dropped;
  j["search"] = {{"candidates", r.screened},
                 {"passed_screen", r.screen_passed},
                 {"golden_sweeps", r.swept},
                 {"calibration_syntheses", r.calibrated},
                 {"wall_s", r.wall_s}};
  return j;
}

std::string to_table(const Result& r, const Options& o) {
  const bool dev = o.device != "generic";
  std::ostringstream s;
  s << "target: " << o.target.text << ", " << o.cos_width << "-bit input, cost: "
    << (dev ? o.device + " LC, then DSP, then EBR" : std::string("Yosys generic cells")) << "\n\n";
  s << "| | arch | max abs | LSB | predicted | Yosys cells |"
    << (dev ? " LC | DSP | EBR | MHz |" : "")
    << " RTL mismatches | note |\n|---|---|---:|---:|---:|---:|"
    << (dev ? "---:|---:|---:|---:|" : "") << "---:|---|\n";
  char buf[256];
  for (std::size_t k = 0; k < r.ranked.size(); ++k) {
    const Candidate& c = r.ranked[k];
    std::snprintf(buf, sizeof buf, "| %s | %s | %.3g | %.2f | %.0f | %s |",
                  r.winner && k == *r.winner ? "**winner**" : "", c.arch->name.c_str(),
                  c.swept.value_or(Accuracy{}).max_abs, c.swept.value_or(Accuracy{}).max_abs / kLsb,
                  c.predicted.value_or(0), num(c.cells).c_str());
    s << buf;
    if (dev) {
      char mhz[32] = "-";
      if (c.fmax_mhz) std::snprintf(mhz, sizeof mhz, "%.1f", *c.fmax_mhz);
      std::snprintf(buf, sizeof buf, " %s | %s | %s | %s |", num(c.lcs).c_str(),
                    num(c.dsps).c_str(), num(c.rams).c_str(), mhz);
      s << buf;
    }
    s << " " << (c.rtl_mismatches ? std::to_string(*c.rtl_mismatches) : std::string("-")) << " | "
      << c.note << " |\n";
  }
  std::snprintf(buf, sizeof buf,
                "\n%zu candidates, %zu passed the screen, %zu golden sweeps, %zu calibration "
                "syntheses, %.0f s\n",
                r.screened, r.screen_passed, r.swept, r.calibrated, r.wall_s);
  s << buf;
  for (const std::string& d : r.dropped) s << "left out: " << d << "\n";
  if (r.winner) {
    s << "winner: --arch " << r.ranked[*r.winner].arch->name << "\n"
      << "manifest line: " << manifest_line(*r.ranked[*r.winner].arch) << "\n";
  } else {
    s << "no winner: " << r.why_none << "\n";
  }
  return s.str();
}

}  // namespace brdf::sim::design
