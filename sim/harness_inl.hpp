// BasicHarness::stream_fast: in a header so the sweep's source and sink lambdas inline.
#pragma once

#include "Vbrdf_unit.h"
#include "sim/harness.hpp"

namespace brdf::sim {

template <class Top>
template <typename Source, typename Sink>
void BasicHarness<Top>::stream_fast(std::uint64_t count, Source&& source, Sink&& sink) {
  std::uint64_t sent = 0, got = 0;
  Vector v{0, 1};
  while (got < count) {
    const bool valid = sent < count;
    if (valid) v = source(sent);
    drive(valid, v, true);
    settle();
    // With out_ready_i high the unit never stalls, so every valid input is accepted.
    if (valid) ++sent;
    if (out_valid()) sink(got++, out());
    rising_edge();
  }
}

}  // namespace brdf::sim
