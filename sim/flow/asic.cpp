#include "sim/flow/asic.hpp"

#include <unistd.h>

#include <cstdio>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "sim/flow/synthesis.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/flow/template.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::tradeoff {

std::string osu_script(const std::vector<std::string>& files, const arch::Config& a,
                       const std::string& out) {
  Fields f = rtl_fields(files, a);
  f.insert(f.end(), {{"LIB", kOsu018Lib}, {"OUT", out}, {"ABC", abc_script_option(a, true)}});
  return fill_template("asic_osu018.ys", f);
}

std::string sta_script(const std::string& netlist, double period_ns, const std::string& report) {
  std::ostringstream period;
  period << period_ns;
  return fill_template(
      "sta.tcl",
      {{"LIB", kOsu018Lib}, {"NETLIST", netlist}, {"PERIOD_NS", period.str()}, {"REPORT", report}});
}

AsicResult read_asic_log(const std::string& log) {
  AsicResult r;
  std::smatch m;
  if (std::regex_search(log, m, std::regex(R"(Chip area for module '\\?\w+': ([0-9.]+))")))
    r.area_um2 = std::stod(m[1]);
  if (std::regex_search(log, m, std::regex(R"(Number of cells:\s+(\d+))")))
    r.cells = std::stol(m[1]);
  // report_checks gives one path per group; the reset's recovery check (rst_ni through its
  // buffer tree to the flops' R pins) is not a path of the data: the worst of the others.
  const std::regex slack(R"((-?[0-9.]+)\s+slack \((MET|VIOLATED)\))");
  for (std::size_t at = log.find("Startpoint:"); at != std::string::npos;) {
    const std::size_t next = log.find("Startpoint:", at + 1);
    const std::string path =
        log.substr(at, next == std::string::npos ? std::string::npos : next - at);
    if (path.find("recovery check") == std::string::npos &&
        path.find("removal check") == std::string::npos && std::regex_search(path, m, slack)) {
      const double ns = kAsicPeriodNs - std::stod(m[1]);
      if (!r.critical_ns || ns > *r.critical_ns) r.critical_ns = ns;
    }
    at = next;
  }
  if (!r.area_um2 || !r.critical_ns) r.note = "no area or no timed path in the log";
  return r;
}

AsicResult run_asic(const ToolContext& ctx, const arch::Config& a) {
  if (ctx.started) ctx.started("asic " + a.name);
  // The mapping is the gate engine's OSU netlist (one Yosys run, in CACHE/gates-net); OpenSTA
  // times it as a tool run of its own, keyed by the netlist, the STA script and sta's version.
  AsicResult r;
  Synthesis s;
  try {
    s = synthesise(a, NetlistKind::kOsu018, ctx.cache_dir);
  } catch (const std::runtime_error& e) {
    r.note = e.what();
    if (ctx.finished) ctx.finished("asic " + a.name, false);
    return r;
  }
  const std::string report = "report_checks -path_delay max -digits 3";
  const std::string sta = sta_script(s.verilog_path, kAsicPeriodNs, report);
  // Keyed by the netlist's text, not its path (the cache folder does not change the result).
  const std::string key = "sta\n" + sta_script("NETLIST", kAsicPeriodNs, report) + s.verilog +
                          util::read_file(kOsu018Lib) + util::run_cmd("sta -version 2>&1").out;
  const std::string tcl =
      script_beside(tool_path(ctx.cache_dir, "sta-" + a.name, key), sta, ".sta.tcl");
  const ToolRun t = run_tool(ctx.cache_dir, "sta-" + a.name, key,
                             "sta -no_splash -exit " + util::shell_quote(tcl));
  if (ctx.finished) ctx.finished("asic " + a.name, s.cached && t.cached);
  // Area and cells from Yosys's stat -liberty, the paths from report_checks.
  if (t.ok())
    r = read_asic_log(s.stat + "\n" + t.text);
  else
    r.note = "OpenSTA failed: see " + t.path;
  r.tool_s = t.total_s.value_or(0);
  r.cached = s.cached && t.cached;
  return r;
}

std::string asic_markdown(const std::vector<Row>& rows) {
  std::ostringstream s;
  char buf[256];
  bool any = false;
  for (const Row& r : rows) any = any || r.asic_area_um2 || !r.asic_note.empty();
  if (!any) return "";
  bool energy = false;
  for (const Row& r : rows) energy = energy || r.energy_pj;
  s << "| arch | OSU 0.18 um area mm2 | cells | critical path ns | MHz |"
    << (energy ? " pJ/fragment |" : "") << "\n|---|---:|---:|---:|---:|" << (energy ? "---:|" : "")
    << "\n";
  for (const Row& r : rows) {
    if (r.asic_area_um2 && r.asic_critical_ns && r.asic_cells) {
      std::snprintf(buf, sizeof buf, "| %s | %.4f | %s | %.2f | %.0f |", r.arch.c_str(),
                    *r.asic_area_um2 * 1e-6, with_commas(*r.asic_cells).c_str(),
                    *r.asic_critical_ns, 1000.0 / *r.asic_critical_ns);
      s << buf;
    } else {
      s << "| " << r.arch << " | - | - | - | - (" << r.asic_note << ") |";
    }
    if (energy) {
      std::snprintf(buf, sizeof buf, " %.1f |", r.energy_pj.value_or(0.0));
      s << (r.energy_pj ? std::string(buf) : std::string(" - |"));
    }
    s << "\n";
  }
  s << "\nASIC: OSU 0.18 um standard cells (qflow-tech-osu018), an academic library at its typical "
       "corner "
       "(1.8 V, 25 C); Yosys `synth -flatten; dfflibmap; abc -liberty -constr` (BUFX2 drive, 0.01 "
       "pF loads) and "
       "OpenSTA `report_checks`: critical path = worst register-to-register, input-to-register or "
       "register-to-output path with setup, ideal clock. No wires, no placement: for ranking, not "
       "sign-off.";
  if (energy) {
    s << " pJ/fragment (--energy): toggles counted on the OSU netlist over 1 M uniform random "
         "fragments at "
         "100 MHz, one a clock; zero delay, so no glitches: a lower bound (docs/gates.md).";
  }
  s << "\n\n";
  return s.str();
}

double sta_power_mw(const std::string& netlist_v, double activity, double clock_mhz) {
  // Every activity is set before the first report_power: OpenSTA 2.0.17 caches power after it.
  const std::string tcl = netlist_v + ".power." + std::to_string(::getpid()) + ".tcl";
  char act[96];
  std::snprintf(act, sizeof act,
                "set_power_activity -global -activity %.6f -duty 0.5\nreport_power", activity);
  util::write_file_atomic(tcl, sta_script(netlist_v, 1000.0 / clock_mhz, act));
  const util::CmdResult r =
      util::run_cmd("sta -no_splash -exit " + util::shell_quote(tcl) + " 2>&1");
  std::remove(tcl.c_str());
  std::smatch m;
  if (r.exit_code() != 0 ||
      !std::regex_search(r.out, m, std::regex(R"(\nTotal\s+\S+\s+\S+\s+\S+\s+(\S+))"))) {
    throw std::runtime_error("OpenSTA report_power failed:\n" + r.out);
  }
  return std::stod(m[1]) * 1e3;
}

}  // namespace brdf::sim::tradeoff
