// The transactions of the SystemC shading pipeline and the transaction-level interfaces between
// its monitors, the golden reference and the scoreboard.
//
// A Fragment carries its tag, its position in the source's stream (0, 1, 2, ...): the RTL unit
// has no tag port, so the scoreboard re-attaches the tag from the per-unit expectation queue and
// uses it to find lost and duplicated transactions and to put results back in input order.
#pragma once

#include <cstdint>
#include <ostream>
#include <systemc>

#include "model/golden.hpp"

namespace brdf::sc {

struct Fragment {
  std::uint64_t tag = 0;      ///< position in the source's stream
  std::int32_t cos_code = 0;  ///< Q1.14 code, -32768..32767
  std::uint32_t n_code = 1;   ///< 0..1023

  bool operator==(const Fragment& o) const {
    return tag == o.tag && cos_code == o.cos_code && n_code == o.n_code;
  }
};

// sc_fifo<T> prints its contents with operator<< (sc_fifo::print / dump).
inline std::ostream& operator<<(std::ostream& os, const Fragment& f) {
  return os << "#" << f.tag << " cos " << f.cos_code << " n " << f.n_code;
}

/// Input side: a unit accepted `f` (in_valid_i && in_ready_o) at the rising edge `cycle`.
struct AcceptIf : virtual sc_core::sc_interface {
  virtual void accepted(unsigned unit, const Fragment& f, std::uint64_t cycle) = 0;
};

/// Reference side: the result the unit must deliver for a fragment it accepted.
struct ExpectIf : virtual sc_core::sc_interface {
  virtual void expect(unsigned unit, const Fragment& f, const UnitResult& want,
                      std::uint64_t cycle) = 0;
};

/// Output side: a unit delivered `got` (out_valid_o && out_ready_i) at the rising edge `cycle`.
struct DeliverIf : virtual sc_core::sc_interface {
  virtual void delivered(unsigned unit, const UnitResult& got, std::uint64_t cycle) = 0;
};

/// Deliberate faults, to show that the scoreboard catches each kind (--inject-fault; a test of
/// the test bench, not of the RTL). Each hits unit 0's kFaultAt-th fragment once.
enum class Fault { None, Drop, Duplicate, Corrupt };
constexpr std::uint64_t kFaultAt = 100;

/// The cycle number of the current time: rising edges happen at k * period, k = 0, 1, ...
inline std::uint64_t cycle_of(const sc_core::sc_time& now, const sc_core::sc_time& period) {
  return static_cast<std::uint64_t>(now.value() / period.value());
}

}  // namespace brdf::sc
