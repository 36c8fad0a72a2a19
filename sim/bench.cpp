#include "sim/bench.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <thread>
#include <vector>

#include "model/arch.hpp"
#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "model/nearest.hpp"
#include "model/reference.hpp"
#include "sim/harness.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_checkpoint.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/process.hpp"
#include "sim/util/provenance.hpp"
#include "sim/util/timer.hpp"

namespace brdf::sim {
namespace {

// A sweep of configuration `a` (--arch; the README's is the paper's unit), on its lanes model
// unless `model` says otherwise, or on the units `make` makes (the gate engine).
double timed_sweep(bool rtl, unsigned threads, const std::vector<std::uint32_t>& ns,
                   bool pow_per_vector, SweepResult* keep, const arch::Config& a,
                   Model model = Model::kLanes,
                   const std::function<std::unique_ptr<RtlUnit>()>& make = nullptr) {
  SweepConfig cfg = sweep_config(a);
  if (model != Model::kLanes) cfg.make_unit = [&a, model] { return make_rtl_unit(a, model); };
  if (make) cfg.make_unit = make;
  cfg.n_codes = ns;
  cfg.rtl = rtl;
  cfg.threads = threads;
  cfg.progress = false;
  cfg.ref_pow_per_vector = pow_per_vector;
  const SweepResult r = run_sweep(cfg);
  if (keep != nullptr) *keep = r;
  return r.wall_s;
}

// The README's sweep with a checkpoint in `work`: its wall time, its writes and their CPU time.
void checkpointed_sweep(unsigned threads, const std::vector<std::uint32_t>& ns,
                        const std::string& work, BenchFigures& f) {
  SweepConfig cfg = sweep_config(arch::resolve("paper"));
  cfg.n_codes = ns;
  cfg.threads = threads;
  cfg.progress = false;
  CheckpointOptions o;
  o.path = work + "/checkpoint.json";
  o.every_s = BenchFigures::kCheckpointEveryS;
  o.handle_signals = false;  // Ctrl-C stops the benchmark as usual
  CheckpointCost cost;
  const SweepResult r = run_checkpointed(cfg, o, &cost);
  remove_checkpoint(o.path);
  f.checkpointed_s = r.wall_s;
  f.checkpoint_writes = cost.writes;
  f.checkpoint_write_s = cost.write_cpu_s;
  f.mismatches += r.mismatches;
}

std::vector<std::uint32_t> codes(std::uint32_t lo, std::uint32_t hi) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t n = lo; n <= hi; ++n) v.push_back(n);
  return v;
}

// Icarus on `count` random vectors through tests/rtl/brdf_unit_tb.sv; returns the vvp wall time
// (compilation excluded) or a negative value when Icarus is unavailable or fails.
double icarus_seconds(const BenchOptions& o, const std::string& work) {
  util::ensure_dir(work);
  std::mt19937_64 rng(2024);
  std::ofstream hex(work + "/vectors.hex");
  for (std::uint64_t i = 0; i < o.icarus_vectors; ++i) {
    const std::uint32_t c = static_cast<std::uint32_t>(rng() & 0xffff);
    const std::uint32_t n = static_cast<std::uint32_t>(rng() % kNCodes);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%07x\n", (c << 10) | n);
    hex << buf;
  }
  hex.close();
  std::string files;
  for (const std::string& f : rtl_sources()) files += util::shell_quote(f) + " ";
  const util::CmdResult compile = util::run_cmd(
      "iverilog -g2012 -o " + util::shell_quote(work + "/tb.vvp") + " -s brdf_unit_tb " + files +
      util::shell_quote(o.source_dir + "/tests/rtl/brdf_unit_tb.sv"));
  std::cout << compile.out;  // what iverilog prints, as if it shared our stdout
  if (compile.status != 0) return -1;
  const util::CmdResult run =
      util::run_cmd("vvp -n " + work + "/tb.vvp +vectors=" + work + "/vectors.hex +count=" +
                    std::to_string(o.icarus_vectors) + " +out=" + work + "/out.txt > /dev/null");
  return run.status == 0 ? run.total_s : -1;
}

SliceRun icarus_run(const BenchOptions& o) {
  std::cerr << "bench: Icarus, " << o.icarus_vectors << " vectors...\n";
  SliceRun r;
  const double s = icarus_seconds(o, o.work + "/icarus");
  if (s > 0) {
    r.vectors = o.icarus_vectors;
    r.wall_s = s;
  } else {
    r.error = "iverilog/vvp failed or missing";
  }
  return r;
}

SliceRun systemc_run(const BenchOptions& o) {
  std::cerr << "bench: SystemC pipeline, " << o.systemc_vectors << " transactions...\n";
  const util::CmdResult c =
      util::run_cmd("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1 " + o.systemc + " --transactions " +
                    std::to_string(o.systemc_vectors) + " --stall 0 --gap 0 > /dev/null");
  SliceRun r;
  if (c.status == 0) {
    r.vectors = o.systemc_vectors;
    r.wall_s = c.total_s;
  } else {
    r.error = "exit status " + std::to_string(c.status);
  }
  return r;
}

std::vector<ArchRun> per_arch_runs(unsigned threads, const std::vector<std::uint32_t>& ns) {
  std::vector<ArchRun> v;
  for (const arch::Config& info : arch::all()) {
    const std::string& name = info.name;
    std::cerr << "bench: " << name << ", golden-only and co-simulated exhaustive sweeps...\n";
    ArchRun a;
    a.arch = name;
    a.golden_s = timed_sweep(false, threads, ns, false, nullptr, info);
    SweepResult c;
    a.cosim_s = timed_sweep(true, threads, ns, false, &c, info);
    a.vectors = c.vectors;
    a.mismatches = c.mismatches;
    v.push_back(a);
  }
  return v;
}

volatile std::uint64_t reference_sink;  // where reference_run's checksum goes, so it is computed

// One thread: the series t^n of every cos code of the width along n = 1..1000, with (nearest) or
// without the exact reference's decision per vector; the checksum keeps either from being dropped.
double reference_seconds(int cos_width, bool nearest, std::uint64_t& checksum) {
  const int frac = cos_width - 2;
  const util::Stopwatch sw;
  for (std::int64_t c = -pow2(cos_width - 1); c < pow2(cos_width - 1); ++c) {
    PowSeries s(ref_t_q(static_cast<double>(c), frac));
    for (int n = kNMin; n <= kNMax; ++n, s.next()) {
      checksum += nearest ? nearest_code(c, n, frac, s.value())
                          : static_cast<std::uint64_t>(s.value() * 32768.0);
    }
  }
  return sw.seconds();
}

ReferenceRun reference_run(int cos_width) {
  std::cerr << "bench: exact reference, one thread, every " << cos_width
            << "-bit cos code x n 1..1000...\n";
  ReferenceRun r;
  r.cos_width = cos_width;
  std::uint64_t sum = 0;
  r.vectors = double(pow2(cos_width)) * (kNMax - kNMin + 1);
  r.series_s = reference_seconds(cos_width, false, sum);
  const std::uint64_t calls = nearest_exact_calls();
  r.nearest_s = reference_seconds(cos_width, true, sum);
  r.gmp_calls = nearest_exact_calls() - calls;
  reference_sink = sum;
  return r;
}

// Each architecture on both engines: a one-thread slice (RTL side per vector) and the full sweep.
std::vector<EngineRun> engine_runs(const BenchOptions& o, unsigned threads,
                                   const std::vector<std::uint32_t>& all) {
  std::vector<EngineRun> v;
  const auto slice = codes(1, 32);
  for (const std::string& name : o.engine_archs) {
    const arch::Config& a = arch::resolve(name);
    const GateSource g = o.gates(a);
    const double golden_full = timed_sweep(false, threads, all, false, nullptr, a);
    const double golden_slice = timed_sweep(false, 1, slice, false, nullptr, a);
    for (const bool gates : {false, true}) {
      std::cerr << "bench: " << name << " on " << (gates ? "the gate engine" : "Verilator")
                << "...\n";
      EngineRun r;
      r.arch = name;
      r.engine = gates ? "gates" : "verilator";
      r.isa = gates ? g.isa : "";
      const auto make = gates ? g.make : nullptr;
      r.slice_vectors = double(slice.size()) * double(1u << a.cos_width);
      r.golden_1thread_s = golden_slice;
      r.golden_full_s = golden_full;
      r.cosim_1thread_s = timed_sweep(true, 1, slice, false, nullptr, a, Model::kLanes, make);
      SweepResult c;
      r.full_s = timed_sweep(true, threads, all, false, &c, a, Model::kLanes, make);
      r.lanes = c.rtl_lanes;
      r.mismatches = c.mismatches;
      v.push_back(r);
    }
  }
  return v;
}

bool ok(const std::optional<SliceRun>& r) { return r && r->error.empty(); }

std::string format(const char* fmt, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

}  // namespace

double BenchFigures::icarus_mvps() const {
  return ok(icarus) ? double(icarus->vectors) / icarus->wall_s / 1e6 : 0.0;
}

BenchFigures run_bench(const BenchOptions& opts) {
  BenchFigures f;
  f.hardware_threads = std::max(1u, std::thread::hardware_concurrency());
  const unsigned hw = f.hardware_threads;
  const auto all = codes(0, kNCodes - 1);
  const arch::Config& arch = arch::resolve(opts.arch);
  f.arch = opts.arch;
  f.full_vectors = double(all.size()) * double(pow2(arch.cos_width));
  std::cerr << "bench: " << arch.name << ", golden-only sweep, all codes, " << hw
            << " threads...\n";
  f.golden_s = timed_sweep(false, hw, all, false, nullptr, arch);
  std::cerr << "bench: co-simulation sweep, all codes, " << hw << " threads...\n";
  SweepResult c;
  f.cosim_s = timed_sweep(true, hw, all, false, &c, arch);
  f.vectors = c.vectors;
  f.mismatches = c.mismatches;
  f.lanes = c.rtl_lanes;
  std::cerr << "bench: co-simulation sweep, all codes, a checkpoint every "
            << BenchFigures::kCheckpointEveryS << " s...\n";
  util::ensure_dir(opts.work);
  checkpointed_sweep(hw, all, opts.work, f);
  std::cerr << "bench: co-simulation sweep on the single-unit model, all codes...\n";
  f.cosim_single_s = timed_sweep(true, hw, all, false, nullptr, arch, Model::kSingle);
  // A slice for the single-thread and per-technique figures.
  const auto slice = codes(1, 128);
  f.slice_vectors = double(slice.size()) * double(pow2(arch.cos_width));
  std::cerr << "bench: slices (128 n codes): one thread, pow per vector...\n";
  f.cosim_1thread_s = timed_sweep(true, 1, slice, false, nullptr, arch);
  f.golden_1thread_s = timed_sweep(false, 1, slice, false, nullptr, arch);
  f.golden_1thread_pow_s = timed_sweep(false, 1, slice, true, nullptr, arch);
  for (int w : {kCos.width, kCos.width + 2}) f.reference.push_back(reference_run(w));
  if (!opts.skip_icarus) f.icarus = icarus_run(opts);
  if (!opts.systemc.empty()) f.systemc = systemc_run(opts);
  if (opts.per_arch) {
    f.per_arch = per_arch_runs(hw, all);
    for (const ArchRun& a : f.per_arch) f.mismatches += a.mismatches;
  }
  if (opts.gates) {
    f.engines = engine_runs(opts, hw, all);
    for (const EngineRun& e : f.engines) f.mismatches += e.mismatches;
  }
  return f;
}

nlohmann::ordered_json bench_json(const BenchFigures& f) {
  nlohmann::ordered_json j;
  j["arch"] = f.arch;
  j["machine"] = {{"hardware_threads", f.hardware_threads}};
  j["provenance"] = util::provenance();
  j["vectors"] = f.vectors;
  j["mismatches"] = f.mismatches;
  j["golden_s"] = f.golden_s;
  j["cosim_s"] = f.cosim_s;
  j["golden_mvps"] = f.golden_mvps();
  j["cosim_mvps"] = f.cosim_mvps();
  j["ratio_cosim_golden"] = f.cosim_s / f.golden_s;
  j["cosim_1thread_mvps"] = f.slice_vectors / f.cosim_1thread_s / 1e6;
  j["thread_scaling"] = f.thread_scaling();
  j["golden_1thread_series_mvps"] = f.slice_vectors / f.golden_1thread_s / 1e6;
  j["golden_1thread_pow_mvps"] = f.slice_vectors / f.golden_1thread_pow_s / 1e6;
  j["series_speedup"] = f.golden_1thread_pow_s / f.golden_1thread_s;
  const double golden_per_vector_s = f.golden_1thread_s / f.slice_vectors;
  for (const ReferenceRun& r : f.reference) {
    j["reference"].push_back(
        {{"cos_width", r.cos_width},
         {"vectors", r.vectors},
         {"series_s", r.series_s},
         {"series_and_nearest_s", r.nearest_s},
         {"ns_per_vector", r.ns_per_vector()},
         {"gmp_calls", r.gmp_calls},
         // its time on one thread against the golden sweep's, per vector
         {"share_of_golden_1thread", r.ns_per_vector() * 1e-9 / golden_per_vector_s}});
  }
  const double icarus_mvps = f.icarus_mvps();
  if (ok(f.icarus)) {
    j["icarus_vectors"] = f.icarus->vectors;
    j["icarus_s"] = f.icarus->wall_s;
    j["icarus_mvps"] = icarus_mvps;
    j["icarus_full_sweep_s_extrapolated"] = f.full_vectors / (icarus_mvps * 1e6);
    j["ratio_icarus"] = f.cosim_mvps() / icarus_mvps;
  } else if (f.icarus) {
    j["icarus_error"] = f.icarus->error;
  }
  if (ok(f.systemc)) {
    const double per_s = double(f.systemc->vectors) / f.systemc->wall_s;
    j["systemc_vectors"] = f.systemc->vectors;
    j["systemc_s"] = f.systemc->wall_s;
    j["systemc_mvps"] = per_s / 1e6;
    j["ratio_cosim_systemc"] = (f.full_vectors / f.cosim_s) / per_s;
  } else if (f.systemc) {
    j["systemc_error"] = f.systemc->error;
  }
  j["checkpoint"] = {{"every_s", BenchFigures::kCheckpointEveryS},
                     {"sweep_s", f.checkpointed_s},
                     {"writes", f.checkpoint_writes},
                     {"write_cpu_s", f.checkpoint_write_s},
                     {"write_each_cpu_s", f.checkpoint_write_each_s()},
                     {"share", f.checkpoint_share()},
                     {"wall_over_plain", f.checkpointed_s / f.cosim_s - 1.0}};
  j["lanes"] = f.lanes;
  j["cosim_single_model_s"] = f.cosim_single_s;
  j["lanes_speedup"] = f.cosim_single_s / f.cosim_s;
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  bool all_2x = !f.per_arch.empty();
  for (const ArchRun& a : f.per_arch) {
    per.push_back({{"arch", a.arch},
                   {"vectors", a.vectors},
                   {"mismatches", a.mismatches},
                   {"golden_s", a.golden_s},
                   {"cosim_s", a.cosim_s},
                   {"ratio_cosim_golden", a.cosim_s / a.golden_s}});
    all_2x = all_2x && a.cosim_s <= 2.0 * a.golden_s;
  }
  if (!f.per_arch.empty()) j["per_arch"] = per;
  nlohmann::ordered_json eng = nlohmann::ordered_json::array();
  for (const EngineRun& e : f.engines) {
    eng.push_back({{"arch", e.arch},
                   {"engine", e.engine},
                   {"isa", e.isa},
                   {"lanes", e.lanes},
                   {"rtl_ns_per_vector_1thread", e.rtl_ns_per_vector()},
                   {"full_sweep_s", e.full_s},
                   {"golden_full_sweep_s", e.golden_full_s},
                   {"ratio_cosim_golden", e.full_s / e.golden_full_s},
                   {"mismatches", e.mismatches}});
  }
  if (!f.engines.empty()) j["engines"] = eng;
  j["targets"] = {{"full_sweep_within_2s", f.cosim_s <= 2.0},
                  {"cosim_within_3x_golden", f.cosim_s <= 3.0 * f.golden_s},
                  {"icarus_100x", icarus_mvps > 0 && f.cosim_mvps() >= 100 * icarus_mvps},
                  {"full_sweep_within_1_4s", f.cosim_s <= 1.4},
                  {"cosim_within_1_6x_golden", f.cosim_s <= 1.6 * f.golden_s},
                  {"thread_scaling_1_9", f.thread_scaling() >= 1.9},
                  {"checkpoint_within_2pct", f.checkpoint_share() <= 0.02}};
  if (!f.per_arch.empty()) j["targets"]["per_arch_within_2x_golden"] = all_2x;
  return j;
}

std::string bench_table(const BenchFigures& f) {
  const char* const row = "%-44s %10.2f %12.1f\n";
  std::string t = format("%-44s %10s %12s\n", "measurement", "wall s", "M vectors/s");
  t += format(row, "golden model only, full sweep", f.golden_s, f.golden_mvps());
  t += format(row, "co-simulation (RTL + golden), full sweep", f.cosim_s, f.cosim_mvps());
  t += format(row, "co-simulation, full sweep, checkpointed", f.checkpointed_s,
              f.full_vectors / f.checkpointed_s / 1e6);
  t += format(row, "co-simulation, single-unit model, full sweep", f.cosim_single_s,
              f.full_vectors / f.cosim_single_s / 1e6);
  t += format(row, "co-simulation, 1 thread, 128 n", f.cosim_1thread_s,
              f.slice_vectors / f.cosim_1thread_s / 1e6);
  t += format(row, "golden, 1 thread, 128 n, PowSeries", f.golden_1thread_s,
              f.slice_vectors / f.golden_1thread_s / 1e6);
  t += format(row, "golden, 1 thread, 128 n, pow per vector", f.golden_1thread_pow_s,
              f.slice_vectors / f.golden_1thread_pow_s / 1e6);
  const double icarus_mvps = f.icarus_mvps();
  if (ok(f.icarus)) {
    t += format("%-44s %10.2f %12.3f\n", "Icarus Verilog, random slice", f.icarus->wall_s,
                icarus_mvps);
  }
  const double systemc_per_s = ok(f.systemc) ? double(f.systemc->vectors) / f.systemc->wall_s : 0;
  if (ok(f.systemc)) {
    t += format("%-44s %10.2f %12.2f\n", "SystemC pipeline, random slice", f.systemc->wall_s,
                systemc_per_s / 1e6);
  }
  if (!f.per_arch.empty()) {
    t += format("\n%-30s %10s %10s %8s %11s\n", "exhaustive sweep", "golden s", "co-sim s", "ratio",
                "mismatches");
    for (const ArchRun& a : f.per_arch) {
      t += format("%-30s %10.2f %10.2f %7.2fx %11llu\n", a.arch.c_str(), a.golden_s, a.cosim_s,
                  a.cosim_s / a.golden_s, static_cast<unsigned long long>(a.mismatches));
    }
  }
  if (!f.engines.empty()) {
    t += format("\n%-24s %-10s %6s %12s %10s %8s %11s\n", "engine comparison", "engine", "lanes",
                "RTL ns/vec", "full s", "/golden", "mismatches");
    for (const EngineRun& e : f.engines) {
      t += format("%-24s %-10s %6d %12.2f %10.2f %7.2fx %11llu\n", e.arch.c_str(), e.engine.c_str(),
                  e.lanes, e.rtl_ns_per_vector(), e.full_s, e.full_s / e.golden_full_s,
                  static_cast<unsigned long long>(e.mismatches));
    }
    t += format(
        "RTL ns/vec: one thread, co-simulated slice (n 1..32) minus golden-only slice (transposes "
        "and "
        "comparison included); gate engine: %s\n",
        f.engines.back().isa.c_str());
  }
  t += format(
      "\nco-simulation with %d units a Verilated model (lanes): %.2fx the single-unit model\n",
      f.lanes, f.cosim_single_s / f.cosim_s);
  t += format("co-simulation / golden-only: %.2fx (targets <= 3x, <= 1.6x)\n",
              f.cosim_s / f.golden_s);
  t += format("full sweep: %.2f s (targets <= 2 s, <= 1.4 s), %llu mismatches\n", f.cosim_s,
              static_cast<unsigned long long>(f.mismatches));
  t += format("thread scaling: %.2f (target >= 1.9)\n", f.thread_scaling());
  t += format(
      "checkpoint every %.0f s: %u writes of %.1f ms CPU each: %.2f %% of the sweep (target <= 2 "
      "%%; "
      "wall %+.1f %% over the plain sweep, noise included)\n",
      BenchFigures::kCheckpointEveryS, f.checkpoint_writes, 1e3 * f.checkpoint_write_each_s(),
      100.0 * f.checkpoint_share(), 100.0 * (f.checkpointed_s / f.cosim_s - 1.0));
  if (icarus_mvps > 0) {
    t += format("Verilator / Icarus: %.0fx (target >= 100x)\n", f.cosim_mvps() / icarus_mvps);
  }
  if (ok(f.systemc)) {
    t += format("C++ harness / SystemC: %.1fx\n", (f.full_vectors / f.cosim_s) / systemc_per_s);
  }
  t += format("PowSeries instead of pow per vector: %.2fx faster golden sweep\n",
              f.golden_1thread_pow_s / f.golden_1thread_s);
  for (const ReferenceRun& r : f.reference) {
    t += format(
        "exact reference (nearest code), %d-bit cos: %.2f ns per vector on one thread, %llu of "
        "%.0f inputs to GMP; %.0f %% of the golden sweep's time per vector\n",
        r.cos_width, r.ns_per_vector(), static_cast<unsigned long long>(r.gmp_calls), r.vectors,
        100.0 * r.ns_per_vector() * 1e-9 / (f.golden_1thread_s / f.slice_vectors));
  }
  return t;
}

}  // namespace brdf::sim
