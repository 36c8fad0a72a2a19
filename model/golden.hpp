// Bit-exact golden model of brdf_unit: the paper's parabola behind an arccos front end.
//
// eval() performs exactly the integer operations of the RTL, in the same order and widths:
//   n clamp, cos saturation (shell.hpp) -> u = 1 - cos -> psi (brdf_acos, acos_frontend.hpp) ->
//   A = a1*n + a0, B = s_i*n + c_i (spec::paper_coef) ->
//   h1 = round(A*psi + B) -> f = round(h1*psi + C) -> clamp to [0, 1.0] (horner.hpp).
// It never includes Verilated code; the RTL is checked against it, not the other way round.
#pragma once

#include <cstdint>

#include "formats.hpp"
#include "shell.hpp"

namespace brdf {

/// Every intermediate of one evaluation, named as in the RTL (for waveforms, width checks and
/// the error budget).
struct UnitTrace {
  int n;              ///< clamped n
  bool cos_nonpos;    ///< cos <= 0: the output is forced to 0
  std::uint32_t u;    ///< 1 - saturated cos, Q0.14
  std::int64_t psi;   ///< Q1.17
  int interval;       ///< B(n) interval
  std::int64_t a, b;  ///< Q.16
  std::int64_t s1, h1, s2, f;
  UnitResult out;
};

/// brdf_acos and brdf_horner_core, the paper unit as an architecture core (model/shell.hpp): t the
/// saturated cos, Q1.14, 1..16384; n 1..1000. shell_eval<paper_core> is eval() without the
/// range check, shell_block<paper_core> its block form for sweeps.
std::uint32_t paper_core(std::int32_t t, int n);

/// The unit's output for a raw cos code (signed, kCosMinCode..kCosMaxCode) and n code
/// (0..1023). Codes outside those ranges are a caller bug: they throw std::out_of_range.
UnitResult eval(std::int32_t cos_code, std::uint32_t n_code);

/// eval() with every intermediate recorded.
UnitTrace eval_trace(std::int32_t cos_code, std::uint32_t n_code);

}  // namespace brdf
