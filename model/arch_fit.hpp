// The minimax and segmented architectures of the trade-off, both on cheb-rom's datapath (brdf_acos,
// then h1 = round(A x + B), f = round(h1 x + C), clamp to [0, 1]; brdf_horner_core in the RTL):
//
//   minimax    per-n A, B, C minimising the max abs error against cos^n over all of [0, pi/2],
//              with one rule added: f = 0 at and past the vertex (where 2 A psi + B >= 0), so a
//              parabola that opens upwards cannot rise again before pi/2.
//   segmented  the paper's parabola (its quantised A(n), B(n), C = 1) below psi1(n), then the
//              tail K (psi_e - psi)^2, joined C1 at psi1, 0 from psi_e on: the Horner variable
//              becomes x = max(psi_e - psi, 0) and (A, B, C) become (K, 0, 0) in the tail.
//
// Per-n constants come from fits stored in model/mmx_table.inc and model/seg_table.inc (written
// by `brdfsim gen`, from model/analysis/fit_search.cpp), quantised here; their tables in
// rtl/common/brdf_rom_pkg.sv (TabMinimax, TabSegmented) are generated from the quantised values.
#pragma once

#include <cstdint>
#include <string>

#include "arch.hpp"
#include "horner.hpp"
#include "paper_fit.hpp"

namespace brdf::arch {

// ---- minimax -----------------------------------------------------------------------------
/// A, B, C at Q.16 in cheb-rom's ROM fields (kChebAWidth, kChebBWidth, kChebCWidth).
const ChebCoef& mmx_coef(int n);  ///< n = 1..1000
/// The fit's max abs error over [0, pi/2] in real arithmetic (from model/mmx_table.inc).
double mmx_fit_error(int n);
std::uint32_t mmx_core(std::int32_t t, int n);

// ---- segmented ---------------------------------------------------------------------------
/// The paper's parabola q up to psi1, then q(psi) = k (psie - psi)^2 joined C1 at psi1,
/// 0 from psie on.
struct SegShape {
  Quadratic q;
  double psi1, psie, k;
};
/// The tail for a join at psi1 (q(psi1) > 0 > q'(psi1)): d = -2 q / q', psie = psi1 + d,
/// k = q / d^2.
SegShape seg_shape(const Quadratic& q, double psi1);
double seg_value(const SegShape& s, double psi);
struct SegParam {
  std::int64_t a, b;  ///< the paper's A(n), B(n), Q.16 signed (spec::paper_coef's values); C = 1.0
  std::int64_t psi1;  ///< join, Q1.17: the tail starts at psi >= psi1
  std::int64_t psie;  ///< tail end, Q1.17: 0 from here on
  std::int64_t k;     ///< tail coefficient K, Q.16 unsigned
};
const SegParam& seg_param(int n);  ///< n = 1..1000
/// The fit's max abs error in real arithmetic (from model/seg_table.inc).
double seg_fit_error(int n);
std::uint32_t seg_core(std::int32_t t, int n);
/// The unquantised per-n join of model/seg_table.inc.
double seg_psi1(int n);

/// The fields of segmented's ROM table, brdf_rom_pkg::TabSegmented (A, B signed; the rest
/// unsigned): the smallest that hold every entry (the model checks each), psi1 at psi's width
/// so the compare is psi's.
constexpr int kSegAWidth = 26, kSegBWidth = 20, kSegPsi1Width = 18, kSegPsieWidth = 19,
              kSegKWidth = 24;
constexpr int kSegEntryBits = kSegAWidth + kSegBWidth + kSegPsi1Width + kSegPsieWidth + kSegKWidth;

/// The Horner datapath of cheb-rom, minimax and segmented: model/horner.hpp (namespace brdf,
/// shared with the paper unit); the name stays here for arch:: callers.
using brdf::horner_core;

}  // namespace brdf::arch
