#include "sim/arch/tradeoff.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include "model/arch.hpp"
#include "sim/arch/arch_units.hpp"
#include "sim/arch/pnr_wrapper.hpp"
#include "sim/cli/io.hpp"
#include "sim/report/plot.hpp"
#include "sim/sweep.hpp"

namespace brdf::sim::tradeoff {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

// FNV-1a 64 over the RTL text and the command: the cache key.
std::string hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A line the place-and-route command echoes between synth_ice40 and nextpnr: its arrival
// splits the wall time of the two.
const char* const kSynthDone = "brdfsim-synth-done";

struct CmdResult {
  std::string out;  ///< stdout and stderr
  int rc = 0;
  double total_s = 0;
  double marker_s = NAN;  ///< when the kSynthDone line arrived; NaN: never
};

CmdResult run_cmd(const std::string& cmd) {
  CmdResult r;
  const auto t0 = Clock::now();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run: " + cmd);
  std::array<char, 4096> buf{};
  bool line_start = true;
  const std::string marker = std::string(kSynthDone) + "\n";
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) {
    if (line_start && marker == buf.data()) r.marker_s = seconds_since(t0);
    r.out += buf.data();
    line_start = r.out.back() == '\n';
  }
  r.rc = ::pclose(p);
  r.total_s = seconds_since(t0);
  return r;
}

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
  if (exists(c.path)) {
    text = read_all(c.path);
    c.cached = true;
  } else {
    const CmdResult r = run_cmd(cmd);
    char times[96];
    std::snprintf(times, sizeof times, "%s total_s=%.3f marker_s=%.3f\n", kTime.c_str(), r.total_s,
                  r.marker_s);
    std::string out = r.out;
    if (!out.empty() && out.back() != '\n') out += '\n';
    text = (r.rc == 0 ? "" : kFailed + "command failed (" + std::to_string(r.rc) + "): " + cmd + "\n") +
           out + times;
    cli::write_file_atomic(c.path, text);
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
  if (!exists(sv)) cli::write_file_atomic(sv, w.text);
  const std::string json = base + "-" + dev.id + (dsp ? "-dsp" : "") + ".json";
  const std::string cmd = "yosys -q -p " +
                          shell_quote("read_verilog -sv " + files_joined(files) + sv +
                                      "; synth_ice40 " + (dsp ? "-dsp " : "") + "-top " +
                                      w.module + " -json " + json) +
                          " && echo " + kSynthDone + " && nextpnr-ice40 " + dev.nextpnr +
                          " --json " + shell_quote(json) + " --freq 12 --seed 1 --timing-allow-fail";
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
  const pnr::Wrapper w = pnr::make_wrapper(a.top, a.cos_width, pnr::harness_for(dev, a.cos_width));
  if (opts.progress) {
    std::cerr << "tradeoff: synth_ice40 + nextpnr-ice40 " << w.module << " on " << dev.label << "\n";
  }
  PnrResult p = place_once(opts, files, rtl_text, w, dev, dev.dsps > 0);
  if (p.dsp && !p.fmax_mhz && p.dsps && *p.dsps > p.dsp_capacity) {
    if (opts.progress) std::cerr << "tradeoff: " << a.top << ": " << p.note << "; again without -dsp\n";
    PnrResult q = place_once(opts, files, rtl_text, w, dev, false);
    q.note = p.note + " with -dsp: multipliers in LUTs" + (q.note.empty() ? "" : "; " + q.note);
    if (p.synth_s && q.synth_s) q.synth_s = *q.synth_s + *p.synth_s, q.pnr_s = *q.pnr_s + *p.pnr_s;
    q.cached = q.cached && p.cached;
    p = q;
  }
  if (opts.progress) {
    std::cerr << "tradeoff: " << a.top << " on " << dev.label << ": ";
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
  cli::ensure_dir(opts.out);
  cli::ensure_dir(opts.out + "/cache");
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

    SweepConfig cfg;
    if (opts.quick) {
      cfg.n_codes = quick_n_codes();
    } else {
      for (std::uint32_t n = 0; n < kNCodes; ++n) cfg.n_codes.push_back(n);
    }
    cfg.threads = opts.threads;
    cfg.progress = opts.progress;
    arch_rtl::configure_sweep(name, cfg);
    if (name == "paper") {
      // The architecture path (block evaluator + BlockUnit) for the paper too: it is the one
      // that also measures the error against the continuous input.
      cfg.golden_block = a->eval_block;
      cfg.make_unit = [] { return arch_rtl::make_block_unit("paper"); };
    }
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
      const auto files = arch_rtl::rtl_files(name);
      std::string key;
      for (const auto& f : files) key += read_all(f);
      if (opts.progress) std::cerr << "tradeoff: yosys synth " << a->top << "\n";
      const std::string ys = "yosys -q -p " +
                             shell_quote("read_verilog -sv " + files_joined(files) + "; synth -flatten -top " +
                                         a->top + "; tee -o /dev/stdout stat");
      const Cached syn = cached(opts.out, a->top + "-synth", key, ys);
      if (!syn.ok) throw std::runtime_error("Yosys synthesis of " + a->top + " failed: " + syn.path);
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
  Row* best = nullptr;
  auto cost = [](const Row& r) { return r.yosys_cells ? double(*r.yosys_cells) : double(r.table_bits); };
  for (Row& r : rows) {
    r.meets_target = r.mismatches == 0 && r.vectors > 0 && r.max_abs <= kTargetMaxAbs &&
                     r.multipliers <= kTargetMults && r.initiation_interval == 1 && r.cos_width == kCos.width;
    r.recommended = false;
    if (r.meets_target && (best == nullptr || cost(r) < cost(*best))) best = &r;
  }
  if (best != nullptr) best->recommended = true;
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
    e["quick"] = opts.quick;
    e["vectors"] = r.vectors;
    e["mismatches"] = r.mismatches;
    e["max_abs"] = r.max_abs;
    e["max_abs_n"] = r.max_abs_n;
    e["max_rel_core"] = r.max_rel_core;
    e["rms"] = r.rms;
    e["meets_target"] = r.meets_target;  // max abs <= 1/1024, <= 3 multipliers, 1 per clock
    e["recommended"] = r.recommended;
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
       "monotonic viol. | max abs, continuous input (ideal unit) |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %llu | %.3g | %.3g | %.3g | %u | %.2f %% | %llu | %.3g (%.3g) |\n",
                  r.arch.c_str(), static_cast<unsigned long long>(r.mismatches), r.max_abs, r.max_rel_core,
                  r.rms, r.max_display, 100.0 * r.display_share,
                  static_cast<unsigned long long>(r.monotonic_violations), r.max_abs_cell, r.max_abs_cell_ideal);
    s << buf;
  }
  s << "\n" << (opts.quick ? "Quick run: n codes 0,1,2,8,31,64,255,256,700,1000,1023 only.\n"
                           : "Exhaustive: every cos code x 1024 n codes per architecture.\n");
  s << "Errors against cos^n of the decoded input code; relative error inside psi <= b(n). The last\n"
       "column is against cos^n of the continuous cos each code stands for (the code +- 1/2 LSB), and in\n"
       "brackets what an ideal unit (exact t^n of the code, rounded to Q1.15) reaches there: the floor\n"
       "that the input and output quantisation set.\n\n";
  std::string target;
  for (const Row& r : rows) {
    if (r.meets_target) target += (target.empty() ? "" : ", ") + r.arch + (r.recommended ? " (recommended)" : "");
  }
  s << "Target (max abs <= 1/1024 at every n and code, <= 3 multipliers, 1 result per clock, 16-bit\n"
       "input): " << (target.empty() ? "none" : target) << ". Recommended: the one with the fewest Yosys cells\n"
       "(table bits without synthesis).\n\n";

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

namespace {

struct Label {
  double x, y;
  std::string text;
};

std::string gp_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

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
  static const Spot kSpots[] = {{0.8, 0.0, false},  {0.8, 0.9, false},  {0.8, -0.9, false},
                                {-0.8, 0.0, true},  {-0.8, 0.9, true},  {-0.8, -0.9, true},
                                {0.8, 1.8, false},  {0.8, -1.8, false}, {-0.8, 1.8, true},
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
    cmds.push_back("set label " + gp_quote(l.text) + buf +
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
      const int la = std::snprintf(a, sizeof a, "%g", tics[i - 1]), lb = std::snprintf(b, sizeof b, "%g", tics[i]);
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
  cli::write_file_atomic(gp, script);
  const CmdResult r = run_cmd("gnuplot " + shell_quote(gp));
  std::remove(gp.c_str());
  if (r.rc != 0 || !exists(tmp)) {
    std::remove(tmp.c_str());
    throw std::runtime_error("gnuplot failed for " + png + ": " + r.out);
  }
  if (std::rename(tmp.c_str(), png.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + png + ": " + std::strerror(errno));
  }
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
  static const char* const kFamilyColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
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
  auto panel = [&](const std::string& xlabel, XOf xof, bool logx, bool rms, std::vector<Label>& labels) {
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
      p.yrange = rms ? report::Range{decade_below(lo), decade_above(hi)}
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
    // Frontier labels first: they get the best spots.
    for (int pass = 0; pass < 2; ++pass) {
      for (size_t i = 0; i < shown.size(); ++i) {
        const Row& r = *shown[i];
        const bool on = frontier.count(pts[i]) > 0;
        if ((pass == 0) != on) continue;
        if (r.recommended) {
          labels.push_back({pts[i].first, pts[i].second, "recommended: " + short_name(r)});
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
    fig.panels = {panel(xlabel, xof, logx, false, labels[0]), panel(xlabel, xof, logx, true, labels[1])};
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
  const std::string cycles_title = "Accuracy vs latency in cycles (every architecture fully pipelined, 1 result per clock)";
  if (have_ns) {
    figure("Accuracy vs latency at the iCE40 " + primary + " Fmax (register-wrapped unit, post-route)" +
               (unplaced.empty() ? "" : "; no Fmax, not shown: " + unplaced),
           "latency (ns) = latency cycles x 1000 / Fmax MHz on iCE40 " + primary,
           [](const Row& r) { return r.latency_ns ? *r.latency_ns : 0.0; }, true, std::nullopt,
           "pareto_latency.png");
    figure(cycles_title, "latency (cycles)", [](const Row& r) { return double(r.latency_cycles); }, false,
           report::Range{0, 12}, "pareto_latency_cycles.png");
  } else {
    std::remove((dir + "/pareto_latency_cycles.png").c_str());  // a previous run's, now stale
    figure(cycles_title, "latency (clock cycles; no place and route, so no Fmax and no ns)",
           [](const Row& r) { return double(r.latency_cycles); }, false, report::Range{0, 12},
           "pareto_latency.png");
  }
  bool have_cells = false;
  for (const Row& r : rows) have_cells |= r.yosys_cells.has_value();
  if (have_cells) {
    figure("Accuracy vs area (Yosys generic cells after synth -flatten)", "Yosys generic cells",
           [](const Row& r) { return r.yosys_cells ? double(*r.yosys_cells) : 0.0; }, true,
           std::nullopt, "pareto_area.png");
  }
}

}  // namespace brdf::sim::tradeoff
