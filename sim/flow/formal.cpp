#include "sim/flow/formal.hpp"

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "sim/flow/template.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/process.hpp"
#include "sim/util/provenance.hpp"

namespace brdf::sim::formal {
namespace {

// The RTL of --rtl-dir (a scratch tree: the planted-bug test), every configuration from it.
std::vector<std::string> tree_sources(const std::string& rtl_dir) {
  if (rtl_dir.empty()) return {};
  try {
    return rtl_paths(rtl_dir);
  } catch (const InputError& e) {
    throw InputError(std::string("--rtl-dir: ") + e.what());
  }
}

Check run_check(const std::string& mode, const std::string& smt2, const std::string& dir, int depth,
                const std::string& solver) {
  const std::string log = dir + "/" + mode + ".log";
  const std::string vcd = dir + "/" + mode + "_cex.vcd";
  std::string flags = mode == "induction" ? "-i " : mode == "cover" ? "-c " : "";
  if (mode != "cover") flags += "--dump-vcd " + util::shell_quote(vcd) + " ";
  // --unroll: without it z3 4.8 does not finish step 0 of the tracker's properties.
  const std::string cmd = "yosys-smtbmc -s " + util::shell_quote(solver) + " --unroll " + flags +
                          "-t " + std::to_string(depth) + " " + util::shell_quote(smt2) + " > " +
                          util::shell_quote(log) + " 2>&1";
  const util::CmdResult r = util::run_cmd(cmd);
  Check c = parse_log(mode, util::exists(log) ? util::read_file(log) : "", r.exit_code());
  c.seconds = r.total_s;
  c.log = log;
  if (!c.trace.empty()) c.trace = vcd;
  return c;
}

// Proves configuration `a` from `tree` (--rtl-dir's files) or, when empty, from its own RTL
// (tool_rtl(), written next to its logs).
ConfigResult prove(const Options& opts, const std::vector<std::string>& tree,
                   const arch::Config& a) {
  ConfigResult res;
  res.arch = a.name;
  res.latency_cycles = a.latency_cycles;
  res.depth = opts.depth > 0 ? opts.depth : a.latency_cycles + 4;
  const std::string dir = opts.out + "/" + a.name;
  util::ensure_dir(dir);
  const std::vector<std::string> files = tree.empty() ? tradeoff::write_tool_rtl(a, dir) : tree;
  const std::string script =
      write_script(dir + "/yosys.ys", yosys_script(files, a, dir + "/model.smt2"));
  const util::CmdResult y = util::run_cmd("yosys -q -s " + util::shell_quote(script) + " > " +
                                          util::shell_quote(dir + "/yosys.log") + " 2>&1");
  if (y.exit_code() != 0) {
    res.error =
        "yosys failed (exit " + std::to_string(y.exit_code()) + "): see " + dir + "/yosys.log";
    return res;
  }
  for (const char* mode : {"bmc", "induction", "cover"}) {
    res.checks.push_back(run_check(mode, dir + "/model.smt2", dir, res.depth, opts.solver));
  }
  return res;
}

}  // namespace

std::string yosys_script(const std::vector<std::string>& files, const arch::Config& a,
                         const std::string& smt2) {
  Fields f = rtl_fields(files, a);
  f.emplace_back("SMT2", smt2);
  return fill_template("formal.ys", f);
}

bool ConfigResult::proven() const {
  return error.empty() && checks.size() == 3 &&
         std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.passed; });
}

Check parse_log(const std::string& mode, const std::string& log_text, int exit_code) {
  Check c;
  c.mode = mode;
  static const std::regex failed(R"(Assert failed in \S+: (\S+))");
  static const std::regex reached(R"(Reached cover statement at (\S+) in step (\d+))");
  static const std::regex unreached(R"(Unreached cover statement at (\S+?)\.?$)");
  static const std::regex trace(R"(Writing trace to VCD file: (\S+))");
  bool status_passed = false;
  std::istringstream in(log_text);
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, failed)) c.failed.push_back(m[1]);
    if (std::regex_search(line, m, unreached)) c.failed.push_back(m[1]);
    if (std::regex_search(line, m, reached))
      c.reached.push_back(std::string(m[1]) + "@" + std::string(m[2]));
    if (std::regex_search(line, m, trace)) c.trace = m[1];
    if (line.find("Status: PASSED") != std::string::npos) status_passed = true;
  }
  std::sort(c.failed.begin(), c.failed.end());
  c.failed.erase(std::unique(c.failed.begin(), c.failed.end()), c.failed.end());
  c.passed = status_passed && exit_code == 0 && c.failed.empty();
  return c;
}

std::vector<ConfigResult> run(const Options& opts,
                              const std::function<void(const std::string&)>& progress) {
  const std::vector<std::string> tree = tree_sources(opts.rtl_dir);
  util::ensure_dir(opts.out);
  std::vector<ConfigResult> results(opts.archs.size());
  std::mutex mu;
  std::size_t done = 0;
  util::parallel_for(
      opts.archs.size(), static_cast<unsigned>(std::max(1, opts.jobs)), [&](std::size_t k) {
        results[k] = prove(opts, tree, *opts.archs[k]);
        const std::lock_guard<std::mutex> lock(mu);
        ++done;
        std::string line = "[" + std::to_string(done) + "/" + std::to_string(results.size()) +
                           "] " + results[k].arch + ": " +
                           (results[k].proven() ? "proven" : "FAILED");
        for (const Check& c : results[k].checks) {
          char t[32];
          std::snprintf(t, sizeof t, " %.1f s", c.seconds);
          line += " " + c.mode + (c.passed ? t : " failed");
        }
        progress(line + (results[k].error.empty() ? "" : " (" + results[k].error + ")"));
      });
  return results;
}

std::string to_json(const Options& opts, const std::vector<ConfigResult>& results) {
  nlohmann::ordered_json j;
  j["provenance"] = util::provenance();
  j["solver"] = opts.solver;
  j["abstraction"] =
      "every $mul and $div output cut to a free value; registers, tables and control kept";
  j["properties"] = {"P1 stable while stalled", "P2 in_ready == !out_valid || out_ready",
                     "P3 latency with out_ready held",
                     "P4 no loss, duplication or reordering (tracked tag)",
                     "P5 outputs 0 and invalid during and after reset, 0 whenever not valid"};
  j["proven"] =
      std::all_of(results.begin(), results.end(), [](const ConfigResult& r) { return r.proven(); });
  for (const ConfigResult& r : results) {
    nlohmann::ordered_json c{{"arch", r.arch},
                             {"latency_cycles", r.latency_cycles},
                             {"depth", r.depth},
                             {"proven", r.proven()}};
    if (!r.error.empty()) c["error"] = r.error;
    for (const Check& k : r.checks) {
      nlohmann::ordered_json e{{"passed", k.passed}, {"seconds", k.seconds}, {"failed", k.failed}};
      if (k.mode == "cover") e["reached"] = k.reached;
      if (!k.trace.empty()) e["counterexample_vcd"] = k.trace;
      c[k.mode] = e;
    }
    j["configs"].push_back(c);
  }
  return j.dump(2) + "\n";
}

std::string to_table(const std::vector<ConfigResult>& results) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%-26s %7s %5s %12s %12s %12s  %s\n", "configuration", "latency",
                "depth", "bmc", "induction", "cover", "verdict");
  s += line;
  for (const ConfigResult& r : results) {
    std::string cells[3] = {"-", "-", "-"};
    for (std::size_t k = 0; k < r.checks.size() && k < 3; ++k) {
      char t[32];
      std::snprintf(t, sizeof t, "%s %.1fs", r.checks[k].passed ? "pass" : "FAIL",
                    r.checks[k].seconds);
      cells[k] = t;
    }
    std::string verdict = r.proven() ? "proven" : "FAILED";
    for (const Check& c : r.checks) {
      for (const auto& f : c.failed) verdict += " " + c.mode + ":" + f;
    }
    if (!r.error.empty()) verdict += " " + r.error;
    std::snprintf(line, sizeof line, "%-26s %7d %5d %12s %12s %12s  %s\n", r.arch.c_str(),
                  r.latency_cycles, r.depth, cells[0].c_str(), cells[1].c_str(), cells[2].c_str(),
                  verdict.c_str());
    s += line;
  }
  return s;
}

}  // namespace brdf::sim::formal
