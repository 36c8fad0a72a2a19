// `brdfsim design`: the search of sim/flow/design.hpp, its sweeps and tool runs.
#include "sim/flow/design.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/tradeoff.hpp"
#include "sim/flow/tradeoff_progress.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/sweep.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/timer.hpp"

namespace brdf::sim::design {
namespace {

using tradeoff::Progress;

// Expected seconds of each step, for the ETA only: a screen and a golden sweep per candidate,
// each tool run (generic synth, synth_ice40, nextpnr: 25 to 130 s measured on a loaded
// machine), the winner's RTL sweep with its model build.
constexpr double kScreenWeight = 0.05, kSweepWeight = 3, kToolWeight = 40, kRtlWeight = 150;
// Exhaustive golden sweeps before the search gives up on finding `finalists` that pass.
constexpr std::size_t kSweepLimit = 60;

bool device_cost(const Options& o) { return o.device != "generic"; }

// The progress steps of one configuration's tool runs (the names run_tools announces).
void add_tool_steps(Progress& prog, const arch::Config& a, const Options& o) {
  prog.add("yosys " + a.name, kToolWeight);
  if (!device_cost(o)) return;
  const std::string label = pnr::find_device(o.device)->label;
  prog.add("yosys " + a.name + " " + label, kToolWeight);
  prog.add("nextpnr-ice40 " + a.name + " " + label, kToolWeight);
}

Accuracy accuracy(const SweepResult& s) {
  Accuracy a;
  for (const auto& [n, st] : s.per_n) a.max_abs = std::max(a.max_abs, st.max_abs);
  a.not_nearest = s.not_nearest();
  return a;
}

// The golden model alone over `n_codes` (empty: every n code).
Accuracy golden_accuracy(const arch::Config& a, const std::vector<std::uint32_t>& n_codes,
                         unsigned threads) {
  SweepConfig cfg = sweep_config(a);
  cfg.rtl = false;
  cfg.progress = false;
  cfg.threads = threads;
  if (!n_codes.empty()) cfg.n_codes = n_codes;
  return accuracy(run_sweep(cfg));
}

tradeoff::ToolContext tool_context(const Options& o, Progress& prog, bool cache_only) {
  const bool dev = device_cost(o);
  tradeoff::ToolContext ctx = tradeoff::tool_context(
      o.cache_dir, dev ? std::vector<std::string>{o.device} : std::vector<std::string>{}, dev, "");
  ctx.cache_only = cache_only;
  if (!cache_only) {
    ctx.started = [&prog](const std::string& w) { prog.started(w); };
    ctx.finished = [&prog](const std::string& w, bool c) { prog.finished(w, c); };
  }
  return ctx;
}

// A tool result into a candidate's measured cost (the one device's figures).
void take_cost(const tradeoff::ToolResult& t, const Options& o, Candidate& c) {
  c.cells = t.yosys_cells;
  if (t.pnr.empty()) return;
  const tradeoff::PnrResult& p = t.pnr.front();
  c.lcs = p.lcs, c.dsps = p.dsps, c.rams = p.rams, c.fmax_mhz = p.fmax_mhz;
  if (!p.fmax_mhz) c.note = p.note.empty() ? "does not fit" : p.note;
  if (p.fmax_mhz && o.min_fmax && *p.fmax_mhz < *o.min_fmax) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.1f MHz, under --min-fmax %.1f", *p.fmax_mhz, *o.min_fmax);
    c.note = buf;
  }
}

// The figure the cost model fits: LCs on a device, generic cells otherwise; none when it did
// not fit (its LC count is not a cost of a working unit).
std::optional<double> model_cost(const Candidate& c, const Options& o) {
  if (!device_cost(o)) return c.cells ? std::optional<double>(double(*c.cells)) : std::nullopt;
  if (!c.fmax_mhz || !c.lcs) return std::nullopt;
  return double(*c.lcs);
}

// Configurations of `family` at the width whose tool runs the cache holds: the manifest's, and
// every knob configuration named by a cache file ("faithful-w16-l5-e7-f17-yosys-<hash>.log").
std::vector<const arch::Config*> cached_configs(const Options& o, const std::string& family) {
  std::set<const arch::Config*> out;
  for (const arch::Config& a : arch::all()) {
    if (a.family == family && a.cos_width == o.cos_width) out.insert(&a);
  }
  const std::regex re("(" + family + ")-w(\\d+)-l(\\d+)-e(\\d+)-f(\\d+)-yosys-[0-9a-f]+\\.log");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(o.cache_dir, ec)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (!std::regex_match(n, m, re) || std::stoi(m[2]) != o.cos_width) continue;
    const arch::Config* a =
        arch::find(family + ":w=" + std::string(m[2]) + ",l=" + std::string(m[3]) +
                   ",e=" + std::string(m[4]) + ",f=" + std::string(m[5]));
    if (a) out.insert(a);
  }
  return {out.begin(), out.end()};
}

// Runs the trade-off's tools on `archs` (jobs at once), each into a candidate.
std::vector<Candidate> measure(const std::vector<const arch::Config*>& archs, const Options& o,
                               Progress& prog, bool cache_only) {
  const tradeoff::ToolContext ctx = tool_context(o, prog, cache_only);
  std::vector<Candidate> out(archs.size());
  util::parallel_for(archs.size(), o.jobs, [&](std::size_t k) {
    out[k].arch = archs[k];
    take_cost(tradeoff::run_tools(ctx, *archs[k]), o, out[k]);
  });
  return out;
}

// The cost model of the knob families in `families` (each with its survivors of the screen):
// fitted on the cache, topped up with calibration syntheses where a family has fewer than three
// points.
CostFit calibrate(const std::map<std::string, std::vector<const arch::Config*>>& families,
                  const Options& o, Progress& prog, Result& res) {
  std::vector<CostPoint> points;
  for (const auto& [fam, survivors] : families) {
    std::vector<Candidate> have = measure(cached_configs(o, fam), o, prog, true);
    std::size_t n = 0;
    for (const Candidate& c : have) {
      if (const auto v = model_cost(c, o)) points.push_back({c.arch, *v}), ++n;
    }
    if (n >= 3) continue;
    std::vector<const arch::Config*> more;
    for (const arch::Config* a : calibration_specs(survivors)) {
      const bool known = std::any_of(points.begin(), points.end(),
                                     [&](const CostPoint& p) { return p.arch == a; });
      if (!known) more.push_back(a), add_tool_steps(prog, *a, o);
    }
    res.calibrated += more.size();
    for (const Candidate& c : measure(more, o, prog, false)) {
      if (const auto v = model_cost(c, o)) points.push_back({c.arch, *v});
    }
  }
  return CostFit(points);
}

// The screen of every candidate, in steps of kScreenStep candidates on the progress line.
void screen(std::vector<Candidate>& cands, Progress& prog) {
  constexpr std::size_t kScreenStep = 50;
  const std::vector<std::uint32_t> slice = tradeoff::quick_n_codes();
  std::vector<std::string> steps;
  for (std::size_t lo = 0; lo < cands.size(); lo += kScreenStep) {
    const std::size_t hi = std::min(cands.size(), lo + kScreenStep);
    steps.push_back("screen " + std::to_string(lo + 1) + "-" + std::to_string(hi) + " of " +
                    std::to_string(cands.size()));
    prog.add(steps.back(), double(hi - lo) * kScreenWeight);
  }
  for (std::size_t lo = 0, s = 0; lo < cands.size(); lo += kScreenStep, ++s) {
    prog.started(steps[s]);
    for (std::size_t k = lo; k < std::min(cands.size(), lo + kScreenStep); ++k) {
      cands[k].screen = golden_accuracy(*cands[k].arch, slice, 0);
    }
    prog.finished(steps[s], false);
  }
}

// The exhaustive golden sweep of candidate c (once), as a progress step.
bool passes(Candidate& c, const Options& o, Progress& prog, Result& res) {
  if (!c.swept) {
    const std::string what = "golden sweep " + c.arch->name;
    prog.add(what, kSweepWeight);
    prog.started(what);
    c.swept = golden_accuracy(*c.arch, {}, 0);
    prog.finished(what, false);
    ++res.swept;
  }
  return o.target.met(*c.swept);
}

// A knob family is worth calibrating only when one of its kGateSweeps most accurate survivors
// of the screen passes the exhaustive sweep: the screen's slice can miss the worst n by far
// (exp2log2 at l = 10, f = 24 passes the faithful screen and fails the sweep).
bool family_can_meet(std::vector<Candidate>& cands, std::vector<std::size_t> idx, const Options& o,
                     Progress& prog, Result& res) {
  constexpr std::size_t kGateSweeps = 3;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return cands[a].screen->max_abs < cands[b].screen->max_abs;
  });
  for (std::size_t k = 0; k < std::min(kGateSweeps, idx.size()); ++k) {
    if (passes(cands[idx[k]], o, prog, res)) return true;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", cands[idx.front()].swept->max_abs);
  res.dropped.push_back(cands[idx.front()].arch->family + ": its " +
                        std::to_string(std::min(kGateSweeps, idx.size())) +
                        " most accurate on the screen fail the exhaustive sweep (best " + buf +
                        ")");
  return false;
}

// Predicted cost of every survivor: the fit for a knob family, the measurement for a knobless
// one (synthesised here; a knobless candidate that does not fit drops out).
std::vector<std::size_t> cost_order(std::vector<Candidate>& cands,
                                    const std::vector<std::size_t>& alive, const Options& o,
                                    Progress& prog, Result& res) {
  std::map<std::string, std::vector<std::size_t>> by_family;
  std::vector<const arch::Config*> single;
  for (std::size_t i : alive) {
    if (!knob_family(*cands[i].arch)) {
      single.push_back(cands[i].arch), add_tool_steps(prog, *cands[i].arch, o);
    } else {
      by_family[cands[i].arch->family].push_back(i);
    }
  }
  std::map<std::string, std::vector<const arch::Config*>> knob_families;
  for (const auto& [fam, idx] : by_family) {
    if (!family_can_meet(cands, idx, o, prog, res)) continue;
    for (std::size_t i : idx) knob_families[fam].push_back(cands[i].arch);
  }
  const CostFit fit = calibrate(knob_families, o, prog, res);
  const std::vector<Candidate> measured = measure(single, o, prog, false);
  std::vector<std::size_t> order;
  for (std::size_t i : alive) {
    Candidate& c = cands[i];
    const auto m = std::find_if(measured.begin(), measured.end(),
                                [&](const Candidate& x) { return x.arch == c.arch; });
    if (m != measured.end()) {
      const Candidate keep = c;
      c = *m;
      c.screen = keep.screen, c.swept = keep.swept;
      c.predicted = model_cost(c, o);
    } else {
      if (knob_families.count(c.arch->family)) c.predicted = fit.predict(*c.arch);
    }
    if (c.predicted) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return *cands[a].predicted < *cands[b].predicted;
  });
  return order;
}

// The finalists' syntheses (those not measured yet), then their order by measured cost: those
// that fit (and meet --min-fmax) first.
std::vector<Candidate> rank_finalists(std::vector<Candidate> fin, const Options& o,
                                      Progress& prog) {
  std::vector<const arch::Config*> todo;
  for (const Candidate& c : fin) {
    if (!c.measured_cost()) todo.push_back(c.arch), add_tool_steps(prog, *c.arch, o);
  }
  const std::vector<Candidate> m = measure(todo, o, prog, false);
  for (Candidate& c : fin) {
    for (const Candidate& x : m) {
      if (x.arch != c.arch) continue;
      const Candidate keep = c;
      c = x;
      c.screen = keep.screen, c.swept = keep.swept, c.predicted = keep.predicted;
    }
  }
  const bool dev = device_cost(o);
  auto usable = [&](const Candidate& c) {
    return c.note.empty() && (dev ? c.lcs.has_value() : c.cells.has_value());
  };
  std::stable_sort(fin.begin(), fin.end(), [&](const Candidate& a, const Candidate& b) {
    if (usable(a) != usable(b)) return usable(a);
    return cost_key(a, dev) < cost_key(b, dev);
  });
  return fin;
}

// The exhaustive RTL sweep of the first usable finalist with 0 mismatches: the winner.
std::optional<std::size_t> pick_winner(std::vector<Candidate>& ranked, Progress& prog) {
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    Candidate& c = ranked[k];
    if (!c.note.empty() || !c.measured_cost()) continue;
    const std::string what = "RTL sweep " + c.arch->name;
    prog.add(what, kRtlWeight);
    prog.started(what);
    SweepConfig cfg = sweep_config(*c.arch);
    cfg.progress = false;
    const SweepResult s = run_sweep(cfg);
    prog.finished(what, false);
    c.rtl_vectors = s.vectors, c.rtl_mismatches = s.mismatches;
    if (s.mismatches == 0) return k;
    c.note = std::to_string(s.mismatches) + " RTL mismatches";
  }
  return std::nullopt;
}

// Why there is no winner, in one sentence for the report.
std::string why_none(const std::vector<Candidate>& cands, const Result& res, const Options& o) {
  const Candidate* best = nullptr;
  for (const Candidate& c : cands) {
    if (c.screen && (!best || c.screen->max_abs < best->screen->max_abs)) best = &c;
  }
  char buf[160];
  if (res.screen_passed == 0) {
    std::snprintf(buf, sizeof buf,
                  "the most accurate, %s, has max abs %.3g on the screen's n codes alone",
                  best ? best->arch->name.c_str() : "-", best ? best->screen->max_abs : 0.0);
    return "no configuration of " + std::to_string(res.screened) + " at " +
           std::to_string(o.cos_width) + " bits meets " + o.target.text + ": " + buf;
  }
  if (res.ranked.empty()) {
    return std::to_string(res.screen_passed) + " passed the screen, but none of the " +
           std::to_string(res.swept) + " swept exhaustively (cheapest first) meets " +
           o.target.text;
  }
  std::string notes;
  for (const Candidate& c : res.ranked)
    notes += (notes.empty() ? "" : "; ") + c.arch->name + ": " + c.note;
  return "no finalist is usable on " + o.device + " (" + notes + ")";
}

}  // namespace

Result run(const Options& options) {
  Options o = options;
  if (o.cache_dir.empty()) o.cache_dir = util::cache_root();
  util::ensure_dir(o.cache_dir);
  const util::Stopwatch clock;
  Progress prog(o.progress, "design");
  Result res;
  std::vector<Candidate> cands;
  for (const arch::Config* a : candidates(o.cos_width)) {
    cands.emplace_back();
    cands.back().arch = a;
  }
  res.screened = cands.size();
  screen(cands, prog);
  std::vector<std::size_t> alive;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (o.target.met(*cands[i].screen)) alive.push_back(i);
  }
  res.screen_passed = alive.size();
  const std::vector<std::size_t> order = cost_order(cands, alive, o, prog, res);
  const std::vector<std::size_t> pass =
      sweep_in_order(order, o.finalists, kSweepLimit,
                     [&](std::size_t i) { return passes(cands[i], o, prog, res); });
  std::vector<Candidate> fin;
  for (std::size_t i : pass) fin.push_back(cands[i]);
  res.ranked = rank_finalists(fin, o, prog);
  res.winner = pick_winner(res.ranked, prog);
  if (!res.winner) res.why_none = why_none(cands, res, o);
  res.wall_s = clock.seconds();
  return res;
}

}  // namespace brdf::sim::design
