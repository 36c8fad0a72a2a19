// brdf_sc_pipeline: one run of the SystemC shading pipeline (see pipeline.hpp), checked by the
// scoreboard and reported. One elaboration per process, as SystemC requires.
//
// Exit code: 0 all transactions delivered once and bit-exact; 1 a mismatch, a lost, duplicated
// or reordered transaction, or a stuck pipeline; 2 bad options or input.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <systemc>

#include "sim/cli/eval_parse.hpp"
#include "sim/cli/exit_codes.hpp"
#include "sim/util/clock.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/timer.hpp"
#include "sim/systemc/pipeline.hpp"
#include "sim/systemc/report.hpp"
#include "verilated.h"
#include "verilated_fst_sc.h"

namespace {

struct Options {
  std::uint64_t transactions = 100000;
  std::uint64_t seed = 1;
  double stall = 0.0;
  double gap = 0.0;
  unsigned units = 1;
  std::string dispatch = "first-free";
  unsigned rate = 0;  // 0: as many as units
  unsigned in_fifo_depth = 16;
  unsigned unit_fifo_depth = 4;
  double clock_mhz = brdf::util::kDefaultClockMhz;
  std::string fragments, dump_fragments, out_results, fst, json, label;
  std::string fault = "none";
};

int run(const Options& o) {
  using namespace brdf;
  using namespace brdf::sc;

  // Inputs and outputs are checked before the (long) run.
  std::vector<sim::Vector> frags;
  if (!o.fragments.empty()) {
    const std::string text = util::read_file(o.fragments);
    try {
      frags = cli::parse_eval_input(text);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.fragments + ": " + e.what());
    }
  }
  for (const auto* p : {&o.dump_fragments, &o.out_results, &o.fst, &o.json}) {
    if (!p->empty()) util::check_writable(*p);
  }
  const std::uint64_t period_ps = util::period_ps(o.clock_mhz);

  sc_core::sc_set_time_resolution(1, sc_core::SC_PS);  // = the Verilated model's timeprecision
  if (!o.fst.empty()) Verilated::traceEverOn(true);

  PipelineConfig cfg;
  cfg.units = o.units;
  cfg.policy = o.dispatch == "rr" ? DispatchPolicy::RoundRobin : DispatchPolicy::FirstFree;
  cfg.in_fifo_depth = o.in_fifo_depth;
  cfg.unit_fifo_depth = o.unit_fifo_depth;
  cfg.stall = o.stall;
  cfg.period = sc_core::sc_time(static_cast<double>(period_ps), sc_core::SC_PS);
  cfg.seed = o.seed;
  cfg.keep_results = !o.out_results.empty();
  cfg.fault = o.fault == "drop"        ? Fault::Drop
              : o.fault == "duplicate" ? Fault::Duplicate
              : o.fault == "corrupt"   ? Fault::Corrupt
                                       : Fault::None;
  cfg.source.list = o.fragments.empty() ? nullptr : &frags;
  cfg.source.count = o.transactions;
  cfg.source.seed = o.seed;
  cfg.source.rate = o.rate ? o.rate : o.units;
  cfg.source.gap = o.gap;
  cfg.source.record = !o.dump_fragments.empty();

  const util::Stopwatch t_elab;
  auto top = std::make_unique<Pipeline>("top", cfg);
  sc_core::sc_start(sc_core::SC_ZERO_TIME);  // elaboration; traces may open only after it
  std::unique_ptr<VerilatedFstSc> fst;
  if (!o.fst.empty()) {
    fst = std::make_unique<VerilatedFstSc>();
    for (auto& u : top->unit) u.rtl().trace(fst.get(), 99);
    fst->open(o.fst.c_str());
    if (!fst->isOpen()) throw InputError("cannot open FST file '" + o.fst + "'");
  }
  const double elab_s = t_elab.seconds();

  const util::Stopwatch t_run;
  sc_core::sc_start();  // until the supervisor calls sc_stop(): all delivered, or the watchdog
  const double wall_s = t_run.seconds();
  top->scoreboard.finish();
  if (fst) fst->close();

  RunReport r;
  r.source = o.fragments.empty() ? "random" : o.fragments;
  r.label = !o.label.empty() ? o.label : o.fragments.empty() ? "random fragments" : o.fragments;
  r.seed = o.seed;
  r.units = o.units;
  r.dispatch = o.dispatch;
  r.rate = cfg.source.rate;
  r.in_fifo_depth = o.in_fifo_depth;
  r.unit_fifo_depth = o.unit_fifo_depth;
  r.stall = o.stall;
  r.gap = o.gap;
  r.period_ps = period_ps;
  r.clock_mhz = 1e6 / static_cast<double>(period_ps);
  const Scoreboard& sb = top->scoreboard;
  r.transactions = sb.total();
  r.sent = top->source.sent();
  for (auto& u : top->unit) {
    r.accepted += u.accepted();
    r.unit_starved_cycles += u.starved_cycles();
  }
  r.delivered = sb.delivered();
  r.mismatches = sb.mismatches();
  r.lost = sb.lost();
  r.duplicated = sb.duplicated();
  r.out_of_order = sb.out_of_order();
  r.timed_out = top->timed_out();
  r.cycles = top->cycles();
  r.stall_cycles = top->sink.stall_cycles();
  r.source_blocked_cycles = top->source.blocked_cycles();
  r.dispatch_blocked_cycles = top->dispatcher.blocked_cycles();
  r.gap_cycles = top->source.gap_cycles();
  r.latency_min = sb.min_latency();
  r.latency_max = sb.max_latency();
  r.latency_mean = sb.mean_latency();
  r.delivered_per_unit = sb.delivered_per_unit();
  r.simulated_s = static_cast<double>(r.cycles) * static_cast<double>(period_ps) * 1e-12;
  r.elaboration_wall_s = elab_s;
  r.wall_s = wall_s;

  std::cout << r.to_text() << std::flush;
  if (!o.json.empty()) util::write_file_atomic(o.json, r.to_json().dump(2) + "\n");
  if (!o.dump_fragments.empty()) {
    util::write_file_atomic(o.dump_fragments, cli::format_fragments(top->source.recorded()));
  }
  if (!o.out_results.empty()) {
    if (!r.pass()) {
      std::cerr << "brdf_sc_pipeline: run failed: --out-results not written\n";
    } else {
      util::write_file_atomic(o.out_results, cli::format_results(sb.inputs(), sb.results()));
    }
  }
  return r.pass() ? 0 : 1;
}

}  // namespace

int sc_main(int argc, char* argv[]) {
  // SystemC prints its banner (to stderr) before sc_main runs; SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
  // in the environment silences it. The "simulation stopped by user" note is ours to silence.
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);
  CLI::App app{
      "brdf_sc_pipeline: the Verilated brdf_unit (SystemC model) inside a clocked shading "
      "pipeline: fragment source, input FIFO, dispatcher over K units, golden reference, "
      "scoreboard, sink with random back-pressure."};
  Options o;
  auto* tx = app.add_option("--transactions,-n", o.transactions, "Random fragments to send")
                 ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 32))
                 ->capture_default_str();
  app.add_option("--seed", o.seed, "Seed of the random fragments, gaps and back-pressure")
      ->capture_default_str();
  app.add_option("--stall", o.stall, "Probability that the sink holds out_ready low in a cycle")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  app.add_option("--gap", o.gap, "Probability that the source offers nothing in a cycle")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  app.add_option("--units,-k", o.units, "brdf_units behind the dispatcher")
      ->check(CLI::Range(1u, 64u))
      ->capture_default_str();
  app.add_option("--dispatch", o.dispatch,
                 "rr (fragment i to unit i mod K, in order) or first-free (next unit with room)")
      ->check(CLI::IsMember({"rr", "first-free"}))
      ->capture_default_str();
  app.add_option("--rate", o.rate, "Fragments the source offers per clock (default: --units)")
      ->check(CLI::Range(1u, 64u));
  app.add_option("--fifo-depth", o.in_fifo_depth, "Input FIFO depth")
      ->check(CLI::Range(1u, 1u << 20))
      ->capture_default_str();
  app.add_option("--unit-fifo-depth", o.unit_fifo_depth,
                 "Depth of each unit's FIFO (2 or more sustains one fragment per clock)")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("--clock-mhz", o.clock_mhz, "Clock frequency (the period is rounded to even ps)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--fragments", o.fragments,
                 "Fragment file, lines 'cos_code n_code' (the brdfsim eval input), instead of "
                 "random fragments")
      ->excludes(tx);
  app.add_option("--dump-fragments", o.dump_fragments,
                 "Write the sent fragment stream as a fragment file");
  app.add_option("--out-results", o.out_results,
                 "Write 'cos_code n_code spec_code flags' lines in input order (as brdfsim eval)");
  app.add_option("--fst", o.fst, "FST waveform of every unit for the whole run");
  app.add_option("--json", o.json, "Write the report as JSON");
  app.add_option("--label", o.label, "Name of the fragment stream in the frame-time line");
  app.add_option("--inject-fault", o.fault,
                 "Test of the scoreboard: drop, duplicate or corrupt unit 0's 100th fragment "
                 "(the run must then fail)")
      ->check(CLI::IsMember({"none", "drop", "duplicate", "corrupt"}))
      ->capture_default_str();
  if (const int rc = brdf::cli::parse_args(app, argc, argv); rc >= 0) return rc;
  return brdf::cli::run_reporting("brdf_sc_pipeline", [&] { return run(o); });
}
