// The sweep engine: (cos code x n code) vectors through the Verilated unit, each compared bit for
// bit with the golden model, with the error against cos^n accumulated per legal n.
//
// One path for every architecture: per n code, the golden model's block and the RTL's block
// (RtlUnit::run_full_rate) are compared in order. Work is split by n code: each thread owns one
// RtlUnit (context and model created inside the thread) and takes the next n code from a shared
// counter; per-n statistics are merged exactly, so the result does not depend on the thread
// count or on sharding.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/arch.hpp"
#include "model/golden.hpp"
#include "model/metrics.hpp"
#include "sim/harness.hpp"

namespace brdf::sim {

struct Shard {
  unsigned index = 0;  ///< k of k/N, 0-based
  unsigned count = 1;  ///< N
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "k/N" with 0 <= k < N; throws std::invalid_argument naming the text otherwise.
Shard parse_shard(const std::string& text);

/// The n codes of `all` that shard k/N takes: every N-th, starting at k (balances load).
std::vector<std::uint32_t> shard_codes(const std::vector<std::uint32_t>& all, const Shard& s);

struct SweepResult;

/// The mismatches a report keeps (the first, by n then cos code), a sweep's and a merge's alike.
constexpr std::size_t kKeptMismatches = 10;

struct SweepConfig {
  std::vector<std::uint32_t> n_codes;  ///< n codes to sweep, each 0..1023
  std::int32_t cos_lo = kCosMinCode;   ///< first cos code (inclusive)
  std::int32_t cos_hi = kCosMaxCode;   ///< last cos code (inclusive)
  int cos_frac = kCos.frac;            ///< input Q1.cos_frac: a knob of some architectures
  /// Also the error against the continuous cos each code stands for (ErrorStats::add_cell).
  /// Costs a second reference series.
  bool cell_error = false;
  unsigned threads = 0;  ///< 0: every hardware thread
  bool rtl = true;       ///< false: golden model only (the speed limit)
  /// Reference by a pow() call per vector instead of PowSeries steps along n; only for the
  /// benchmark that measures what the series saves. Same metrics to about 1e-13 relative.
  bool ref_pow_per_vector = false;
  bool progress = true;                           ///< progress lines on stderr
  std::size_t keep_mismatches = kKeptMismatches;  ///< how many mismatches to keep for the report
  Shard shard;                                    ///< recorded in the report
  /// The architecture swept (its name goes into the report), its golden block evaluator and a
  /// factory of its RTL (called once inside each thread); sweep_config() sets all three.
  const arch::Config* arch = nullptr;
  arch::BlockEval golden_block;
  std::function<std::unique_ptr<RtlUnit>()> make_unit;
  /// Called on a worker thread with each n code's part of the result as soon as that code is
  /// swept (a result over it alone, joined with SweepResult::merge): what a checkpoint records.
  /// Must be thread-safe; unset: not called.
  std::function<void(const SweepResult&)> on_n_done;
};

/// A sweep of architecture `a` over its whole input format (every cos code, every n code).
SweepConfig sweep_config(const arch::Config& a);

struct Mismatch {
  std::int32_t cos_code;
  std::uint32_t n_code;
  UnitResult rtl, golden;
};

struct SweepResult {
  std::string arch = "paper";  ///< the configuration's name: merge refuses to mix two
  /// Where and when it was measured (util::provenance()): run_sweep() fills it; a merge keeps
  /// the first part's, where the shards ran; null in a report from before the field.
  nlohmann::ordered_json provenance;
  std::string engine = "rtl";
  std::uint64_t vectors = 0;
  std::uint64_t mismatches = 0;
  std::vector<Mismatch> first_mismatches;  ///< sorted by (n, cos)
  std::map<int, ErrorStats> per_n;         ///< legal n only (illegal codes are compared only)
  std::vector<std::uint32_t> n_codes;      ///< the n codes this result covers, sorted
  std::int32_t cos_lo = 0, cos_hi = 0;
  int cos_frac = kCos.frac;      ///< input format Q1.cos_frac of the codes
  std::uint64_t rtl_cycles = 0;  ///< clock cycles of the RTL model
  int rtl_lanes = 0;             ///< units in lockstep in that model (0: golden only)
  double wall_s = 0.0;
  unsigned threads = 1;
  std::vector<std::string> shards;  ///< "k/N" of each shard joined into this result

  /// Legal outputs that are not the correctly rounded code (the sum of the per-n counts).
  std::uint64_t not_nearest() const;
  /// Joins a result over other n codes (or other cos ranges of the same n) of the same
  /// architecture. Throws std::invalid_argument when the two cover the same (n, cos) vectors
  /// twice or are of different architectures.
  void merge(const SweepResult& o);
};

/// In-core test of the reference: psi <= b(n), i.e. t >= cos(b(n)). Exposed so every report
/// classifies codes the same way.
double core_cos_threshold(int n);

SweepResult run_sweep(const SweepConfig& cfg);

/// A result of sweep `cfg` over no vectors yet: its architecture, engine and cos range, what
/// every part of the sweep starts from.
SweepResult empty_result(const SweepConfig& cfg);

/// What decides a sweep's results besides its options: this executable's bytes (the golden
/// models) and, with `rtl`, the key of the configuration's lanes model in the model cache
/// (computed, not built; defined with the model factory, sim/rtl_units.cpp). The trade-off's
/// sweep cache and the sweep's checkpoints are keyed by it.
std::string sweep_build_id(const arch::Config& arch, bool rtl);

}  // namespace brdf::sim
