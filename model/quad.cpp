#include "quad.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace brdf::arch {

QuadTable quad_fit(const std::function<long double(long double)>& f,
                   const std::function<long double(long double, long double)>& d3, long double lo,
                   long double h, int bits, int rest, int frac, const std::string& what) {
  QuadTable t;
  t.bits = bits;
  t.rest = rest;
  t.frac = frac;
  const long double scale = std::ldexp(1.0L, frac);
  const long double pi = 3.141592653589793238462643383279502884L;
  long double d3max = 0;
  std::int64_t m0 = 0, m1 = 0, m2 = 0;
  for (int i = 0; i < (1 << bits); ++i) {
    const long double a = lo + i * h;
    // The nodes u_j in [0, 1] and f there; p(u) = p0 + p1 u + p2 u^2 through them (Newton form).
    long double u[3], y[3];
    for (int j = 0; j < 3; ++j) {
      u[j] = (1 + std::cos((2 * j + 1) * pi / 6)) / 2;
      y[j] = f(a + u[j] * h);
    }
    const long double d01 = (y[1] - y[0]) / (u[1] - u[0]), d12 = (y[2] - y[1]) / (u[2] - u[1]);
    const long double p2 = (d12 - d01) / (u[2] - u[0]);
    const long double p1 = d01 - p2 * (u[0] + u[1]);
    const long double p0 = y[0] - u[0] * (p1 + p2 * u[0]);
    if (p0 < 0 || p1 < 0 || p2 < 0)
      throw std::invalid_argument(what + ": a quadratic coefficient is negative");
    t.c0.push_back(std::llround(p0 * scale));
    t.c1.push_back(std::llround(p1 * scale));
    t.c2.push_back(std::llround(p2 * scale));
    m0 = std::max(m0, t.c0.back()), m1 = std::max(m1, t.c1.back()), m2 = std::max(m2, t.c2.back());
    d3max = std::max(d3max, d3(a, a + h));
  }
  t.c0_w = bits_unsigned(m0);
  t.c1_w = bits_unsigned(m1);
  t.c2_w = bits_unsigned(m2);
  // Interpolation h^3 max|f'''| / 192 (scaled), three coefficient roundings of 1/2 each (u <= 1),
  // two product roundings of 1/2 each, and 1/16 for the long double fit's own error.
  t.bound = static_cast<double>(std::pow(h, 3) * d3max / 192 * scale) + 2.5 + 0.0625;
  return t;
}

}  // namespace brdf::arch
