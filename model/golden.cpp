#include "golden.hpp"

#include <stdexcept>
#include <string>

#include "acos_frontend.hpp"
#include "core_spec.hpp"
#include "horner.hpp"

namespace brdf {
namespace {

void check_codes(std::int32_t cos_code, std::uint32_t n_code) {
  if (cos_code < kCosMinCode || cos_code > kCosMaxCode) {
    throw std::out_of_range("cos code " + std::to_string(cos_code) + " outside [" +
                            std::to_string(kCosMinCode) + ", " + std::to_string(kCosMaxCode) + "]");
  }
  if (n_code >= kNCodes) {
    throw std::out_of_range("n code " + std::to_string(n_code) + " outside [0, " +
                            std::to_string(kNCodes - 1) + "]");
  }
}

// brdf_acos then brdf_horner_core with brdf_paper_coef's A, B, C, on a conditioned input.
// paper_core and eval_trace both run this one function, so the traced intermediates are always
// those of the output; trace, when given, receives every step from u on.
std::uint32_t paper_datapath(std::int32_t t, int n, UnitTrace* trace) {
  const std::uint32_t u = u_of_cos(t);
  const std::int64_t psi = acos_psi_code(u);
  const spec::PaperCoef co = spec::paper_coef(n);
  HornerSteps h{};
  const std::uint32_t spec_code =
      horner_core(co.a, co.b, co.c, psi, false, trace != nullptr ? &h : nullptr);
  if (trace != nullptr) {
    trace->u = u;
    trace->psi = psi;
    trace->interval = co.interval;
    trace->a = co.a;
    trace->b = co.b;
    trace->s1 = h.s1;
    trace->h1 = h.h1;
    trace->s2 = h.s2;
    trace->f = h.f;
  }
  return spec_code;
}

}  // namespace

std::uint32_t paper_core(std::int32_t t, int n) { return paper_datapath(t, n, nullptr); }

UnitTrace eval_trace(std::int32_t cos_code, std::uint32_t n_code) {
  check_codes(cos_code, n_code);
  const Conditioned in = condition(cos_code, n_code);
  UnitTrace t{};
  t.n = in.n;
  t.cos_nonpos = in.zero;
  // For cos <= 0 the datapath still runs (on u's low bits, as the RTL does) but is unused.
  const std::uint32_t spec_code = paper_datapath(in.t, in.n, &t);
  t.out = {in.zero ? 0u : spec_code, in.flags};
  return t;
}

UnitResult eval(std::int32_t cos_code, std::uint32_t n_code) {
  check_codes(cos_code, n_code);
  return shell_eval<paper_core>(cos_code, n_code);
}

}  // namespace brdf
