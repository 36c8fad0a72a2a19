// Scoreboard: expected results pushed at accept time (by the golden reference), compared on
// every output transfer, per unit and in order.
//
// Each unit is in order, so its expectations form a queue: an output transfer pops the oldest
// one and compares spec and flags. The popped expectation carries the fragment's tag, which
//   - finds duplicated transactions (a tag delivered twice, or an output with nothing expected),
//   - finds lost ones (a tag the source sent that never came back),
//   - checks the per-unit order (tags strictly increase per unit: the dispatcher keeps order),
//   - and puts results back in stream order (the reorder buffer in front of the framebuffer).
// A mismatch prints both values as real and as raw hex.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <systemc>
#include <vector>

#include "model/golden.hpp"
#include "sim/vector.hpp"
#include "sim/systemc/transaction.hpp"

namespace brdf::sc {

class Scoreboard : public sc_core::sc_module, public ExpectIf, public DeliverIf {
 public:
  sc_core::sc_export<ExpectIf> expect_in{"expect_in"};
  sc_core::sc_export<DeliverIf> deliver_in{"deliver_in"};

  /// `total`: transactions the source will send; `keep_results`: store them in stream order.
  Scoreboard(const sc_core::sc_module_name& name, unsigned units, std::uint64_t total,
             bool keep_results);

  void expect(unsigned unit, const Fragment& f, const UnitResult& want,
              std::uint64_t cycle) override;
  void delivered(unsigned unit, const UnitResult& got, std::uint64_t cycle) override;

  /// Counts transactions never delivered; call once the run has ended.
  void finish();

  bool all_delivered() const { return unique_delivered_ == total_; }
  std::uint64_t progress() const { return expected_ + delivered_; }
  /// Accepted transactions whose result has not come out yet.
  std::uint64_t outstanding() const { return outstanding_; }

  std::uint64_t total() const { return total_; }
  std::uint64_t expected() const { return expected_; }
  std::uint64_t delivered() const { return delivered_; }
  std::uint64_t mismatches() const { return mismatches_; }
  std::uint64_t lost() const { return lost_; }
  std::uint64_t duplicated() const { return duplicated_; }
  std::uint64_t out_of_order() const { return out_of_order_; }
  std::uint64_t last_delivery_cycle() const { return last_delivery_cycle_; }
  std::uint64_t min_latency() const { return delivered_ ? min_latency_ : 0; }
  std::uint64_t max_latency() const { return max_latency_; }
  double mean_latency() const { return delivered_ ? double(latency_sum_) / delivered_ : 0.0; }
  const std::vector<std::uint64_t>& delivered_per_unit() const { return per_unit_delivered_; }
  /// Stream-order inputs and results (keep_results only; valid where delivered).
  const std::vector<sim::Vector>& inputs() const { return inputs_; }
  const std::vector<UnitResult>& results() const { return results_; }

 private:
  struct Expected {
    Fragment frag;
    UnitResult want;
    std::uint64_t accept_cycle;
  };
  void report_mismatch(unsigned unit, const Expected& e, const UnitResult& got,
                       std::uint64_t cycle);

  std::uint64_t total_;
  bool keep_;
  std::vector<std::deque<Expected>> queues_;
  std::vector<std::uint64_t> last_tag_;  // per unit, +1 (0: none yet)
  std::vector<std::uint64_t> per_unit_delivered_;
  std::vector<bool> seen_;
  std::vector<sim::Vector> inputs_;
  std::vector<UnitResult> results_;
  std::uint64_t expected_ = 0, delivered_ = 0, unique_delivered_ = 0, outstanding_ = 0;
  std::uint64_t mismatches_ = 0, lost_ = 0, duplicated_ = 0, out_of_order_ = 0;
  std::uint64_t last_delivery_cycle_ = 0;
  std::uint64_t min_latency_ = ~std::uint64_t{0}, max_latency_ = 0, latency_sum_ = 0;
};

}  // namespace brdf::sc
