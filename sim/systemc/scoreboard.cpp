#include "sim/systemc/scoreboard.hpp"

#include <cstdio>
#include <iostream>

#include "model/formats.hpp"

namespace brdf::sc {

namespace {
constexpr std::uint64_t kMaxPrinted = 10;  // mismatch and delivery errors printed in full

std::string describe(const UnitResult& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "spec %.9f (0x%04x) flags 0x%x", double(r.spec) / double(kOutOne),
                r.spec, r.flags);
  return buf;
}
}  // namespace

Scoreboard::Scoreboard(const sc_core::sc_module_name& name, unsigned units, std::uint64_t total,
                       bool keep_results)
    : sc_module(name),
      total_(total),
      keep_(keep_results),
      queues_(units),
      last_tag_(units, 0),
      per_unit_delivered_(units, 0),
      seen_(total, false) {
  expect_in.bind(*this);
  deliver_in.bind(*this);
  if (keep_) {
    inputs_.resize(total);
    results_.resize(total);
  }
}

void Scoreboard::expect(unsigned unit, const Fragment& f, const UnitResult& want,
                        std::uint64_t cycle) {
  if (last_tag_[unit] != 0 && f.tag + 1 <= last_tag_[unit]) {
    if (out_of_order_++ < kMaxPrinted) {
      std::cerr << "scoreboard: unit " << unit << " accepted #" << f.tag << " after #"
                << last_tag_[unit] - 1 << " (out of stream order)\n";
    }
  }
  last_tag_[unit] = f.tag + 1;
  queues_[unit].push_back({f, want, cycle});
  ++expected_;
  ++outstanding_;
}

void Scoreboard::delivered(unsigned unit, const UnitResult& got, std::uint64_t cycle) {
  ++delivered_;
  last_delivery_cycle_ = cycle;
  auto& q = queues_[unit];
  if (q.empty()) {
    // An output with nothing in flight: the unit made up or repeated a transaction.
    if (duplicated_++ < kMaxPrinted) {
      std::cerr << "scoreboard: unit " << unit << " cycle " << cycle << ": output " << describe(got)
                << " with nothing in flight (duplicated)\n";
    }
    return;
  }
  const Expected e = q.front();
  q.pop_front();
  --outstanding_;
  const std::uint64_t lat = cycle - e.accept_cycle;
  min_latency_ = std::min(min_latency_, lat);
  max_latency_ = std::max(max_latency_, lat);
  latency_sum_ += lat;
  ++per_unit_delivered_[unit];
  if (e.frag.tag >= total_ || seen_[e.frag.tag]) {
    if (duplicated_++ < kMaxPrinted) {
      std::cerr << "scoreboard: tag #" << e.frag.tag << " delivered twice\n";
    }
    return;
  }
  seen_[e.frag.tag] = true;
  ++unique_delivered_;
  if (got != e.want) report_mismatch(unit, e, got, cycle);
  if (keep_) {
    inputs_[e.frag.tag] = {e.frag.cos_code, e.frag.n_code};
    results_[e.frag.tag] = got;
  }
}

void Scoreboard::report_mismatch(unsigned unit, const Expected& e, const UnitResult& got,
                                 std::uint64_t cycle) {
  if (mismatches_++ >= kMaxPrinted) return;
  std::cerr << "scoreboard: MISMATCH unit " << unit << " cycle " << cycle << " #" << e.frag.tag
            << " cos " << e.frag.cos_code << " n " << e.frag.n_code << ": rtl " << describe(got)
            << ", golden " << describe(e.want) << "\n";
}

void Scoreboard::finish() {
  lost_ = total_ - unique_delivered_;
  if (lost_ != 0) {
    std::uint64_t printed = 0;
    for (std::uint64_t t = 0; t < total_ && printed < kMaxPrinted; ++t) {
      if (!seen_[t]) {
        std::cerr << "scoreboard: #" << t << " never delivered (lost)\n";
        ++printed;
      }
    }
  }
}

}  // namespace brdf::sc
