// BasicHarness<Top>: the RtlUnit of one Verilated class (sim/harness.hpp). Included only by
// sim/models/unit_plugin.cpp, which the model cache compiles against each Verilated model (a
// configuration's unit, its lanes model, a mutant netlist). A top's lane count is read from its
// port types: brdf_unit's ports are scalars (one lane), brdf_lanes' are unpacked arrays (C arrays
// of Lanes elements).
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <random>
#include <stdexcept>
#include <type_traits>

#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "sim/harness.hpp"
#include "sim/util/clock.hpp"
#include "verilated.h"
#include "verilated_fst_c.h"

namespace brdf::sim {

template <class P>
struct PortLanes : std::integral_constant<int, 1> {};
template <class T, std::size_t N>
struct PortLanes<T[N]> : std::integral_constant<int, static_cast<int>(N)> {};

/// Lane k of a port: the port itself on a one-lane top.
template <class P>
auto& lane(P& port, int k) {
  if constexpr (PortLanes<P>::value == 1) {
    static_cast<void>(k);
    return port;
  } else {
    return port[k];
  }
}

/// Whether Top has out_ready_i (the lanes models tie it high inside: full rate only).
template <class Top, class = void>
struct HasOutReady : std::false_type {};
template <class Top>
struct HasOutReady<Top, std::void_t<decltype(std::declval<Top&>().out_ready_i)>> : std::true_type {
};

/// Whether Top was Verilated with FST tracing (the lanes models are not).
template <class Top, class = void>
struct HasFstTrace : std::false_type {};
template <class Top>
struct HasFstTrace<
    Top, std::void_t<decltype(std::declval<Top&>().trace(static_cast<VerilatedFstC*>(nullptr), 0))>>
    : std::true_type {};

template <class Top>
class BasicHarness final : public RtlUnit {
 public:
  /// cos_width: in_cos_i bits of Top (a knob of some architectures); codes are masked to it.
  /// setup: drives Top's other inputs once, before the reset (a mutant netlist's mutsel).
  explicit BasicHarness(int cos_width, const std::function<void(Top&)>& setup = nullptr);
  ~BasicHarness() override;
  BasicHarness(const BasicHarness&) = delete;
  BasicHarness& operator=(const BasicHarness&) = delete;

  void open_trace(const std::string& path, std::uint64_t period_ps) override;
  void close_trace() override;
  void reset(int cycles = 2) override;
  std::vector<Delivered> stream(const std::vector<Vector>& in, const StreamOpts& opts = {},
                                StreamStats* stats = nullptr) override;
  void run_full_rate(const Vector* in, std::uint64_t count, UnitResult* out) override;
  std::uint64_t cycles() const override { return cycles_; }
  int lanes() const override { return kLanes; }

 private:
  static constexpr int kLanes = PortLanes<std::remove_reference_t<decltype(Top::in_cos_i)>>::value;

  /// Clock low, valid and out_ready (every lane's), and lane 0's inputs.
  void drive(bool valid, const Vector& v, bool out_ready) {
    drive_control(valid, out_ready);
    drive_lane(0, v);
  }
  void drive_control(bool valid, bool out_ready);
  /// Lane k's inputs; the other lanes keep theirs.
  void drive_lane(int k, const Vector& v);
  void settle();
  void rising_edge();
  bool in_ready() const { return top_->in_ready_o != 0; }
  bool out_valid() const { return top_->out_valid_o != 0; }
  UnitResult out(int k = 0) const {
    return {static_cast<std::uint32_t>(lane(top_->out_spec_o, k)),
            static_cast<std::uint32_t>(lane(top_->out_flags_o, k))};
  }

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Top> top_;
  std::unique_ptr<VerilatedFstC> trace_;
  int cos_width_;
  std::uint64_t cycles_ = 0;
  std::uint64_t last_dump_ = ~std::uint64_t{0};  // time of the last trace sample
  std::uint64_t half_period_ps_ = util::period_ps(util::kDefaultClockMhz) / 2;
};

template <class Top>
BasicHarness<Top>::BasicHarness(int cos_width, const std::function<void(Top&)>& setup)
    : ctx_(std::make_unique<VerilatedContext>()), cos_width_(cos_width) {
  ctx_->traceEverOn(true);
  top_ = std::make_unique<Top>(ctx_.get(), "TOP");
  if (setup) setup(*top_);
  top_->clk_i = 0;
  top_->rst_ni = 1;
  top_->in_valid_i = 0;
  if constexpr (HasOutReady<Top>::value) top_->out_ready_i = 1;
  top_->eval();
  reset();
}

template <class Top>
BasicHarness<Top>::~BasicHarness() {
  close_trace();
  top_->final();
}

template <class Top>
void BasicHarness<Top>::open_trace(const std::string& path, std::uint64_t period_ps) {
  if constexpr (HasFstTrace<Top>::value) {
    close_trace();
    half_period_ps_ = period_ps / 2;
    trace_ = std::make_unique<VerilatedFstC>();
    top_->trace(trace_.get(), 99);
    trace_->open(path.c_str());
    if (!trace_->isOpen()) {
      trace_.reset();
      throw std::runtime_error("cannot open trace file '" + path + "'");
    }
  } else {
    static_cast<void>(period_ps);
    throw std::logic_error(
        "trace '" + path +
        "': the lanes model has no tracing (make_rtl_unit's Model::kSingle has)");
  }
}

template <class Top>
void BasicHarness<Top>::close_trace() {
  if (trace_) {
    trace_->close();
    trace_.reset();
  }
}

template <class Top>
void BasicHarness<Top>::reset(int cycles) {
  top_->rst_ni = 0;
  drive(false, {0, 1}, true);
  settle();
  for (int i = 0; i < cycles; ++i) rising_edge(), settle();
  top_->rst_ni = 1;
  settle();
}

template <class Top>
void BasicHarness<Top>::drive_lane(int k, const Vector& v) {
  auto& cos = lane(top_->in_cos_i, k);
  cos = static_cast<std::remove_reference_t<decltype(cos)>>(to_raw(v.cos_code, cos_width_));
  lane(top_->in_n_i, k) = static_cast<std::uint16_t>(v.n_code & (kNCodes - 1));
}

template <class Top>
void BasicHarness<Top>::drive_control(bool valid, bool out_ready) {
  top_->clk_i = 0;
  top_->in_valid_i = valid;
  if constexpr (HasOutReady<Top>::value) {
    top_->out_ready_i = out_ready;
  } else if (!out_ready) {
    throw std::logic_error("stream: the lanes model runs at full rate only (no out_ready_i)");
  }
}

template <class Top>
void BasicHarness<Top>::settle() {
  top_->eval();
  // reset() settles twice at one time point; a trace takes one sample per time point.
  if (trace_ && ctx_->time() != last_dump_) {
    trace_->dump(ctx_->time());
    last_dump_ = ctx_->time();
  }
}

template <class Top>
void BasicHarness<Top>::rising_edge() {
  ctx_->timeInc(half_period_ps_);
  top_->clk_i = 1;
  top_->eval();
  if (trace_) {
    trace_->dump(ctx_->time());
    last_dump_ = ctx_->time();
  }
  ctx_->timeInc(half_period_ps_);
  ++cycles_;
}

template <class Top>
std::vector<Delivered> BasicHarness<Top>::stream(const std::vector<Vector>& in,
                                                 const StreamOpts& opts, StreamStats* stats) {
  std::mt19937_64 rng(opts.seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::vector<Delivered> res;
  res.reserve(in.size());
  StreamStats st{};
  struct InFlight {
    std::size_t index;
    std::uint64_t accept_cycle;
  };
  std::deque<InFlight> in_flight;
  std::size_t next = 0;
  bool gap = coin(rng) < opts.gap;
  // A generous cycle budget: a unit that stops answering fails the run instead of hanging it.
  const double slow = (1.0 - std::min(opts.stall, 0.99)) * (1.0 - std::min(opts.gap, 0.99));
  const auto budget = static_cast<std::uint64_t>(1000 + 20.0 * (in.size() + 1) / slow);
  for (std::uint64_t cyc = 1; next < in.size() || !in_flight.empty(); ++cyc) {
    if (cyc > budget) throw std::runtime_error("stream: unit stopped producing results");
    if (opts.reset_at_cycle != 0 && cyc == opts.reset_at_cycle) {
      st.dropped_by_reset += in_flight.size();
      in_flight.clear();
      reset(1);
    }
    const bool valid = next < in.size() && !gap;
    const bool ready = coin(rng) >= opts.stall;
    drive(valid, valid ? in[next] : Vector{0, 1}, ready);
    settle();
    if (out_valid() && ready) {
      if (in_flight.empty()) throw std::runtime_error("stream: result with nothing in flight");
      if (st.delivered == 0) st.first_latency = cycles_ - in_flight.front().accept_cycle;
      res.push_back({in_flight.front().index, out()});
      in_flight.pop_front();
      ++st.delivered;
    } else if (out_valid()) {
      ++st.stall_cycles;
    }
    if (valid && in_ready()) {
      in_flight.push_back({next, cycles_});
      ++next;
      ++st.accepted;
      gap = coin(rng) < opts.gap;  // a source may pause only after a transfer
    } else if (!valid) {
      gap = coin(rng) < opts.gap;
    }
    rising_edge();
    ++st.cycles;
  }
  if (stats) *stats = st;
  return res;
}

// With out_ready_i high the unit never stalls, so every valid input is accepted: each cycle takes
// the next kLanes inputs (fewer at the end; the idle lanes repeat one and are not read) and, once
// the pipe is full, gives the results of the kLanes sent LatencyCycles before.
template <class Top>
void BasicHarness<Top>::run_full_rate(const Vector* in, std::uint64_t count, UnitResult* out) {
  std::uint64_t sent = 0, got = 0, idle = 0;
  while (got < count) {
    const auto n = static_cast<int>(std::min<std::uint64_t>(kLanes, count - sent));
    // Between the last input and the last result the input is held (in_valid_i low).
    const Vector* group = in + (n > 0 ? sent : count - 1);
    drive_control(n > 0, true);
    for (int k = 0; k < kLanes; ++k) drive_lane(k, group[k < n ? k : 0]);
    settle();
    sent += static_cast<std::uint64_t>(n);
    if (out_valid()) {
      const auto m = static_cast<int>(std::min<std::uint64_t>(kLanes, count - got));
      for (int k = 0; k < m; ++k) out[got + static_cast<std::uint64_t>(k)] = this->out(k);
      got += static_cast<std::uint64_t>(m);
      idle = 0;
    } else if (++idle > 1000) {  // a broken unit (a mutant) fails instead of hanging the run
      throw std::runtime_error("run_full_rate: unit stopped producing results");
    }
    rising_edge();
  }
}

}  // namespace brdf::sim
