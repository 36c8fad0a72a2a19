#include "sim/flow/tradeoff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/flow/asic.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/flow/tradeoff_progress.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/report/plot.hpp"
#include "sim/sweep.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/provenance.hpp"

namespace brdf::sim::tradeoff {
namespace {

// Rough expected seconds of each step on one core, for the ETA only.
constexpr double kYosysWeight = 40, kPnrWeight = 25, kVectorsPerSecond = 8e6;

void fill_row_info(const arch::Config& a, Row& r) {
  r.arch = a.name;
  r.config = a.config;
  r.top = a.top;
  r.family = a.family;
  r.knobs = a.knobs;
  r.params = a.params;
  r.cos_width = a.cos_width;
  r.latency_cycles = a.latency_cycles;
  r.initiation_interval = a.initiation_interval;
  r.multipliers = arch::multiplier_count(a);
  for (const auto& m : a.mults) {
    r.multiplier_widths += (r.multiplier_widths.empty() ? "" : ", ") + std::to_string(m.count) +
                           "x " + std::to_string(m.a_bits) + "x" + std::to_string(m.b_bits);
  }
  r.table_bits = a.table_bits;
}

// The row's error figures from a sweep result.
void fill_sweep(const SweepResult& s, Row& r) {
  r.vectors = s.vectors;
  r.mismatches = s.mismatches;
  r.sweep_s = s.wall_s;
  std::uint64_t count = 0, differ = 0;
  long double sum_sq = 0;
  for (const auto& [n, st] : s.per_n) {
    if (st.max_abs > r.max_abs) r.max_abs = st.max_abs, r.max_abs_n = n;
    r.max_rel_core = std::max(r.max_rel_core, st.max_rel_core);
    r.max_display = std::max(r.max_display, st.max_display);
    r.monotonic_violations += st.monotonic_violations;
    r.not_nearest += st.not_nearest;
    count += st.count;
    differ += st.display_differ;
    sum_sq += static_cast<long double>(st.sum_sq_fx) / 0x1p62L;
    r.max_abs_cell = std::max(r.max_abs_cell, st.max_abs_cell);
    r.max_abs_cell_ideal = std::max(r.max_abs_cell_ideal, st.max_abs_cell_ideal);
    r.per_n_err[n] = {st.max_abs, st.max_abs_cell, st.max_abs_cell_ideal};
  }
  r.rms = count ? static_cast<double>(std::sqrt(sum_sq / count)) : 0.0;
  r.display_share = count ? double(differ) / double(count) : 0.0;
}

// Every sweep field of a row, named once for both directions of the sweep cache: f(name, field).
template <class F>
void for_sweep_fields(Row& r, F f) {
  f("vectors", r.vectors), f("mismatches", r.mismatches), f("sweep_s", r.sweep_s);
  f("max_abs", r.max_abs), f("max_abs_n", r.max_abs_n), f("max_rel_core", r.max_rel_core);
  f("max_display", r.max_display), f("monotonic_violations", r.monotonic_violations);
  f("not_nearest", r.not_nearest);
  f("rms", r.rms), f("display_share", r.display_share);
  f("max_abs_cell", r.max_abs_cell), f("max_abs_cell_ideal", r.max_abs_cell_ideal);
}

// The cached form (nlohmann writes doubles so that they read back to the same bits).
nlohmann::json sweep_fields(Row r) {
  nlohmann::json j;
  for_sweep_fields(r, [&](const char* k, const auto& v) { j[k] = v; });
  for (const auto& [n, e] : r.per_n_err) j["per_n_err"][std::to_string(n)] = e;
  return j;
}

void read_sweep_fields(const nlohmann::json& j, Row& r) {
  for_sweep_fields(r, [&](const char* k, auto& v) { j.at(k).get_to(v); });
  for (const auto& [n, e] : j.at("per_n_err").items())
    r.per_n_err[std::stoi(n)] = e.get<std::array<double, 3>>();
}

SweepConfig row_sweep_config(const arch::Config& a, const Options& opts) {
  SweepConfig cfg = sweep_config(a);
  if (opts.quick) cfg.n_codes = quick_n_codes();
  cfg.threads = opts.threads;
  cfg.progress = false;  // the trade-off's own progress line says which sweep runs
  cfg.cell_error = true;
  return cfg;
}

// The sweep of one row, from the cache when this build has swept the same slice before (the
// executable holds the golden models, the model cache's key names the Verilated one).
void sweep_row(const arch::Config& a, const Options& opts, Progress& prog, Row& r) {
  const SweepConfig cfg = row_sweep_config(a, opts);
  std::string key = "sweep\n" + sweep_build_id(a, true) + "\n" + a.name + " cos " +
                    std::to_string(cfg.cos_lo) + ".." + std::to_string(cfg.cos_hi) +
                    " cell_error n";
  for (std::uint32_t n : cfg.n_codes) key += " " + std::to_string(n);
  const std::string path = entry_path(opts.cache_dir, a.name + "-sweep", key);
  const std::string what = "sweep " + a.name;
  prog.started(what);
  r.sweep_cached = util::exists(path);
  if (r.sweep_cached) {
    read_sweep_fields(nlohmann::json::parse(util::read_file(path)), r);
  } else {
    fill_sweep(run_sweep(cfg), r);
    util::write_file_atomic(path, sweep_fields(r).dump() + "\n");
  }
  prog.finished(what, r.sweep_cached);
}

// The tool runs of every row on opts.jobs threads, announced to the progress line.
std::vector<ToolResult> run_all_tools(const std::vector<const arch::Config*>& archs,
                                      ToolContext ctx, const Options& opts, Progress& prog) {
  ctx.started = [&prog](const std::string& w) { prog.started(w); };
  ctx.finished = [&prog](const std::string& w, bool c) { prog.finished(w, c); };
  std::vector<ToolResult> out(archs.size());
  std::vector<AsicResult> asic(archs.size());
  // The ASIC runs are tasks of their own beside the FPGA ones: the pool keeps every core busy.
  util::parallel_for(2 * archs.size(), opts.jobs, [&](std::size_t k) {
    if (k < archs.size())
      out[k] = run_tools(ctx, *archs[k]);
    else
      asic[k - archs.size()] = run_asic(ctx, *archs[k - archs.size()]);
  });
  for (std::size_t k = 0; k < archs.size(); ++k) out[k].asic = asic[k];
  return out;
}

void add_tools(const ToolResult& t, Row& r) {
  r.yosys_cells = t.yosys_cells;
  r.asic_area_um2 = t.asic.area_um2;
  r.asic_cells = t.asic.cells;
  r.asic_critical_ns = t.asic.critical_ns;
  r.asic_note = t.asic.note;
  r.yosys_s = t.yosys_s;
  r.pnr = t.pnr;
  if (r.pnr.empty()) return;
  const PnrResult& prim = r.pnr.front();
  r.ice40_lcs = prim.lcs;
  r.fmax_mhz = prim.fmax_mhz;
  r.pnr_note = prim.fmax_mhz ? "" : prim.note;
  if (r.fmax_mhz && *r.fmax_mhz > 0) {
    r.latency_ns = r.latency_cycles * 1000.0 / *r.fmax_mhz;
    r.throughput_mps = *r.fmax_mhz / r.initiation_interval;
  }
}

std::vector<const arch::Config*> selected(const Options& opts) {
  std::vector<const arch::Config*> v;
  if (opts.archs.empty()) {
    for (const auto& a : arch::all()) v.push_back(&a);
  }
  for (const std::string& name : opts.archs) v.push_back(&arch::resolve(name));
  return v;
}

}  // namespace

std::vector<std::uint32_t> quick_n_codes() {
  return {0, 1, 2, 8, 31, 64, 255, 256, 700, 1000, 1023};
}

// Tool runs (on their own threads) and sweeps (each on every core) go on at once: the tools
// are single-threaded, and the sweeps fill the cores they leave.
std::vector<Row> run(const Options& options) {
  Options opts = options;
  if (opts.cache_dir.empty()) opts.cache_dir = util::cache_root();
  const auto archs = selected(opts);
  const bool synth = !opts.skip_synth, pnr = synth && !opts.skip_pnr;
  if (pnr && opts.devices.empty()) throw std::invalid_argument("no iCE40 device to place on");
  const ToolContext ctx = tool_context(opts.cache_dir, opts.devices, pnr, opts.out + "/harness");
  util::ensure_dir(opts.out);
  util::ensure_dir(opts.cache_dir);
  if (pnr) util::ensure_dir(opts.out + "/harness");
  Progress prog(opts.progress);
  for (const auto* a : archs) {
    const double vectors =
        double(row_sweep_config(*a, opts).n_codes.size()) * double(1 << a->cos_width);
    prog.add("sweep " + a->name, vectors / kVectorsPerSecond);
    if (synth) prog.add("yosys " + a->name, kYosysWeight);
    if (synth) prog.add("asic " + a->name, kYosysWeight);
    for (const pnr::Device* d : ctx.devices) {
      prog.add("yosys " + a->name + " " + d->label, kYosysWeight);
      prog.add("nextpnr-ice40 " + a->name + " " + d->label, kPnrWeight);
    }
  }
  std::vector<ToolResult> tools;
  std::exception_ptr tool_error;
  std::thread tool_thread;
  if (synth) {
    tool_thread = std::thread([&] {
      try {
        tools = run_all_tools(archs, ctx, opts, prog);
      } catch (...) {
        tool_error = std::current_exception();
      }
    });
  }
  std::vector<Row> rows(archs.size());
  std::exception_ptr sweep_error;
  try {
    for (size_t k = 0; k < archs.size(); ++k) {
      fill_row_info(*archs[k], rows[k]);
      sweep_row(*archs[k], opts, prog, rows[k]);
    }
  } catch (...) {
    sweep_error = std::current_exception();
  }
  if (tool_thread.joinable()) tool_thread.join();
  if (sweep_error) std::rethrow_exception(sweep_error);
  if (tool_error) std::rethrow_exception(tool_error);
  for (size_t k = 0; k < tools.size(); ++k) add_tools(tools[k], rows[k]);
  if (opts.energy && synth) {
    // On the ASIC step's netlist: a row whose mapping failed has its note and no energy.
    for (size_t k = 0; k < archs.size(); ++k) {
      if (rows[k].asic_area_um2) rows[k].energy_pj = opts.energy(*archs[k]);
    }
  }
  mark_target(rows);
  return rows;
}

void mark_target(std::vector<Row>& rows) {
  Row *best = nullptr, *best_faithful = nullptr;
  auto cost = [](const Row& r) {
    return r.yosys_cells ? double(*r.yosys_cells) : double(r.table_bits);
  };
  auto pick = [&](Row*& b, Row& r) {
    if (b == nullptr || cost(r) < cost(*b)) b = &r;
  };
  for (Row& r : rows) {
    const bool sound = r.mismatches == 0 && r.vectors > 0 && r.initiation_interval == 1 &&
                       r.cos_width == kCos.width;
    r.meets_target = sound && r.max_abs <= kTargetMaxAbs && r.multipliers <= kTargetMults;
    r.meets_faithful = sound && r.max_abs < kFaithfulMaxAbs && r.multipliers <= kFaithfulMults &&
                       r.table_bits <= kFaithfulTableBits;
    r.recommended = r.recommended_faithful = false;
    if (r.meets_target) pick(best, r);
    if (r.meets_faithful) pick(best_faithful, r);
  }
  if (best != nullptr) best->recommended = true;
  if (best_faithful != nullptr) best_faithful->recommended_faithful = true;
}

namespace {
template <class T>
nlohmann::ordered_json opt_json(const std::optional<T>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}
}  // namespace

nlohmann::ordered_json to_json(const std::vector<Row>& rows, const Options& opts) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  const nlohmann::ordered_json measured = util::provenance();  // every row: the file is an array
  for (const Row& r : rows) {
    nlohmann::ordered_json e;
    e["arch"] = r.arch;
    e["provenance"] = measured;
    e["family"] = r.family;
    // config: the knobs of this configuration (exp2log2's), and always a description.
    nlohmann::ordered_json cfg = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r.knobs) cfg[k] = v;
    cfg["description"] = r.config;
    e["config"] = cfg;
    e["top"] = r.top;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();  // brdf_unit's, this row's
    for (const auto& [k, v] : r.params) params[k] = v;
    e["params"] = params;
    e["quick"] = opts.quick;
    e["vectors"] = r.vectors;
    e["mismatches"] = r.mismatches;
    e["max_abs"] = r.max_abs;
    e["max_abs_n"] = r.max_abs_n;
    e["max_rel_core"] = r.max_rel_core;
    e["rms"] = r.rms;
    e["meets_target"] = r.meets_target;  // max abs <= 1/1024, <= 3 multipliers, 1 per clock
    e["recommended"] = r.recommended;
    e["meets_faithful"] =
        r.meets_faithful;  // max abs < 2^-15, <= 4 multipliers, <= 64 kbit, 1 per clock
    e["recommended_faithful"] = r.recommended_faithful;
    // Against the continuous cos each input code stands for: the unit, and the floor an ideal
    // unit (exact t^n of the code, rounded to Q1.15) reaches.
    e["max_abs_continuous_input"] = r.max_abs_cell;
    e["max_abs_continuous_input_ideal"] = r.max_abs_cell_ideal;
    e["max_display"] = r.max_display;
    e["display_share"] = r.display_share;
    e["monotonic_violations"] = r.monotonic_violations;
    e["not_nearest"] = r.not_nearest;  // against round(t^n) to Q1.15, ties up
    e["latency_cycles"] = r.latency_cycles;
    e["initiation_interval"] = r.initiation_interval;
    e["multipliers"] = r.multipliers;
    e["multiplier_widths"] = r.multiplier_widths;
    e["table_bits"] = r.table_bits;
    e["yosys_cells"] = opt_json(r.yosys_cells);
    // OSU 0.18 um, typical corner, no wires, no placement: for ranking, not sign-off.
    e["asic_area_um2"] = opt_json(r.asic_area_um2);
    e["asic_cells"] = opt_json(r.asic_cells);
    e["asic_critical_ns"] = opt_json(r.asic_critical_ns);
    e["asic_note"] = r.asic_note;
    e["energy_pj_per_fragment"] =
        opt_json(r.energy_pj);  // OSU netlist, 1 M uniform random fragments
    // The primary device's figures (null without place and route or when it does not fit).
    e["primary_device"] =
        r.pnr.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(r.pnr.front().device);
    e["ice40_lcs"] = opt_json(r.ice40_lcs);
    e["fmax_mhz"] = opt_json(r.fmax_mhz);
    e["latency_ns"] = opt_json(r.latency_ns);
    e["throughput_mps"] = opt_json(r.throughput_mps);  // million results per second
    e["pnr_note"] = r.pnr_note;
    nlohmann::ordered_json devs = nlohmann::ordered_json::array();
    for (const PnrResult& p : r.pnr) {
      nlohmann::ordered_json d;
      d["device"] = p.device;
      d["harness"] = p.harness;
      d["dsp"] = p.dsp;
      d["lcs"] = opt_json(p.lcs);
      d["lc_capacity"] = p.lc_capacity;
      d["dsps"] = opt_json(p.dsps);
      d["dsp_capacity"] = p.dsp_capacity;
      d["rams"] = opt_json(p.rams);
      d["fmax_mhz"] = opt_json(p.fmax_mhz);
      d["fmax_clk_mhz"] = opt_json(p.fmax_clk_mhz);  // nextpnr's clk_i figure, DSP paths left out
      d["fmax_dsp_paths"] = p.dsp_paths;
      d["skipped"] = p.skipped;  // no synth_ice40 or nextpnr: the generic cells cannot fit (note)
      d["note"] = p.note;
      d["pnr_s"] = opt_json(p.pnr_s);
      d["cached"] = p.cached;
      devs.push_back(d);
    }
    e["ice40"] = devs;
    e["yosys_s"] = r.yosys_s;  // every Yosys run of the row: generic synth and each synth_ice40
    e["sweep_s"] = r.sweep_s;
    e["sweep_cached"] = r.sweep_cached;
    j.push_back(e);
  }
  return j;
}

std::string to_markdown(const std::vector<Row>& rows, const Options& opts) {
  std::ostringstream s;
  char buf[512];
  s << "| arch | mismatches | max abs | max rel (core) | rms | max display | display share | "
       "monotonic viol. | not nearest | max abs, continuous input (ideal unit) | sweep s |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    std::snprintf(
        buf, sizeof buf,
        "| %s | %llu | %.3g | %.3g | %.3g | %u | %.2f %% | %llu | %llu | %.3g (%.3g) | %.1f |\n",
        r.arch.c_str(), static_cast<unsigned long long>(r.mismatches), r.max_abs, r.max_rel_core,
        r.rms, r.max_display, 100.0 * r.display_share,
        static_cast<unsigned long long>(r.monotonic_violations),
        static_cast<unsigned long long>(r.not_nearest), r.max_abs_cell, r.max_abs_cell_ideal,
        r.sweep_s);
    s << buf;
  }
  s << "\n"
    << (opts.quick ? "Quick run: n codes 0,1,2,8,31,64,255,256,700,1000,1023 only.\n"
                   : "Exhaustive: every cos code x 1024 n codes per architecture.\n");
  s << "Errors against cos^n of the decoded input code; relative error inside psi <= b(n). sweep "
       "s:\n"
       "wall time of the sweep (RTL and golden model, both threads). The continuous-input column "
       "is\n"
       "against cos^n of the continuous cos each code stands for (the code +- 1/2 LSB), and in\n"
       "brackets what an ideal unit (exact t^n of the code, rounded to Q1.15) reaches there: the "
       "floor\n"
       "that the input and output quantisation set.\n\n";
  s << asic_markdown(rows);
  std::string target;
  for (const Row& r : rows) {
    if (r.meets_target)
      target += (target.empty() ? "" : ", ") + r.arch + (r.recommended ? " (recommended)" : "");
  }
  s << "Target (max abs <= 1/1024 at every n and code, <= 3 multipliers, 1 result per clock, "
       "16-bit\n"
       "input): "
    << (target.empty() ? "none" : target)
    << ". Recommended: the one with the fewest Yosys cells\n"
       "(table bits without synthesis).\n";
  std::string faithful;
  for (const Row& r : rows) {
    if (r.meets_faithful) {
      faithful += (faithful.empty() ? "" : ", ") + r.arch +
                  (r.recommended_faithful ? " (recommended)" : "");
    }
  }
  s << "Faithful (max abs < 2^-15 = one output LSB at every n and code, <= 4 multipliers, <= 64 "
       "kbit of\n"
       "tables, 1 result per clock, 16-bit input): "
    << (faithful.empty() ? "none" : faithful)
    << ". Recommended: the cheapest, by the same rule.\n\n";

  // Cost: the devices of the first row that was placed (every row has the same list).
  std::vector<const pnr::Device*> devs;
  for (const Row& r : rows) {
    if (r.pnr.empty()) continue;
    for (const PnrResult& p : r.pnr) devs.push_back(pnr::find_device(p.device));
    break;
  }
  s << "| arch | latency (cycles) | mults | table bits | Yosys cells |";
  std::string rule = "|---|---:|---:|---:|---:|";
  for (const pnr::Device* d : devs) {
    s << " " << d->label << " LC |" << (d->dsps > 0 ? " " + d->label + " DSP |" : "") << " "
      << d->label << " MHz |";
    rule += d->dsps > 0 ? "---:|---:|---:|" : "---:|---:|";
  }
  if (!devs.empty()) {
    s << " latency ns | M results/s | tool s |";
    rule += "---:|---:|---:|";
  }
  s << "\n" << rule << "\n";
  std::vector<std::string> notes;
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %s | %s |", r.arch.c_str(), r.latency_cycles,
                  r.multipliers, with_commas(r.table_bits).c_str(),
                  r.yosys_cells ? with_commas(*r.yosys_cells).c_str() : "-");
    s << buf;
    if (devs.empty()) {
      s << "\n";
      continue;
    }
    std::snprintf(buf, sizeof buf, "%.0f", r.yosys_s);
    std::string times = buf;
    for (size_t i = 0; i < devs.size(); ++i) {
      const PnrResult* p = i < r.pnr.size() ? &r.pnr[i] : nullptr;
      const bool fit = p && p->fmax_mhz;
      // LCs and DSPs also when they do not fit: the area it would take.
      s << " " << (p && p->lcs ? with_commas(*p->lcs) : "-")
        << (p && p->rams && *p->rams > 0 ? " + " + std::to_string(*p->rams) + " EBR" : "") << " |";
      if (devs[i]->dsps > 0) s << " " << (p && p->dsps ? std::to_string(*p->dsps) : "-") << " |";
      if (fit) {
        std::snprintf(buf, sizeof buf, " %.1f", *p->fmax_mhz);
        s << buf;
        if (!p->note.empty()) s << " [" << notes.size() + 1 << "]";
        s << " |";
      } else {
        const bool over = p && (p->skipped || (p->lcs && *p->lcs > p->lc_capacity) ||
                                (p->dsps && *p->dsps > p->dsp_capacity));
        s << " " << (over ? "no fit" : "n/a");
        if (p && !p->note.empty()) s << " [" << notes.size() + 1 << "]";
        s << " |";
      }
      if (p && !p->note.empty()) notes.push_back(r.arch + ", " + devs[i]->label + ": " + p->note);
      times += " + ";
      if (p && p->pnr_s) {
        std::snprintf(buf, sizeof buf, "%.0f", *p->pnr_s);
        times += buf;
      } else {
        times += "-";  // not placed: synth_ice40 failed
      }
    }
    if (r.latency_ns) {
      std::snprintf(buf, sizeof buf, " %.1f | %.1f |", *r.latency_ns, *r.throughput_mps);
      s << buf;
    } else {
      s << " - | - |";
    }
    s << " " << times << " |\n";
  }
  s << "\n";
  if (devs.empty()) {
    s << "No place and route (--skip-pnr, --skip-synth or --quick): no iCE40 figures, no latency "
         "in ns.\n";
    return s.str();
  }
  // Notes are numbered in table order.
  for (size_t i = 0; i < notes.size(); ++i) s << "[" << i + 1 << "] " << notes[i] << "  \n";
  if (!notes.empty()) s << "\n";
  s << "iCE40: Yosys synth_ice40 + nextpnr-ice40 (seed 1) on a generated harness "
       "(OUT/harness/<arch>-<top>_pnr_*.sv) "
       "that puts one flop stage on every port of the unit, so Fmax (clk_i, post-route) is "
       "register to "
       "register, the input conditioning and the combinational in_ready path included. LC = "
       "ICESTORM_LC "
       "(LUT4 + flop), the harness's own flops included (about one LC per port bit); + N EBR: "
       "4-kbit block RAMs "
       "that Yosys mapped ROMs into.\n";
  for (const pnr::Device* d : devs) {
    std::set<std::string> harnesses;
    for (const Row& r : rows) {
      for (const PnrResult& p : r.pnr) {
        if (p.device == d->id) harnesses.insert(p.harness);
      }
    }
    std::string hs;
    for (const auto& h : harnesses) hs += (hs.empty() ? "" : ", ") + h;
    s << "- " << d->label << " (`" << d->nextpnr << "`, " << with_commas(d->lcs) << " LC, "
      << d->io_pins << " user IOs"
      << (d->dsps ? ", " + std::to_string(d->dsps) + " SB_MAC16 DSPs, synth_ice40 -dsp" : "")
      << "): " << hs << " harness"
      << (harnesses.count("shift")
              ? " (5 pins: a shift register in, parallel to the unit, a load/shift register "
                "out; the registered ports need " +
                    std::to_string(pnr::registered_pins(kCos.width)) + " pins)"
              : "")
      << (d == devs.front() ? ". **Primary**: its Fmax gives latency ns and M results/s" : "")
      << ".";
    bool dsp_paths = false;
    for (const Row& r : rows) {
      for (const PnrResult& p : r.pnr) dsp_paths |= p.device == d->id && p.dsp_paths && p.fmax_mhz;
    }
    if (dsp_paths) {
      s << " With DSPs, nextpnr-ice40 times an unregistered SB_MAC16 as a register clocked by its "
           "grounded "
           "CLK and leaves every path through it out of clk_i's Fmax; the MHz here put them back "
           "as the worst "
           "clk_i -> DSP + DSP -> DSP + DSP -> clk_i delay (JSON: fmax_clk_mhz is nextpnr's own "
           "figure). The "
           "MAC16's internal multiply delay is not in nextpnr's model: these figures are "
           "optimistic by it.";
    }
    s << "\n";
  }
  s << "\nlatency ns = latency cycles x 1000 / Fmax MHz; M results/s = Fmax MHz / initiation "
       "interval. "
       "tool s: wall seconds of the architecture's Yosys runs (generic synth and every "
       "synth_ice40) + "
       "nextpnr-ice40 per device (in the order above), from the run that filled the cache; tool "
       "runs share the "
       "cores with each other and with the sweeps.\n";
  return s.str();
}

}  // namespace brdf::sim::tradeoff
