#include "metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace brdf {

void ErrorStats::merge(const ErrorStats& o) {
  if (o.count == 0) return;
  if (count == 0) {
    *this = o;
    return;
  }
  const bool o_after = o.first_code > last_code;
  const bool o_before = o.last_code < first_code;
  if (!o_after && !o_before) throw std::invalid_argument("ErrorStats::merge: code ranges overlap");
  // Maxima: ties go to the smaller code, so the result does not depend on merge order.
  auto better = [](double a, std::int32_t ca, double b, std::int32_t cb) {
    return a > b || (a == b && ca < cb);
  };
  if (better(o.max_abs, o.max_abs_code, max_abs, max_abs_code)) {
    max_abs = o.max_abs;
    max_abs_code = o.max_abs_code;
    max_abs_ref = o.max_abs_ref;
  }
  if (better(o.max_rel_core, o.max_rel_code, max_rel_core, max_rel_code)) {
    max_rel_core = o.max_rel_core;
    max_rel_code = o.max_rel_code;
  }
  max_abs_cell = std::max(max_abs_cell, o.max_abs_cell);
  max_abs_cell_ideal = std::max(max_abs_cell_ideal, o.max_abs_cell_ideal);
  monotonic_violations += o.monotonic_violations;
  not_nearest += o.not_nearest;
  if (o_after) {
    if (o.first_out < last_out) ++monotonic_violations;
    last_code = o.last_code;
    last_out = o.last_out;
  } else {
    if (first_out < o.last_out) ++monotonic_violations;
    first_code = o.first_code;
    first_out = o.first_out;
  }
  count += o.count;
  sum_sq_fx += o.sum_sq_fx;
  core_count += o.core_count;
  display_differ += o.display_differ;
  if (o.max_display > max_display) max_display = o.max_display;
}

double ErrorStats::rms() const {
  if (count == 0) return 0.0;
  return std::sqrt(std::ldexp(static_cast<double>(sum_sq_fx), -kSqFrac) / double(count));
}

bool ErrorStats::operator==(const ErrorStats& o) const {
  return count == o.count && max_abs == o.max_abs && max_abs_code == o.max_abs_code &&
         sum_sq_fx == o.sum_sq_fx && core_count == o.core_count && max_rel_core == o.max_rel_core &&
         max_rel_code == o.max_rel_code && max_display == o.max_display &&
         display_differ == o.display_differ && monotonic_violations == o.monotonic_violations &&
         not_nearest == o.not_nearest && first_code == o.first_code && last_code == o.last_code &&
         first_out == o.first_out && last_out == o.last_out && max_abs_cell == o.max_abs_cell &&
         max_abs_cell_ideal == o.max_abs_cell_ideal;
}

std::string u128_to_string(u128 v) {
  if (v == 0) return "0";
  std::string s;
  while (v != 0) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(v % 10)));
    v /= 10;
  }
  return s;
}

u128 u128_from_string(const std::string& s) {
  if (s.empty()) throw std::invalid_argument("empty 128-bit counter");
  u128 v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') throw std::invalid_argument("bad 128-bit counter '" + s + "'");
    v = v * 10 + static_cast<unsigned>(c - '0');
  }
  return v;
}

}  // namespace brdf
