// The double-precision reference cos^n for an exactly decoded input code.
#pragma once

#include <cstdint>

namespace brdf {

/// cos value of a code, clamped to [0, 1]: the t of the reference t^n every metric compares with.
double ref_t(std::int32_t cos_code);
/// The same for a code (or a half-code: a cell edge) of the format Q1.frac, the input of an
/// architecture with another width; ref_t(c) is ref_t_q(c, kCos.frac) exactly.
double ref_t_q(double code, int frac);

/// t^n for t in [0, 1]. Results below 2^-1000 (far under the output's LSB, 2^-15) are returned
/// as exactly 0, so no denormal is ever produced or consumed; no NaN for t = 0.
double ref_pow(double t, int n);

/// Incremental t^n over n = 1, 2, ...: p(1) = t, p(k+1) = p(k) * t rounded, flushed to 0 under
/// ref_pow's threshold. One multiply per step instead of a pow call; since each value depends
/// only on (t, n), sweeps that use it give the same bits however they are split into shards.
/// Accurate to a few ulps times n (tests/model/test_reference.cpp checks it against ref_pow).
class PowSeries {
 public:
  explicit PowSeries(double t) : t_(t), p_(t) {}
  double value() const { return p_; }
  void next() { p_ = step(p_, t_); }
  /// One step of the series from p = t^k to t^(k+1).
  static double step(double p, double t) {
    const double q = p * t;
    return q < kFlush ? 0.0 : q;
  }
  static constexpr double kFlush = 9.332636185032189e-302;  // 2^-1000

 private:
  double t_;
  double p_;
};

}  // namespace brdf
