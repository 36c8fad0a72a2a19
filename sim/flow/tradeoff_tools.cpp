#include "sim/flow/tradeoff_tools.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sim/flow/tradeoff_cache.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/flow/template.hpp"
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

}  // namespace

ConfigRtl config_rtl_for_tools(const arch::Config& a) {
  ConfigRtl r;
  r.sources = tool_rtl(a);
  for (const SourceFile& f : r.sources) {
    r.files.push_back("rtl/" + f.path);
    r.text += r.files.back() + "\n" + f.text + "\n";
  }
  return r;
}

std::vector<std::string> write_tool_rtl(const arch::Config& a, const std::string& dir) {
  return write_sources(tool_rtl(a), dir + "/rtl");
}

std::string generic_synth_script(const std::vector<std::string>& files, const arch::Config& a) {
  return fill_template("synth_generic.ys", rtl_fields(files, a));
}

std::string ice40_script(const std::vector<std::string>& files, const std::string& harness,
                         const std::string& id, int dsps) {
  Fields f = {{"FILES", space_joined(files)},
              {"HARNESS", harness},
              {"JSON", id + ".json"},
              {"DONE", std::string(kSynthDone) + " " + id}};
  if (dsps < 0) return fill_template("synth_ice40.ys", f);
  f.emplace_back("DSPS", std::to_string(dsps));
  return fill_template("synth_ice40_dsp.ys", f);
}

namespace {

// A file-name form of the configuration's name: a knob spec's ':', ',' and '=' are left out.
std::string file_tag(const arch::Config& a) {
  std::string t;
  for (char c : a.name) {
    if (c == ':' || c == ',')
      t += '-';
    else if (c != '=')
      t += c;
  }
  return t;
}

long last_number_after(const std::string& text, const std::string& label) {
  const std::regex re(label + R"(\s*(\d+))");
  long v = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    v = std::stol((*it)[1]);
  }
  return v;
}

// The Yosys script of one run: the generic synthesis (`plan` null) or one plan's synth_ice40,
// each in a process of its own that reads exactly what the separate runs always read. Sharing
// the parse was measured and refused: Yosys's results depend on the order of the names it makes,
// and a `design -save` before the generic synthesis moved exp2log2-w16-l8-e6-f18 from 5,034 to
// 5,146 cells, reading the harnesses first to 5,115. Every name is relative to the work folder.
std::string yosys_script(const ConfigRtl& rtl, const arch::Config& a, const Plan* plan) {
  if (plan == nullptr) return generic_synth_script(rtl.files, a);
  return ice40_script(rtl.files, plan->w.module, plan->id(), plan->dsp ? plan->dev->dsps : -1);
}

// The work folder of one architecture: the configuration's own RTL under `rtl/` (its ROM
// package holds its tables, which an off-manifest configuration's committed package lacks), the
// harnesses beside it.
class WorkDir {
 public:
  WorkDir(const ToolContext& ctx, const arch::Config& a, const std::vector<SourceFile>& rtl,
          const std::vector<Plan>& plans) {
    std::ostringstream tid;
    tid << std::this_thread::get_id();
    dir_ =
        ctx.cache_dir + "/work/" + file_tag(a) + "-" + std::to_string(::getpid()) + "-" + tid.str();
    std::filesystem::remove_all(dir_);
    util::ensure_dir(dir_);
    write_sources(rtl, dir_ + "/rtl");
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
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator();
       ++it) {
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
  for (auto it = std::sregex_iterator(log.begin(), log.end(), fre); it != std::sregex_iterator();
       ++it) {
    fmax[(*it)[1]] = std::stod((*it)[2]);
  }
  const std::regex dre(
      R"(Max delay (?:posedge|negedge) (\S+)\s+-> (?:posedge|negedge) (\S+)\s*:\s*([0-9.]+) ns)");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), dre); it != std::sregex_iterator();
       ++it) {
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

struct NotCached {};  // ToolContext::cache_only, and a run is not in the cache

// One Yosys run: its output and, for a plan, whether synth_ice40 finished or the DSPs it needs.
struct Round {
  ToolRun run;
  std::string key;
  bool done = false;
  std::optional<long> dsp_needed;  ///< the count that ended a -dsp script
};

Round synth_round(const ToolContext& ctx, const ConfigRtl& rtl, const arch::Config& a,
                  const Plan* p, const WorkDir& wd, bool refresh) {
  Round r;
  const std::string script = yosys_script(rtl, a, p);
  r.key = "yosys\n" + rtl.text + script + (p ? "\n" + p->w.text : "");
  const std::string what = "yosys " + a.name + (p ? " " + p->dev->label : "");
  if (ctx.cache_only && !util::exists(tool_path(ctx.cache_dir, file_tag(a) + "-yosys", r.key)))
    throw NotCached{};
  if (ctx.started) ctx.started(what);
  const std::string ys =
      script_beside(tool_path(ctx.cache_dir, file_tag(a) + "-yosys", r.key), script);
  r.run = run_tool(ctx.cache_dir, file_tag(a) + "-yosys", r.key,
                   wd.cd() + "yosys -q -s " + util::shell_quote(ys), refresh);
  if (ctx.finished) ctx.finished(what, r.run.cached);
  if (p)
    r.done = r.run.text.find(std::string(kSynthDone) + " " + p->id() + "\n") != std::string::npos;
  const std::regex over(R"(Assertion failed: selection contains (\d+) elements)");
  std::smatch m;
  if (std::regex_search(r.run.text, m, over)) r.dsp_needed = std::stol(m[1]);
  return r;
}

std::string pnr_key(const Round& r, const Plan& p) {
  return "nextpnr\n" + r.key + "\n" + p.id() + " " + p.dev->nextpnr + kPnrArgs;
}

PnrResult place(const ToolContext& ctx, const arch::Config& a, const Round& r, const Plan& p,
                const WorkDir& wd) {
  PnrResult res;
  res.device = p.dev->id;
  res.harness = pnr::harness_name(p.w.harness);
  res.dsp = p.dsp;
  res.lc_capacity = p.dev->lcs;
  res.dsp_capacity = p.dev->dsps;
  const std::string what = "nextpnr-ice40 " + a.name + " " + p.dev->label;
  if (ctx.cache_only &&
      !util::exists(tool_path(ctx.cache_dir, file_tag(a) + "-" + p.dev->id, pnr_key(r, p)))) {
    throw NotCached{};
  }
  if (ctx.started) ctx.started(what);
  const ToolRun t =
      run_tool(ctx.cache_dir, file_tag(a) + "-" + p.dev->id, pnr_key(r, p),
               wd.cd() + "nextpnr-ice40 " + p.dev->nextpnr + " --json " + p.json() + kPnrArgs);
  if (ctx.finished) ctx.finished(what, t.cached);
  res.cached = t.cached;
  res.pnr_s = t.total_s;
  read_pnr_log(t.text, t.ok(), *p.dev, t.path, res);
  return res;
}

// A device whose LUT mapping cannot fit, judged from the generic cell count: over
// kCellsPerLc generic cells per logic cell. The manifest's LUT-only mappings (HX8K) take 2.2 to
// 3.7 generic cells per LC (segmented 17,050 / 7,881, minimax 13,753 / 3,716 with its ROMs in
// block RAM); pow-exact, 45,955 cells, is 6.0x the HX8K and 8.7x the UP5K. A -dsp plan is not
// judged this way (its multipliers leave the LUTs), only its LUT fallback.
constexpr long kCellsPerLc = 5;

// A LUT mapping of the unit that an earlier device placed (its LCs, in its own harness) and that
// is over kLutMargin times this device's LCs: this device's LUT mapping cannot fit either. The
// harnesses differ by a few per cent (the manifest's LUT mappings on both: cheb-rom 3,778 LCs on
// the HX8K, 3,687 on the UP5K; segmented 7,900 and 7,916; correct 11,384 and 11,365).
constexpr double kLutMargin = 1.1;

}  // namespace

std::string unplaceable(const pnr::Device& dev, bool dsp, long generic_cells,
                        const PnrResult* earlier_lut) {
  if (dsp) return "";
  if (generic_cells > kCellsPerLc * dev.lcs) {
    return with_commas(generic_cells) + " Yosys cells, over " + std::to_string(kCellsPerLc) +
           " per LC of the " + dev.label + "'s " + with_commas(dev.lcs);
  }
  if (earlier_lut && earlier_lut->lcs && double(*earlier_lut->lcs) > kLutMargin * double(dev.lcs)) {
    return "its LUT mapping took " + with_commas(*earlier_lut->lcs) + " LCs on the " +
           pnr::find_device(earlier_lut->device)->label + ", over the " + dev.label + "'s " +
           with_commas(dev.lcs);
  }
  return "";
}

namespace {

PnrResult unplaced(const Plan& p, bool cached) {
  PnrResult f;
  f.device = p.dev->id, f.harness = pnr::harness_name(p.w.harness), f.dsp = p.dsp;
  f.lc_capacity = p.dev->lcs, f.dsp_capacity = p.dev->dsps, f.cached = cached;
  return f;
}

// One device: synth_ice40 (again without -dsp when the DSPs do not fit), then nextpnr; neither
// when unplaceable() says the LUT mapping cannot fit (`lut`: an earlier device's LUT mapping).
// A Yosys run read from the cache is run again (refresh) when its nextpnr result is missing,
// since only the run makes the netlist.
PnrResult synth_and_place(const ToolContext& ctx, const ConfigRtl& rtl, const arch::Config& a,
                          Plan p, const WorkDir& wd, long generic_cells, bool generic_cached,
                          const PnrResult* lut, double& yosys_s) {
  std::string note;
  for (;;) {
    const std::string why = unplaceable(*p.dev, p.dsp, generic_cells, lut);
    if (!why.empty()) {
      PnrResult f = unplaced(p, generic_cached && (!lut || lut->cached));
      f.skipped = true;
      f.note = (note.empty() ? "" : note + "; ") + "not synthesised: " + why;
      return f;
    }
    Round r = synth_round(ctx, rtl, a, &p, wd, false);
    if (r.done && r.run.cached &&
        !util::exists(tool_path(ctx.cache_dir, file_tag(a) + "-" + p.dev->id, pnr_key(r, p)))) {
      r = synth_round(ctx, rtl, a, &p, wd, true);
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
    PnrResult f = unplaced(p, r.run.cached);
    f.note = "synth_ice40 failed (" + r.run.path + ")";
    return f;
  }
}

// The generic synthesis, then every device's plan.
ToolResult run_plans(const ToolContext& ctx, const ConfigRtl& rtl, const arch::Config& a,
                     const std::vector<Plan>& plans, const WorkDir& wd) {
  ToolResult out;
  const Round g = synth_round(ctx, rtl, a, nullptr, wd, false);
  const long cells = last_number_after(g.run.text, "Number of cells:");
  if (!g.run.ok() || cells < 0)
    throw std::runtime_error("Yosys synthesis of " + a.name + " failed: " + g.run.path);
  out.yosys_cells = cells;
  out.cached = g.run.cached;
  if (g.run.total_s) out.yosys_s += *g.run.total_s;
  std::optional<PnrResult> lut;  // the first LUT-only mapping placed (its LCs known)
  for (const Plan& p : plans) {
    const PnrResult* earlier = lut ? &*lut : nullptr;
    out.pnr.push_back(
        synth_and_place(ctx, rtl, a, p, wd, cells, g.run.cached, earlier, out.yosys_s));
    out.cached &= out.pnr.back().cached;
    if (!lut && !out.pnr.back().dsp && out.pnr.back().lcs) lut = out.pnr.back();
  }
  return out;
}

}  // namespace

std::string with_commas(long v) {
  std::string s = std::to_string(v < 0 ? -v : v);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
  return (v < 0 ? "-" : "") + s;
}

void read_pnr_log(const std::string& log, bool ok, const pnr::Device& dev, const std::string& path,
                  PnrResult& p) {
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
  } else if (log.find("Unable to place") != std::string::npos ||
             log.find("more than available") != std::string::npos ||
             log.find("Unable to find a placement location") != std::string::npos) {
    p.note = "does not fit " + dev.label;
  } else {
    p.note = "place and route failed (" + path + ")";
  }
}

ToolContext tool_context(const std::string& cache_dir, const std::vector<std::string>& devices,
                         bool pnr, const std::string& harness_dir) {
  ToolContext c;
  c.cache_dir = cache_dir;
  if (pnr) {
    for (const std::string& d : devices) {
      const pnr::Device* dev = pnr::find_device(d);
      if (dev == nullptr)
        throw std::invalid_argument("unknown iCE40 device '" + d +
                                    "' (known: " + pnr::device_names() + ")");
      c.devices.push_back(dev);
    }
  }
  c.harness_dir = harness_dir;
  return c;
}

ToolResult run_tools(const ToolContext& ctx, const arch::Config& a) {
  std::vector<Plan> plans;
  for (const pnr::Device* d : ctx.devices) {
    const pnr::Harness h = pnr::harness_for(*d, a.cos_width);
    plans.push_back(
        {d, pnr::make_wrapper({a.rtl_name, a.top, a.params, a.cos_width}, h), d->dsps > 0});
    if (!ctx.harness_dir.empty()) {
      util::write_file_atomic(
          ctx.harness_dir + "/" + file_tag(a) + "-" + plans.back().w.module + ".sv",
          plans.back().w.text);
    }
  }
  const ConfigRtl rtl = config_rtl_for_tools(a);
  const WorkDir wd(ctx, a, rtl.sources, plans);
  try {
    return run_plans(ctx, rtl, a, plans, wd);
  } catch (const NotCached&) {
    return {};  // ctx.cache_only: no figure
  }
}

}  // namespace brdf::sim::tradeoff
