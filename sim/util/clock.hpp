// The unit's clock as the simulators and the waveforms see it: a period of whole, even
// picoseconds (the Verilated models' timeprecision is 1 ps, and an sc_clock or a trace needs its
// two half periods representable), from a frequency in MHz given by the user.
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "sim/util/error.hpp"

namespace brdf::util {

/// The default clock of every simulator and trace: 100 MHz, 10 ns.
constexpr double kDefaultClockMhz = 100.0;

/// Period in ps of `clock_mhz`, rounded to an even number of ps. Throws InputError naming the
/// value (as `option`) when the period would be shorter than 2 ps or the value is not positive.
inline std::uint64_t period_ps(double clock_mhz, const std::string& option = "--clock-mhz") {
  const double half_ps = clock_mhz > 0 ? std::round(0.5e6 / clock_mhz) : 0.0;
  if (!(half_ps >= 1.0) || half_ps > 1e15) {
    std::ostringstream v;
    v << clock_mhz;
    throw InputError("bad " + option + " value " + v.str() +
                     ": the period must be at least 2 ps and at most 2000 s");
  }
  return static_cast<std::uint64_t>(2 * half_ps);
}

}  // namespace brdf::util
