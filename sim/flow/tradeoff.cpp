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

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/flow/pnr_wrapper.hpp"
#include "sim/flow/tool_run.hpp"
#include "sim/report/plot.hpp"
#include "sim/sweep.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::tradeoff {
namespace {

struct Cached {
  std::string text;  ///< the command's output
  bool ok = true;    ///< exit code 0
  bool cached = false;
  std::optional<double> total_s, marker_s;  ///< of the run that filled the cache
  std::string path;                         ///< the cache file
};

// Output of `cmd`, from OUT/cache/<tag>-<hash>.log when the RTL and the command are unchanged.
// A failure is cached too (a design that does not fit stays not fitting until its RTL changes):
// its file starts with "FAILED". The last line records the first run's wall times.
Cached cached(const std::string& dir, const std::string& tag, const std::string& key,
              const std::string& cmd) {
  static const std::string kFailed = "FAILED\n";
  static const std::string kTime = "brdfsim-time:";
  Cached c;
  c.path = dir + "/cache/" + tag + "-" + hash_hex(key + "\n" + cmd) + ".log";
  std::string text;
  if (util::exists(c.path)) {
    text = util::read_file(c.path);
    c.cached = true;
  } else {
    const util::CmdResult r = util::run_cmd(cmd + " 2>&1", kSynthDone);
    char times[96];
    std::snprintf(times, sizeof times, "%s total_s=%.3f marker_s=%.3f\n", kTime.c_str(), r.total_s,
                  r.marker_s);
    std::string out = r.out;
    if (!out.empty() && out.back() != '\n') out += '\n';
    text = (r.status == 0 ? "" : kFailed + "command failed (" + std::to_string(r.status) + "): " + cmd + "\n") +
           out + times;
    util::write_file_atomic(c.path, text);
  }
  c.ok = text.compare(0, kFailed.size(), kFailed) != 0;
  const std::regex tre(kTime + R"( total_s=([0-9.]+) marker_s=([0-9.]+|nan))");
  std::smatch m;
  if (std::regex_search(text, m, tre)) {
    c.total_s = std::stod(m[1]);
    if (m[2] != "nan") c.marker_s = std::stod(m[2]);
  }
  c.text = std::move(text);
  return c;
}

std::string files_joined(const std::vector<std::string>& files) {
  std::string s;
  for (const auto& f : files) s += f + " ";  // inside a quoted yosys script: no quotes
  return s;
}

// "chparam -set Arch 2 -set CosWidth 16 brdf_unit; ": the configuration's parameters.
std::string chparam(const arch::ArchInfo& a) {
  std::string s = "chparam";
  for (const auto& [k, v] : a.params) s += " -set " + k + " " + std::to_string(v);
  return s + " " + a.top + "; ";
}

long last_number_after(const std::string& text, const std::string& label) {
  const std::regex re(label + R"(\s*(\d+))");
  long v = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    v = std::stol((*it)[1]);
  }
  return v;
}

// nextpnr's utilisation line "ICESTORM_LC:  2568/ 7680    33%": used and available, last one.
bool utilisation(const std::string& log, const std::string& cell, long& used, long& avail) {
  const std::regex re(cell + R"(:\s*(\d+)/\s*(\d+))");
  bool found = false;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator(); ++it) {
    used = std::stol((*it)[1]);
    avail = std::stol((*it)[2]);
    found = true;
  }
  return found;
}

std::string with_commas(long v) {
  std::string s = std::to_string(v < 0 ? -v : v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
  return (v < 0 ? "-" : "") + s;
}

// Fmax of clk_i from nextpnr's log (the post-route figures, which come last). nextpnr-ice40 0.4
// times an unregistered SB_MAC16 as a register clocked by its grounded CLK pin
// ('$PACKER_GND_NET_$glb_clk'), so clk_i's own Fmax leaves out every path through a DSP. Those
// paths are put back as the sum of the worst clk_i -> DSP delay, the worst DSP -> DSP path and
// the worst DSP -> clk_i delay (a bound over any path through a chain of DSPs; the MAC16's own
// multiply delay is not in nextpnr's model, so it is still optimistic by that much).
void timing(const std::string& log, PnrResult& p) {
  std::map<std::string, double> fmax;                             // clock -> MHz
  std::map<std::pair<std::string, std::string>, double> between;  // (from, to) clock -> ns
  const std::regex fre(R"(Max frequency for clock\s+'([^']+)':\s*([0-9.]+) MHz)");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), fre); it != std::sregex_iterator(); ++it) {
    fmax[(*it)[1]] = std::stod((*it)[2]);
  }
  const std::regex dre(R"(Max delay (?:posedge|negedge) (\S+)\s+-> (?:posedge|negedge) (\S+)\s*:\s*([0-9.]+) ns)");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), dre); it != std::sregex_iterator(); ++it) {
    between[{(*it)[1], (*it)[2]}] = std::stod((*it)[3]);
  }
  std::string clk;
  for (const auto& [name, mhz] : fmax) {
    if (name.compare(0, 5, "clk_i") == 0) clk = name;
  }
  if (clk.empty()) return;
  p.fmax_clk_mhz = fmax[clk];
  double period = 1000.0 / fmax[clk];
  for (const auto& [name, mhz] : fmax) {
    if (name == clk) continue;
    const auto in = between.find({clk, name}), out = between.find({name, clk});
    if (in == between.end() || out == between.end()) continue;
    period = std::max(period, in->second + 1000.0 / mhz + out->second);
    p.dsp_paths = true;
  }
  for (const auto& [from_to, ns] : between) {  // a domain with no internal path has no Fmax line
    const std::string& other = from_to.first == clk ? from_to.second : from_to.first;
    if (other == clk || fmax.count(other)) continue;
    const auto in = between.find({clk, other}), out = between.find({other, clk});
    if (in == between.end() || out == between.end()) continue;
    period = std::max(period, in->second + out->second);
    p.dsp_paths = true;
  }
  p.fmax_mhz = 1000.0 / period;
}

// One synth_ice40 + nextpnr-ice40 run of the harness `w` (written to OUT/cache) on `dev`.
PnrResult place_once(const Options& opts, const std::vector<std::string>& files,
                     const std::string& rtl_text, const pnr::Wrapper& w, const pnr::Device& dev,
                     bool dsp) {
  PnrResult p;
  p.device = dev.id;
  p.harness = pnr::harness_name(w.harness);
  p.dsp = dsp;
  p.lc_capacity = dev.lcs;
  p.dsp_capacity = dev.dsps;
  const std::string key = rtl_text + w.text;
  const std::string base = opts.out + "/cache/" + w.module + "-" + hash_hex(key);
  const std::string sv = base + ".sv";
  if (!util::exists(sv)) util::write_file_atomic(sv, w.text);
  const std::string json = base + "-" + dev.id + (dsp ? "-dsp" : "") + ".json";
  const std::string cmd = "yosys -q -p " +
                          util::shell_quote("read_verilog -sv " + files_joined(files) + sv +
                                      "; synth_ice40 " + (dsp ? "-dsp " : "") + "-top " +
                                      w.module + " -json " + json) +
                          " && echo " + kSynthDone + " && nextpnr-ice40 " + dev.nextpnr +
                          " --json " + util::shell_quote(json) + " --freq 12 --seed 1 --timing-allow-fail";
  const Cached c = cached(opts.out, w.module + "-" + dev.id, key, cmd);
  std::remove(json.c_str());  // the netlist (MBs): only nextpnr's log is kept
  p.cached = c.cached;
  if (c.total_s) {
    p.synth_s = c.marker_s ? *c.marker_s : *c.total_s;
    p.pnr_s = c.marker_s ? *c.total_s - *c.marker_s : 0.0;
  }
  long used = 0, avail = 0;
  if (utilisation(c.text, "ICESTORM_LC", used, avail)) p.lcs = used, p.lc_capacity = avail;
  if (utilisation(c.text, "ICESTORM_DSP", used, avail)) p.dsps = used, p.dsp_capacity = avail;
  if (dev.dsps == 0 && p.lcs && !p.dsps) p.dsps = 0;  // HX8K: no DSP line, none exist
  if (utilisation(c.text, "ICESTORM_RAM", used, avail)) p.rams = used;
  timing(c.text, p);
  if (!c.ok) {
    p.fmax_mhz.reset();
    p.fmax_clk_mhz.reset();
    if (c.text.find(std::string("\n") + kSynthDone + "\n") == std::string::npos) {
      p.note = "synth_ice40 failed (" + c.path + ")";
    } else if (p.dsps && *p.dsps > p.dsp_capacity) {
      p.note = "needs " + std::to_string(*p.dsps) + " of " + std::to_string(p.dsp_capacity) + " DSPs";
    } else if (p.lcs && *p.lcs > p.lc_capacity) {
      p.note = "does not fit: " + with_commas(*p.lcs) + " of " + with_commas(p.lc_capacity) + " LCs";
    } else if (c.text.find("Unable to place") != std::string::npos ||
               c.text.find("more than available") != std::string::npos ||
               c.text.find("Unable to find a placement location") != std::string::npos) {
      p.note = "does not fit " + dev.label;
    } else {
      p.note = "place and route failed (" + c.path + ")";
    }
  } else if (!p.fmax_mhz) {
    p.note = "no Fmax in nextpnr's log (" + c.path + ")";
  }
  return p;
}

// The unit on one device: -dsp first where the device has DSPs; if the multipliers need more
// DSPs than it has, again with every multiplier in LUTs (Yosys cannot cap the DSP count).
PnrResult place(const Options& opts, const arch::ArchInfo& a, const std::vector<std::string>& files,
                const std::string& rtl_text, const pnr::Device& dev) {
  const pnr::Wrapper w =
      pnr::make_wrapper({a.rtl_name, a.top, a.params, a.cos_width}, pnr::harness_for(dev, a.cos_width));
  if (opts.progress) {
    std::cerr << "tradeoff: synth_ice40 + nextpnr-ice40 " << w.module << " on " << dev.label << "\n";
  }
  PnrResult p = place_once(opts, files, rtl_text, w, dev, dev.dsps > 0);
  if (p.dsp && !p.fmax_mhz && p.dsps && *p.dsps > p.dsp_capacity) {
    if (opts.progress) std::cerr << "tradeoff: " << a.name << ": " << p.note << "; again without -dsp\n";
    PnrResult q = place_once(opts, files, rtl_text, w, dev, false);
    q.note = p.note + " with -dsp: multipliers in LUTs" + (q.note.empty() ? "" : "; " + q.note);
    if (p.synth_s && q.synth_s) q.synth_s = *q.synth_s + *p.synth_s, q.pnr_s = *q.pnr_s + *p.pnr_s;
    q.cached = q.cached && p.cached;
    p = q;
  }
  if (opts.progress) {
    std::cerr << "tradeoff: " << a.name << " on " << dev.label << ": ";
    if (p.lcs) std::cerr << *p.lcs << " LC, ";
    if (p.dsps && dev.dsps > 0) std::cerr << *p.dsps << " DSP, ";
    if (p.fmax_mhz) std::cerr << *p.fmax_mhz << " MHz";
    if (!p.note.empty()) std::cerr << (p.fmax_mhz ? "; " : "") << p.note;
    if (p.synth_s) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (%.1f s + %.1f s%s)", *p.synth_s, *p.pnr_s, p.cached ? ", cached" : "");
      std::cerr << buf;
    }
    std::cerr << "\n";
  }
  return p;
}

std::vector<std::uint32_t> quick_n_codes() { return {0, 1, 2, 8, 31, 64, 255, 256, 700, 1000, 1023}; }

const pnr::Device& device_of(const std::string& id) {
  const pnr::Device* d = pnr::find_device(id);
  if (d == nullptr) {
    throw std::invalid_argument("unknown iCE40 device '" + id + "' (known: " + pnr::device_names() + ")");
  }
  return *d;
}

}  // namespace

std::vector<Row> run(const Options& opts) {
  std::vector<std::string> names = opts.archs;
  if (names.empty()) {
    for (const auto& a : arch::all()) names.push_back(a.name);
  }
  for (const std::string& d : opts.devices) device_of(d);  // fail before any sweep
  if (!opts.skip_pnr && opts.devices.empty()) throw std::invalid_argument("no iCE40 device to place on");
  util::ensure_dir(opts.out);
  util::ensure_dir(opts.out + "/cache");
  std::vector<Row> rows;
  for (const std::string& name : names) {
    const arch::ArchInfo* a = arch::find(name);
    if (a == nullptr) {
      throw std::invalid_argument("unknown architecture '" + name + "' (known: " + arch::names() + ")");
    }
    Row r;
    r.arch = a->name;
    r.config = a->config;
    r.top = a->top;
    r.family = a->family_name();
    r.knobs = a->knobs;
    r.cos_width = a->cos_width;
    r.latency_cycles = a->latency_cycles;
    r.initiation_interval = a->initiation_interval;
    r.multipliers = arch::multiplier_count(*a);
    for (const auto& m : a->mults) {
      r.multiplier_widths += (r.multiplier_widths.empty() ? "" : ", ") + std::to_string(m.count) + "x " +
                             std::to_string(m.a_bits) + "x" + std::to_string(m.b_bits);
    }
    r.table_bits = a->table_bits;

    SweepConfig cfg = sweep_config(*a);
    if (opts.quick) cfg.n_codes = quick_n_codes();
    cfg.threads = opts.threads;
    cfg.progress = opts.progress;
    cfg.cell_error = true;
    if (opts.progress) std::cerr << "tradeoff: sweeping " << name << "\n";
    const SweepResult s = run_sweep(cfg);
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
      count += st.count;
      differ += st.display_differ;
      sum_sq += static_cast<long double>(st.sum_sq_fx) / 0x1p62L;
      r.max_abs_cell = std::max(r.max_abs_cell, st.max_abs_cell);
      r.max_abs_cell_ideal = std::max(r.max_abs_cell_ideal, st.max_abs_cell_ideal);
      r.per_n_err[n] = {st.max_abs, st.max_abs_cell, st.max_abs_cell_ideal};
    }
    r.rms = count ? static_cast<double>(std::sqrt(sum_sq / count)) : 0.0;
    r.display_share = count ? double(differ) / double(count) : 0.0;

    if (!opts.skip_synth) {
      const auto files = rtl_sources();
      std::string key;
      for (const auto& f : files) key += util::read_file(f);
      if (opts.progress) std::cerr << "tradeoff: yosys synth " << a->rtl_name << "\n";
      const std::string ys = "yosys -q -p " +
                             util::shell_quote("read_verilog -sv " + files_joined(files) + "; " + chparam(*a) +
                                         "synth -flatten -top " + a->top + "; tee -o /dev/stdout stat");
      const Cached syn = cached(opts.out, a->rtl_name + "-synth", key, ys);
      if (!syn.ok) throw std::runtime_error("Yosys synthesis of " + a->name + " failed: " + syn.path);
      const long cells = last_number_after(syn.text, "Number of cells:");
      if (cells >= 0) r.yosys_cells = cells;
      if (!opts.skip_pnr) {
        for (const std::string& d : opts.devices) r.pnr.push_back(place(opts, *a, files, key, device_of(d)));
        const PnrResult& prim = r.pnr.front();
        r.ice40_lcs = prim.lcs;
        r.fmax_mhz = prim.fmax_mhz;
        r.pnr_note = prim.fmax_mhz ? "" : prim.note;
        if (r.fmax_mhz && *r.fmax_mhz > 0) {
          r.latency_ns = r.latency_cycles * 1000.0 / *r.fmax_mhz;
          r.throughput_mps = *r.fmax_mhz / r.initiation_interval;
        }
      }
    }
    rows.push_back(r);
  }
  mark_target(rows);
  return rows;
}

void mark_target(std::vector<Row>& rows) {
  Row *best = nullptr, *best_faithful = nullptr;
  auto cost = [](const Row& r) { return r.yosys_cells ? double(*r.yosys_cells) : double(r.table_bits); };
  auto pick = [&](Row*& b, Row& r) {
    if (b == nullptr || cost(r) < cost(*b)) b = &r;
  };
  for (Row& r : rows) {
    const bool sound = r.mismatches == 0 && r.vectors > 0 && r.initiation_interval == 1 && r.cos_width == kCos.width;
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
  for (const Row& r : rows) {
    nlohmann::ordered_json e;
    e["arch"] = r.arch;
    e["family"] = r.family;
    // config: the knobs of this configuration (exp2log2's), and always a description.
    nlohmann::ordered_json cfg = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r.knobs) cfg[k] = v;
    cfg["description"] = r.config;
    e["config"] = cfg;
    e["top"] = r.top;
    nlohmann::ordered_json params = nlohmann::ordered_json::object();  // brdf_unit's, this row's
    for (const auto& [k, v] : arch::find(r.arch)->params) params[k] = v;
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
    e["meets_faithful"] = r.meets_faithful;  // max abs < 2^-15, <= 4 multipliers, <= 64 kbit, 1 per clock
    e["recommended_faithful"] = r.recommended_faithful;
    // Against the continuous cos each input code stands for: the unit, and the floor an ideal
    // unit (exact t^n of the code, rounded to Q1.15) reaches.
    e["max_abs_continuous_input"] = r.max_abs_cell;
    e["max_abs_continuous_input_ideal"] = r.max_abs_cell_ideal;
    e["max_display"] = r.max_display;
    e["display_share"] = r.display_share;
    e["monotonic_violations"] = r.monotonic_violations;
    e["latency_cycles"] = r.latency_cycles;
    e["initiation_interval"] = r.initiation_interval;
    e["multipliers"] = r.multipliers;
    e["multiplier_widths"] = r.multiplier_widths;
    e["table_bits"] = r.table_bits;
    e["yosys_cells"] = opt_json(r.yosys_cells);
    // The primary device's figures (null without place and route or when it does not fit).
    e["primary_device"] = r.pnr.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(r.pnr.front().device);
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
      d["note"] = p.note;
      d["synth_s"] = opt_json(p.synth_s);
      d["pnr_s"] = opt_json(p.pnr_s);
      d["cached"] = p.cached;
      devs.push_back(d);
    }
    e["ice40"] = devs;
    e["sweep_s"] = r.sweep_s;
    j.push_back(e);
  }
  return j;
}

std::string to_markdown(const std::vector<Row>& rows, const Options& opts) {
  std::ostringstream s;
  char buf[512];
  s << "| arch | mismatches | max abs | max rel (core) | rms | max display | display share | "
       "monotonic viol. | max abs, continuous input (ideal unit) | sweep s |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %llu | %.3g | %.3g | %.3g | %u | %.2f %% | %llu | %.3g (%.3g) | %.1f |\n",
                  r.arch.c_str(), static_cast<unsigned long long>(r.mismatches), r.max_abs, r.max_rel_core,
                  r.rms, r.max_display, 100.0 * r.display_share,
                  static_cast<unsigned long long>(r.monotonic_violations), r.max_abs_cell, r.max_abs_cell_ideal,
                  r.sweep_s);
    s << buf;
  }
  s << "\n" << (opts.quick ? "Quick run: n codes 0,1,2,8,31,64,255,256,700,1000,1023 only.\n"
                           : "Exhaustive: every cos code x 1024 n codes per architecture.\n");
  s << "Errors against cos^n of the decoded input code; relative error inside psi <= b(n). sweep s:\n"
       "wall time of the sweep (RTL and golden model, both threads). The continuous-input column is\n"
       "against cos^n of the continuous cos each code stands for (the code +- 1/2 LSB), and in\n"
       "brackets what an ideal unit (exact t^n of the code, rounded to Q1.15) reaches there: the floor\n"
       "that the input and output quantisation set.\n\n";
  std::string target;
  for (const Row& r : rows) {
    if (r.meets_target) target += (target.empty() ? "" : ", ") + r.arch + (r.recommended ? " (recommended)" : "");
  }
  s << "Target (max abs <= 1/1024 at every n and code, <= 3 multipliers, 1 result per clock, 16-bit\n"
       "input): " << (target.empty() ? "none" : target) << ". Recommended: the one with the fewest Yosys cells\n"
       "(table bits without synthesis).\n";
  std::string faithful;
  for (const Row& r : rows) {
    if (r.meets_faithful) {
      faithful += (faithful.empty() ? "" : ", ") + r.arch + (r.recommended_faithful ? " (recommended)" : "");
    }
  }
  s << "Faithful (max abs < 2^-15 = one output LSB at every n and code, <= 4 multipliers, <= 64 kbit of\n"
       "tables, 1 result per clock, 16-bit input): " << (faithful.empty() ? "none" : faithful)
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
    s << " " << d->label << " LC |" << (d->dsps > 0 ? " " + d->label + " DSP |" : "") << " " << d->label
      << " MHz |";
    rule += d->dsps > 0 ? "---:|---:|---:|" : "---:|---:|";
  }
  if (!devs.empty()) {
    s << " latency ns | M results/s | PnR s |";
    rule += "---:|---:|---:|";
  }
  s << "\n" << rule << "\n";
  std::vector<std::string> notes;
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %s | %s |", r.arch.c_str(), r.latency_cycles, r.multipliers,
                  with_commas(r.table_bits).c_str(), r.yosys_cells ? with_commas(*r.yosys_cells).c_str() : "-");
    s << buf;
    if (devs.empty()) {
      s << "\n";
      continue;
    }
    std::string times;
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
        const bool over = p && ((p->lcs && *p->lcs > p->lc_capacity) || (p->dsps && *p->dsps > p->dsp_capacity));
        s << " " << (over ? "no fit" : "n/a");
        if (p && !p->note.empty()) s << " [" << notes.size() + 1 << "]";
        s << " |";
      }
      if (p && !p->note.empty()) notes.push_back(r.arch + ", " + devs[i]->label + ": " + p->note);
      times += times.empty() ? "" : " + ";
      if (p && p->synth_s) {
        std::snprintf(buf, sizeof buf, "%.0f", *p->synth_s + *p->pnr_s);
        times += buf;
      } else {
        times += "?";  // a cache file from before times were recorded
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
    s << "No place and route (--skip-pnr, --skip-synth or --quick): no iCE40 figures, no latency in ns.\n";
    return s.str();
  }
  // Notes are numbered in table order.
  for (size_t i = 0; i < notes.size(); ++i) s << "[" << i + 1 << "] " << notes[i] << "  \n";
  if (!notes.empty()) s << "\n";
  s << "iCE40: Yosys synth_ice40 + nextpnr-ice40 (seed 1) on a generated harness (OUT/cache/<top>_pnr_*.sv) "
       "that puts one flop stage on every port of the unit, so Fmax (clk_i, post-route) is register to "
       "register, the input conditioning and the combinational in_ready path included. LC = ICESTORM_LC "
       "(LUT4 + flop), the harness's own flops included (about one LC per port bit); + N EBR: 4-kbit block RAMs "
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
    s << "- " << d->label << " (`" << d->nextpnr << "`, " << with_commas(d->lcs) << " LC, " << d->io_pins
      << " user IOs" << (d->dsps ? ", " + std::to_string(d->dsps) + " SB_MAC16 DSPs, synth_ice40 -dsp" : "")
      << "): " << hs << " harness"
      << (harnesses.count("shift") ? " (5 pins: a shift register in, parallel to the unit, a load/shift register "
                                     "out; the registered ports need " +
                                         std::to_string(pnr::registered_pins(kCos.width)) + " pins)"
                                   : "")
      << (d == devs.front() ? ". **Primary**: its Fmax gives latency ns and M results/s" : "") << ".";
    bool dsp_paths = false;
    for (const Row& r : rows) {
      for (const PnrResult& p : r.pnr) dsp_paths |= p.device == d->id && p.dsp_paths && p.fmax_mhz;
    }
    if (dsp_paths) {
      s << " With DSPs, nextpnr-ice40 times an unregistered SB_MAC16 as a register clocked by its grounded "
           "CLK and leaves every path through it out of clk_i's Fmax; the MHz here put them back as the worst "
           "clk_i -> DSP + DSP -> DSP + DSP -> clk_i delay (JSON: fmax_clk_mhz is nextpnr's own figure). The "
           "MAC16's internal multiply delay is not in nextpnr's model: these figures are optimistic by it.";
    }
    s << "\n";
  }
  s << "\nlatency ns = latency cycles x 1000 / Fmax MHz; M results/s = Fmax MHz / initiation interval. "
       "PnR s: wall seconds of synth_ice40 + nextpnr-ice40 per device (in the order above), from the run that "
       "filled OUT/cache.\n";
  return s.str();
}

}  // namespace brdf::sim::tradeoff
