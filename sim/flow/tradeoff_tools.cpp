#include "sim/flow/tradeoff_tools.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "model/gen/generated.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/flow/yosys_chparam.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::tradeoff {
namespace {

const char* const kSynthDone = "brdfsim-synth-done";
const char* const kPnrArgs = " --freq 12 --seed 1 --timing-allow-fail";

// One synth_ice40 of the unit's harness for one device.
struct Plan {
  const pnr::Device* dev;
  pnr::Wrapper w;
  bool dsp;  ///< synth_ice40 -dsp, guarded by the DSP count assertion
  std::string id() const { return w.module + "-" + dev->id + (dsp ? "-dsp" : ""); }
  std::string json() const { return id() + ".json"; }
};

long last_number_after(const std::string& text, const std::string& label) {
  const std::regex re(label + R"(\s*(\d+))");
  long v = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    v = std::stol((*it)[1]);
  }
  return v;
}

// The Yosys script of one run: the generic synthesis (`plan` null) or one plan's synth_ice40,
// each in a process of its own that reads exactly what the separate runs always read. Sharing
// the parse was measured and refused: Yosys's results depend on the order of the names it makes,
// and a `design -save` before the generic synthesis moved exp2log2-w16-l8-e6-f18 from 5,034 to
// 5,146 cells, reading the harnesses first to 5,115. Every name is relative to the work folder.
// A -dsp plan stops after synth_ice40's coarse stage, where every multiplier is an SB_MAC16,
// prints their count and asserts that it fits: the script ends there when it does not, before
// the rest of the synthesis and any nextpnr run.
std::string yosys_script(const ToolContext& ctx, const arch::ArchInfo& a, const Plan* plan) {
  std::string s = "read_verilog -sv";
  for (const auto& f : ctx.rtl_files) s += " " + f;
  if (plan == nullptr) return s + "; " + yosys_chparam(a) + "synth -flatten -top " + a.top + "; tee -o /dev/stdout stat";
  const Plan& p = *plan;
  s += " " + p.w.module + ".sv; ";
  const std::string done = "; tee -o /dev/stdout log " + std::string(kSynthDone) + " " + p.id();
  if (!p.dsp) return s + "synth_ice40 -top " + p.w.module + " -json " + p.json() + done;
  return s + "synth_ice40 -dsp -top " + p.w.module + " -run :map_ram; tee -o /dev/stdout select -count t:SB_MAC16; " +
         "select -assert-max " + std::to_string(p.dev->dsps) + " t:SB_MAC16; synth_ice40 -dsp -top " + p.w.module +
         " -run map_ram: -json " + p.json() + done;
}

// The work folder of one architecture: `rtl` links to the checkout's, the harnesses beside it.
class WorkDir {
 public:
  WorkDir(const ToolContext& ctx, const std::string& arch, const std::vector<Plan>& plans) {
    std::ostringstream tid;
    tid << std::this_thread::get_id();
    dir_ = ctx.cache_dir + "/work/" + arch + "-" + std::to_string(::getpid()) + "-" + tid.str();
    std::filesystem::remove_all(dir_);
    util::ensure_dir(dir_);
    std::filesystem::create_directory_symlink(ctx.source_root + "/rtl", dir_ + "/rtl");
    for (const Plan& p : plans) util::write_file_atomic(dir_ + "/" + p.w.module + ".sv", p.w.text);
  }
  ~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string cd() const { return "cd " + util::shell_quote(dir_) + " && "; }
  const std::string& path() const { return dir_; }

 private:
  std::string dir_;
};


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

// One Yosys run: its output and, for a plan, whether synth_ice40 finished or the DSPs it needs.
struct Round {
  ToolRun run;
  std::string key;
  bool done = false;
  std::optional<long> dsp_needed;  ///< the count that ended a -dsp script
};

Round synth_round(const ToolContext& ctx, const arch::ArchInfo& a, const Plan* p, const WorkDir& wd, bool refresh) {
  Round r;
  const std::string script = yosys_script(ctx, a, p);
  r.key = "yosys\n" + ctx.rtl_text + script + (p ? "\n" + p->w.text : "");
  const std::string what = "yosys " + a.name + (p ? " " + p->dev->label : "");
  if (ctx.started) ctx.started(what);
  r.run = run_tool(ctx.cache_dir, a.name + "-yosys", r.key, wd.cd() + "yosys -q -p " + util::shell_quote(script),
                   refresh);
  if (ctx.finished) ctx.finished(what, r.run.cached);
  if (p) r.done = r.run.text.find(std::string(kSynthDone) + " " + p->id() + "\n") != std::string::npos;
  const std::regex over(R"(Assertion failed: selection contains (\d+) elements)");
  std::smatch m;
  if (std::regex_search(r.run.text, m, over)) r.dsp_needed = std::stol(m[1]);
  return r;
}

std::string pnr_key(const Round& r, const Plan& p) {
  return "nextpnr\n" + r.key + "\n" + p.id() + " " + p.dev->nextpnr + kPnrArgs;
}

PnrResult place(const ToolContext& ctx, const arch::ArchInfo& a, const Round& r, const Plan& p, const WorkDir& wd) {
  PnrResult res;
  res.device = p.dev->id;
  res.harness = pnr::harness_name(p.w.harness);
  res.dsp = p.dsp;
  res.lc_capacity = p.dev->lcs;
  res.dsp_capacity = p.dev->dsps;
  const std::string what = "nextpnr-ice40 " + a.name + " " + p.dev->label;
  if (ctx.started) ctx.started(what);
  const ToolRun t = run_tool(ctx.cache_dir, a.name + "-" + p.dev->id, pnr_key(r, p),
                             wd.cd() + "nextpnr-ice40 " + p.dev->nextpnr + " --json " + p.json() + kPnrArgs);
  if (ctx.finished) ctx.finished(what, t.cached);
  res.cached = t.cached;
  res.pnr_s = t.total_s;
  read_pnr_log(t.text, t.ok, *p.dev, t.path, res);
  return res;
}

// One device: synth_ice40 (again without -dsp when the DSPs do not fit), then nextpnr. A Yosys
// run read from the cache is run again (refresh) when its nextpnr result is missing, since only
// the run makes the netlist.
PnrResult synth_and_place(const ToolContext& ctx, const arch::ArchInfo& a, Plan p, const WorkDir& wd, double& yosys_s) {
  std::string note;
  for (;;) {
    Round r = synth_round(ctx, a, &p, wd, false);
    if (r.done && r.run.cached && !util::exists(tool_path(ctx.cache_dir, a.name + "-" + p.dev->id, pnr_key(r, p)))) {
      r = synth_round(ctx, a, &p, wd, true);
    }
    if (r.run.total_s) yosys_s += *r.run.total_s;
    if (r.done) {
      PnrResult res = place(ctx, a, r, p, wd);
      res.cached = res.cached && r.run.cached;
      if (!note.empty()) res.note = note + (res.note.empty() ? "" : "; " + res.note);
      return res;
    }
    if (p.dsp && r.dsp_needed && *r.dsp_needed > p.dev->dsps) {
      note = "needs " + std::to_string(*r.dsp_needed) + " of " + std::to_string(p.dev->dsps) +
             " DSPs with -dsp: multipliers in LUTs";
      p.dsp = false;
      continue;
    }
    PnrResult f;
    f.device = p.dev->id, f.harness = pnr::harness_name(p.w.harness), f.dsp = p.dsp;
    f.lc_capacity = p.dev->lcs, f.dsp_capacity = p.dev->dsps, f.cached = r.run.cached;
    f.note = "synth_ice40 failed (" + r.run.path + ")";
    return f;
  }
}

}  // namespace

std::string with_commas(long v) {
  std::string s = std::to_string(v < 0 ? -v : v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
  return (v < 0 ? "-" : "") + s;
}

void read_pnr_log(const std::string& log, bool ok, const pnr::Device& dev, const std::string& path, PnrResult& p) {
  long used = 0, avail = 0;
  if (utilisation(log, "ICESTORM_LC", used, avail)) p.lcs = used, p.lc_capacity = avail;
  if (utilisation(log, "ICESTORM_DSP", used, avail)) p.dsps = used, p.dsp_capacity = avail;
  if (dev.dsps == 0 && p.lcs && !p.dsps) p.dsps = 0;  // HX8K: no DSP line, none exist
  if (utilisation(log, "ICESTORM_RAM", used, avail)) p.rams = used;
  timing(log, p);
  if (ok) {
    if (!p.fmax_mhz) p.note = "no Fmax in nextpnr's log (" + path + ")";
    return;
  }
  p.fmax_mhz.reset();
  p.fmax_clk_mhz.reset();
  if (p.dsps && *p.dsps > p.dsp_capacity) {
    p.note = "needs " + std::to_string(*p.dsps) + " of " + std::to_string(p.dsp_capacity) + " DSPs";
  } else if (p.lcs && *p.lcs > p.lc_capacity) {
    p.note = "does not fit: " + with_commas(*p.lcs) + " of " + with_commas(p.lc_capacity) + " LCs";
  } else if (log.find("Unable to place") != std::string::npos || log.find("more than available") != std::string::npos ||
             log.find("Unable to find a placement location") != std::string::npos) {
    p.note = "does not fit " + dev.label;
  } else {
    p.note = "place and route failed (" + path + ")";
  }
}

ToolContext tool_context(const std::string& cache_dir, const std::vector<std::string>& devices, bool pnr,
                         const std::string& harness_dir) {
  ToolContext c;
  c.cache_dir = cache_dir;
  c.source_root = BRDF_SOURCE_DIR;
  c.rtl_files = gen::rtl_file_list(c.source_root);
  if (c.rtl_files.empty()) throw std::runtime_error("cannot read " + c.source_root + "/rtl/brdf.f");
  for (const auto& f : c.rtl_files) c.rtl_text += f + "\n" + util::read_file(c.source_root + "/" + f) + "\n";
  if (pnr) {
    for (const std::string& d : devices) {
      const pnr::Device* dev = pnr::find_device(d);
      if (dev == nullptr) throw std::invalid_argument("unknown iCE40 device '" + d + "' (known: " + pnr::device_names() + ")");
      c.devices.push_back(dev);
    }
  }
  c.harness_dir = harness_dir;
  return c;
}

ToolResult run_tools(const ToolContext& ctx, const arch::ArchInfo& a) {
  std::vector<Plan> plans;
  for (const pnr::Device* d : ctx.devices) {
    const pnr::Harness h = pnr::harness_for(*d, a.cos_width);
    plans.push_back({d, pnr::make_wrapper({a.rtl_name, a.top, a.params, a.cos_width}, h), d->dsps > 0});
    if (!ctx.harness_dir.empty()) {
      util::write_file_atomic(ctx.harness_dir + "/" + a.name + "-" + plans.back().w.module + ".sv", plans.back().w.text);
    }
  }
  const WorkDir wd(ctx, a.name, plans);
  ToolResult out;
  const Round g = synth_round(ctx, a, nullptr, wd, false);
  const long cells = last_number_after(g.run.text, "Number of cells:");
  if (!g.run.ok || cells < 0) throw std::runtime_error("Yosys synthesis of " + a.name + " failed: " + g.run.path);
  out.yosys_cells = cells;
  out.cached = g.run.cached;
  if (g.run.total_s) out.yosys_s += *g.run.total_s;
  for (const Plan& p : plans) {
    out.pnr.push_back(synth_and_place(ctx, a, p, wd, out.yosys_s));
    out.cached &= out.pnr.back().cached;
  }
  return out;
}

}  // namespace brdf::sim::tradeoff
