// `brdfsim bench`: how close the exhaustive co-simulation runs to its limit, measured in one run
// on one machine: the golden model alone, the Verilated co-simulation, the SystemC pipeline on a
// slice and Icarus Verilog on a slice, with the ratios the targets are stated in. Figures, not
// pass/fail: the machine may be shared.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/harness.hpp"

namespace brdf::sim {

/// The gate engine's units of an architecture (sim/gates/gate_engine.hpp), given by the caller
/// so that this library needs no gate engine; the string names the word width for the report.
struct GateSource {
  std::function<std::unique_ptr<RtlUnit>()> make;
  std::string isa;
};

struct BenchOptions {
  std::string source_dir;  ///< the checkout: rtl/brdf.f and tests/rtl/brdf_unit_tb.sv for Icarus
  std::string work;        ///< absolute scratch directory
  std::uint64_t icarus_vectors = 1000000;
  bool skip_icarus = false;
  std::string systemc;  ///< the brdf_sc_pipeline executable; empty: leave SystemC out
  std::uint64_t systemc_vectors = 1000000;
  bool per_arch = false;  ///< every built architecture's exhaustive sweep, golden-only and co-sim
  std::string arch = "paper";  ///< the configuration of the headline sweeps (any --arch value)
  /// Set: both engines on these architectures (EngineRun); unset: no gate engine.
  std::function<GateSource(const arch::Config& arch)> gates;
  std::vector<std::string> engine_archs = {"paper", "exp2log2-w16-l8-e6-f18"};
};

/// One architecture on one engine: the RTL side's cost per vector on one thread (co-simulated
/// slice minus golden-only slice: the transposes and the comparison included) and the full
/// exhaustive sweep on every thread.
struct EngineRun {
  std::string arch, engine;  ///< engine: "verilator" or "gates"
  std::string isa;           ///< the gate engine's word ("AVX-512, 512 lanes")
  int lanes = 0;
  double slice_vectors = 0, cosim_1thread_s = 0, golden_1thread_s = 0;
  double full_s = 0, golden_full_s = 0;
  std::uint64_t mismatches = 0;
  double rtl_ns_per_vector() const {
    return (cosim_1thread_s - golden_1thread_s) / slice_vectors * 1e9;
  }
};

/// A timed run of an external simulator on a slice; `error` set when it failed.
struct SliceRun {
  std::uint64_t vectors = 0;
  double wall_s = 0;
  std::string error;
};

/// One architecture's exhaustive sweep, golden model alone and co-simulated.
struct ArchRun {
  std::string arch;
  std::uint64_t vectors = 0, mismatches = 0;
  double golden_s = 0, cosim_s = 0;
};

/// The exact reference (model/nearest.hpp) on one thread over every code of a cos width x
/// n = 1..1000, its estimates from the series as the sweep's: the series alone, series plus
/// reference, and how many inputs went to GMP.
struct ReferenceRun {
  int cos_width = 16;
  double vectors = 0, series_s = 0, nearest_s = 0;
  std::uint64_t gmp_calls = 0;
  double ns_per_vector() const { return (nearest_s - series_s) / vectors * 1e9; }
};

struct BenchFigures {
  std::string arch;  ///< the configuration of the headline sweeps
  unsigned hardware_threads = 1;
  int lanes = 1;  ///< units in one Verilated model in the co-simulation (BRDF_LANES)
  std::uint64_t vectors = 0, mismatches = 0;   ///< of the full co-simulation sweep
  double full_vectors = 0, slice_vectors = 0;  ///< all codes x every cos code; the 128-n slice
  double golden_s = 0, cosim_s = 0;            ///< full sweeps, every thread
  double cosim_single_s = 0;                   ///< the full co-simulation on the one-unit model
  double cosim_1thread_s = 0, golden_1thread_s = 0, golden_1thread_pow_s = 0;  ///< the slice
  /// The full co-simulation again with a checkpoint written every kCheckpointEveryS seconds.
  double checkpointed_s = 0;
  unsigned checkpoint_writes = 0;
  double checkpoint_write_s = 0;  ///< CPU time of the writes (CheckpointCost::write_cpu_s)
  std::optional<SliceRun> icarus, systemc;  ///< unset: not run
  std::vector<ArchRun> per_arch;            ///< empty unless BenchOptions::per_arch
  std::vector<ReferenceRun> reference;      ///< the unit's 16-bit input, and 18 bits

  static constexpr double kCheckpointEveryS = 1.0;  ///< 5x as often as brdfsim sweep's default
  std::vector<EngineRun> engines;                   ///< empty unless BenchOptions::gates

  double golden_mvps() const { return full_vectors / golden_s / 1e6; }
  /// The checkpoint's work as a share of the sweep it was part of.
  double checkpoint_share() const { return checkpoint_write_s / checkpointed_s; }
  /// CPU time of one write (0: none made).
  double checkpoint_write_each_s() const {
    return checkpoint_writes ? checkpoint_write_s / checkpoint_writes : 0.0;
  }
  double cosim_mvps() const { return full_vectors / cosim_s / 1e6; }
  /// Co-simulation rate on every thread over the rate on one.
  double thread_scaling() const {
    return (full_vectors / cosim_s) / (slice_vectors / cosim_1thread_s);
  }
  /// 0 when Icarus did not run or failed.
  double icarus_mvps() const;
};

/// Runs every measurement, with progress on stderr.
BenchFigures run_bench(const BenchOptions& opts);

/// The figures and the targets as `brdfsim bench --json` writes them.
nlohmann::ordered_json bench_json(const BenchFigures& f);

/// The table and the ratios `brdfsim bench` prints.
std::string bench_table(const BenchFigures& f);

}  // namespace brdf::sim
