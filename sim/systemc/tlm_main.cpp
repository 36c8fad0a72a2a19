// brdf_tlm: the unit as a TLM-2.0 target (tlm_target.hpp) at either fidelity, driven by the
// example shader core (shader_core.hpp) with a fragment file. Prints the stream's cycles, its
// simulated time and the wall time; --out-results writes what `brdfsim eval` writes.
//
// Exit code: 0 every block went through; 1 an error response or an internal error; 2 bad
// options or input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <systemc>

#include "sim/cli/command.hpp"
#include "sim/cli/eval_parse.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/harness.hpp"
#include "sim/systemc/shader_core.hpp"
#include "sim/systemc/tlm_map.hpp"
#include "sim/systemc/tlm_target.hpp"
#include "sim/util/clock.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/timer.hpp"

namespace {

struct Options {
  std::string fragments, fidelity = "lt", arch = "paper", out_results, json;
  unsigned block = 256;
  double clock_mhz = brdf::util::kDefaultClockMhz;
};

struct Top : sc_core::sc_module {
  brdf::sc::UnitTarget unit;
  brdf::sc::ShaderCore core;
  Top(const sc_core::sc_module_name& n, const Options& o, const brdf::arch::Config& a,
      brdf::sc::Fidelity f, const sc_core::sc_time& period,
      const std::vector<brdf::sim::Vector>& frags)
      : sc_module(n), unit("unit", a, f, period), core("core", frags, o.block) {
    core.socket.bind(unit.socket);
  }
};

// The options' values the parser cannot check besides the architecture: the files, the clock.
std::vector<brdf::sim::Vector> checked_input(const Options& o) {
  using brdf::InputError;
  brdf::util::period_ps(o.clock_mhz);
  for (const auto* p : {&o.out_results, &o.json}) {
    if (!p->empty()) brdf::util::check_writable(*p);
  }
  try {
    return brdf::cli::parse_eval_input(brdf::util::read_file(o.fragments));
  } catch (const std::invalid_argument& e) {
    throw InputError(o.fragments + ": " + e.what());
  }
}

int run(const Options& o) {
  using namespace brdf;
  const sc::Fidelity f =
      o.fidelity == "ca" ? sc::Fidelity::CycleAccurate : sc::Fidelity::LooselyTimed;
  const arch::Config& a = cli::arch_option(o.arch);  // InputError naming it and the known ones
  const std::vector<sim::Vector> frags = checked_input(o);
  const std::uint64_t period_ps = util::period_ps(o.clock_mhz);
  sc_core::sc_set_time_resolution(1, sc_core::SC_PS);
  const sc_core::sc_time period(static_cast<double>(period_ps), sc_core::SC_PS);
  Top top("top", o, a, f, period, frags);
  const util::Stopwatch t_run;
  // CPU time too: on a machine shared with other runs a fairer measure than the wall time.
  const std::clock_t cpu0 = std::clock();
  sc_core::sc_start();  // until the shader core's thread ends
  const double wall_s = t_run.seconds();
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;

  const std::uint64_t ps = sc_core::sc_time_stamp().value();
  const bool ok = top.core.done() && top.core.results().size() == frags.size();
  nlohmann::ordered_json j;
  j["fidelity"] = sc::fidelity_name(f);
  j["arch"] = o.arch;
  j["fragments"] = frags.size();
  j["blocks"] = top.core.blocks();
  j["block"] = o.block;
  j["period_ps"] = period_ps;
  j["cycles"] = ps / period_ps;  // the stream's time at the unit's clock
  j["unit_cycles"] = top.unit.cycles();
  j["simulated_s"] = static_cast<double>(ps) * 1e-12;
  j["wall_s"] = wall_s;
  j["fragments_per_wall_s"] = wall_s > 0 ? static_cast<double>(frags.size()) / wall_s : 0.0;
  j["cpu_s"] = cpu_s;
  j["fragments_per_cpu_s"] = cpu_s > 0 ? static_cast<double>(frags.size()) / cpu_s : 0.0;
  j["pass"] = ok;
  if (!ok) j["error"] = top.core.error();
  std::cout << "brdf_tlm: " << j.dump() << "\n";
  if (!o.json.empty()) util::write_file_atomic(o.json, j.dump(2) + "\n");
  if (!ok) {
    std::cerr << "brdf_tlm: " << top.core.error() << "\n";
    return 1;
  }
  if (!o.out_results.empty()) {
    util::write_file_atomic(o.out_results, cli::format_results(frags, top.core.results()));
  }
  return 0;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  CLI::App app{
      "brdf_tlm: the specular unit as a TLM-2.0 target (register and stream map: "
      "docs/systemc.md), loosely timed (golden model, annotated delay) or cycle-accurate "
      "(Verilated RTL), fed a fragment file in blocks by an example shader core."};
  Options o;
  app.add_option("--fragments", o.fragments,
                 "Fragment file, lines 'cos_code n_code' (brdfsim eval's input, scene "
                 "--dump-fragments)")
      ->required();
  app.add_option("--fidelity", o.fidelity, "lt (golden model) or ca (Verilated RTL)")
      ->check(CLI::IsMember({"lt", "ca"}))
      ->capture_default_str();
  app.add_option("--arch", o.arch, "Architecture (brdfsim info lists them)")->capture_default_str();
  app.add_option("--block", o.block, "Fragments per transaction")
      ->check(CLI::Range(1u, brdf::tlm_map::kMaxBlock))
      ->capture_default_str();
  app.add_option("--clock-mhz", o.clock_mhz, "The unit's clock (period rounded to even ps)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--out-results", o.out_results,
                 "Write 'cos_code n_code spec_code flags' lines in input order (as brdfsim eval)");
  app.add_option("--json", o.json, "Write the report as JSON");
  if (const int rc = brdf::cli::parse_args(app, argc, argv); rc >= 0) return rc;
  return brdf::cli::run_reporting("brdf_tlm", [&] { return run(o); });
}
