#include "golden.hpp"

#include <stdexcept>
#include <string>

#include "acos_frontend.hpp"
#include "core_spec.hpp"
#include "fixed.hpp"
#include "horner.hpp"
#include "paper_fit.hpp"

namespace brdf {

UnitTrace eval_trace(std::int32_t cos_code, std::uint32_t n_code) {
  if (cos_code < kCosMinCode || cos_code > kCosMaxCode) {
    throw std::out_of_range("cos code " + std::to_string(cos_code) + " outside [" +
                            std::to_string(kCosMinCode) + ", " + std::to_string(kCosMaxCode) + "]");
  }
  if (n_code >= kNCodes) {
    throw std::out_of_range("n code " + std::to_string(n_code) + " outside [0, " +
                            std::to_string(kNCodes - 1) + "]");
  }
  const Conditioned in = condition(cos_code, n_code);
  UnitTrace t{};
  t.n = in.n;
  t.cos_nonpos = in.zero;
  // For cos <= 0 the front end still runs (on u's low bits, as the RTL does) but is unused.
  t.u = u_of_cos(in.t);
  t.psi = acos_psi_code(t.u);
  const spec::PaperCoef co = spec::paper_coef(t.n);
  t.interval = co.interval;
  t.a = co.a;
  t.b = co.b;
  HornerSteps h{};
  const std::uint32_t spec_code = horner_core(co.a, co.b, co.c, t.psi, false, &h);
  t.s1 = h.s1;
  t.h1 = h.h1;
  t.s2 = h.s2;
  t.f = h.f;
  t.out = {t.cos_nonpos ? 0u : spec_code, in.flags};
  return t;
}

UnitResult eval(std::int32_t cos_code, std::uint32_t n_code) {
  return eval_trace(cos_code, n_code).out;
}

}  // namespace brdf
