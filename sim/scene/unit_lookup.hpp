// The one place the scene renderer asks a specular unit for cos^n: a list of distinct
// (cos_code, n_code) inputs in, one result per input out, through the Verilated RTL or the
// golden model of the chosen architecture.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "model/arch.hpp"
#include "model/formats.hpp"
#include "model/golden.hpp"
#include "sim/vector.hpp"

namespace brdf::scene {

enum class Engine {
  kRtl,     ///< the architecture's Verilated brdf_unit (sim::make_rtl_unit), at full rate
  kGolden,  ///< the architecture's bit-exact C++ model
};

/// Architectures the renderer can send fragments to: every one of the registry (model/arch.hpp)
/// whose input is brdf_unit's 16-bit Q1.14 cos, "paper" first.
const std::vector<const arch::Config*>& available_archs();
/// Whether the renderer can send fragments to `a`: its input is the 16-bit Q1.14 cos.
bool renders(const arch::Config& a);
/// Throws std::invalid_argument naming `a` and its input width unless renders(a).
void check_renders(const arch::Config& a);

struct UnitRunStats {
  std::uint64_t transactions = 0;  ///< inputs the unit was given (== results delivered)
  std::uint64_t cycles = 0;        ///< clock cycles of the stream (0 for the golden engine)
  int lanes = 1;                   ///< units in lockstep behind `cycles` (the lanes model's)
};

/// Results for `in`, in input order. Throws std::runtime_error if the RTL loses or reorders a
/// transaction.
std::vector<UnitResult> run_unit(const std::vector<sim::Vector>& in, Engine engine,
                                 const arch::Config& arch, UnitRunStats* stats = nullptr);

/// The key of one unit input, ordered by n then cos code (the order the unit is fed in).
inline std::uint32_t input_key(std::int32_t cos_code, std::uint32_t n) {
  return (n << 16) | static_cast<std::uint32_t>(cos_code - kCosMinCode);
}

/// The unit's results by input, kept across the frames of a sequence: each distinct
/// (cos_code, n) is simulated once, the first time a frame asks for it.
class ResultCache {
 public:
  /// check_renders(arch) first.
  ResultCache(Engine engine, const arch::Config& arch);
  /// Results for `distinct` (no input twice), in its order; only the inputs not seen before go
  /// to the unit, in `distinct`'s order. `stats` counts that run; `fresh` how many were new.
  std::vector<UnitResult> lookup(const std::vector<sim::Vector>& distinct, UnitRunStats* stats,
                                 std::uint64_t* fresh);
  std::size_t size() const { return known_.size(); }

 private:
  Engine engine_;
  const arch::Config& arch_;
  std::unordered_map<std::uint32_t, UnitResult> known_;
};

/// Streams `in` through a fresh RTL unit with an FST trace open at `fst_path` (for
/// --trace-pixel), 10 ns a clock (the default 100 MHz); returns the results in input order.
std::vector<UnitResult> trace_unit(const std::vector<sim::Vector>& in, const arch::Config& arch,
                                   const std::string& fst_path, UnitRunStats* stats = nullptr);

}  // namespace brdf::scene
