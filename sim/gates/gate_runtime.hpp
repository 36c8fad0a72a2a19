// The fixed half of a gate-engine plug-in, included by the C++ that sim/gates/codegen.cpp
// generates for a netlist and compiled with it at run time (sim/gates/load_gate_unit.cpp). Not
// part of brdfsim's own build.
//
// A Word holds one bit of W independent copies of the unit (BRDF_GATE_BYTES x 8 lanes), so one
// call of the generated step() clocks W units, each at full rate. Inputs reach the lanes as bit
// planes: a block of consecutive cos codes at one n (the sweep's order) is made in the plane
// domain by a bit-sliced add of the lane index; anything else is transposed bit by bit. Results
// leave the planes through AVX-512BW byte masks when compiled for them, bit by bit otherwise.
#pragma once

#include <cstring>
#include <deque>
#include <stdexcept>
#include <vector>
#if defined(__AVX512BW__)
#include <immintrin.h>
#endif

#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "sim/gates/gate_unit.hpp"

#ifndef BRDF_GATE_BYTES
#define BRDF_GATE_BYTES 8
#endif

namespace brdf::sim::gates {

typedef std::uint64_t W __attribute__((vector_size(BRDF_GATE_BYTES)));
constexpr int kElems = BRDF_GATE_BYTES / 8;
constexpr int kLanes = BRDF_GATE_BYTES * 8;

inline W popcount(W x) {
  W r;
  for (int e = 0; e < kElems; ++e) r[e] = static_cast<std::uint64_t>(__builtin_popcountll(x[e]));
  return r;
}

/// -1: every lane low; 1: every lane high; 0: mixed.
inline int uniform(const W& x) {
  bool all0 = true, all1 = true;
  for (int e = 0; e < kElems; ++e) {
    all0 = all0 && x[e] == 0;
    all1 = all1 && x[e] == ~std::uint64_t{0};
  }
  return all1 ? 1 : all0 ? -1 : 0;
}

/// What the generated half gives the runtime.
struct Design {
  int cos_width = 16;
  const char* reset_state = "";              ///< per flop '0' or '1'
  void (*step)(W*, const W*, W*) = nullptr;  ///< null in a counting plug-in
  void (*step_count)(W*, const W*, W*, W*) = nullptr;
  std::size_t counted = 0;  ///< cell outputs step_count writes
};

class GateUnitImpl final : public GateUnit {
 public:
  static constexpr int kOutBits = kOut.width + kFlagWidth;  // then out_valid_o, in_ready_o

  explicit GateUnitImpl(const Design& d)
      : d_(d),
        q_(std::strlen(d.reset_state)),
        in_(static_cast<std::size_t>(d.cos_width + kNWidth)),
        out_(kOutBits + 2) {
    reset(1);
  }
  void open_trace(const std::string& path, std::uint64_t) override {
    throw std::logic_error("trace '" + path +
                           "': the gate engine has no waveforms (use the Verilator engine)");
  }
  void close_trace() override {}
  void reset(int) override {
    in_flight_.clear();
    for (std::size_t i = 0; i < q_.size(); ++i) q_[i] = d_.reset_state[i] == '1' ? ~W{} : W{};
  }
  std::vector<Delivered> stream(const std::vector<Vector>& in, const StreamOpts& opts,
                                StreamStats* stats) override {
    if (opts.gap != 0 || opts.stall != 0 || opts.reset_at_cycle != 0) {
      throw std::logic_error(
          "the gate engine runs at full rate only: no gaps, back-pressure or reset pulses");
    }
    std::vector<UnitResult> r(in.size());
    const std::uint64_t before = cycles_;
    run_full_rate(in.data(), in.size(), r.data());
    std::vector<Delivered> d;
    for (std::size_t i = 0; i < r.size(); ++i) d.push_back({i, r[i]});
    if (stats != nullptr) {
      *stats = {};
      stats->cycles = cycles_ - before;
      stats->accepted = stats->delivered = in.size();
      stats->lanes = kLanes;
    }
    return d;
  }
  void run_full_rate(const Vector* in, std::uint64_t count, UnitResult* out) override;
  std::uint64_t count_toggles(const Vector* in, std::uint64_t count,
                              std::uint64_t* toggles) override;
  std::uint64_t cycles() const override { return cycles_; }
  int lanes() const override { return kLanes; }

 private:
  void pack(const Vector* in, std::uint64_t n);
  void pack_any(const Vector* in, std::uint64_t n);
  void unpack(UnitResult* dst, std::uint64_t m) const;
  /// One clock; whether results came out. Throws when the netlist breaks the full-rate handshake.
  bool clock(W* vals);

  Design d_;
  std::vector<W> q_, in_, out_, scratch_;
  std::deque<std::pair<std::uint64_t, std::uint64_t>> in_flight_;  // first index, lanes read
  std::uint64_t cycles_ = 0;
};

// Lane j gets in[j] (j < n; the other lanes are idle, their results unread).
inline void GateUnitImpl::pack(const Vector* in, std::uint64_t n) {
  bool run = true;
  for (std::uint64_t j = 1; j < n; ++j) {
    run = run && in[j].n_code == in[0].n_code &&
          in[j].cos_code == in[0].cos_code + static_cast<std::int32_t>(j);
  }
  if (!run) return pack_any(in, n);
  // cos = base + lane, bit-sliced: lane bit b is a constant plane, base bit b all or nothing.
  static const std::uint64_t kLaneBit[6] = {0xaaaaaaaaaaaaaaaaull, 0xccccccccccccccccull,
                                            0xf0f0f0f0f0f0f0f0ull, 0xff00ff00ff00ff00ull,
                                            0xffff0000ffff0000ull, 0xffffffff00000000ull};
  const std::uint64_t base = to_raw(in[0].cos_code, d_.cos_width);
  W carry{};
  for (int b = 0; b < d_.cos_width; ++b) {
    W lane{};
    for (int e = 0; e < kElems; ++e)
      lane[e] = b < 6 ? kLaneBit[b] : ((e >> (b - 6)) & 1) ? ~0ull : 0ull;
    if ((1 << b) >= kLanes) lane = W{};
    const W y = ((base >> b) & 1) ? ~W{} : W{};
    in_[static_cast<std::size_t>(b)] = lane ^ y ^ carry;
    carry = (lane & y) | (carry & (lane ^ y));
  }
  for (int b = 0; b < kNWidth; ++b)
    in_[static_cast<std::size_t>(d_.cos_width + b)] = ((in[0].n_code >> b) & 1) ? ~W{} : W{};
}

inline void GateUnitImpl::pack_any(const Vector* in, std::uint64_t n) {
  const int bits = d_.cos_width + kNWidth;
  for (int b = 0; b < bits; ++b) in_[static_cast<std::size_t>(b)] = W{};
  for (std::uint64_t j = 0; j < n; ++j) {
    const std::uint64_t raw = to_raw(in[j].cos_code, d_.cos_width) |
                              std::uint64_t{in[j].n_code & (kNCodes - 1)} << d_.cos_width;
    const int e = static_cast<int>(j >> 6);
    for (int b = 0; b < bits; ++b)
      in_[static_cast<std::size_t>(b)][e] |= ((raw >> b) & 1) << (j & 63);
  }
}

inline void GateUnitImpl::unpack(UnitResult* dst, std::uint64_t m) const {
  for (int e = 0; e < kElems && static_cast<std::uint64_t>(e) * 64 < m; ++e) {
    const std::uint64_t me = std::min<std::uint64_t>(64, m - static_cast<std::uint64_t>(e) * 64);
    UnitResult* o = dst + e * 64;
#if defined(__AVX512BW__)
    // Byte k of group g holds bits 8g..8g+7 of lane k: one masked add per plane.
    __m512i g[3] = {_mm512_setzero_si512(), _mm512_setzero_si512(), _mm512_setzero_si512()};
    for (int p = 0; p < kOutBits; ++p) {
      const int gi = p < kOut.width ? p / 8 : 2, bit = p < kOut.width ? p % 8 : p - kOut.width;
      g[gi] = _mm512_mask_add_epi8(g[gi], out_[static_cast<std::size_t>(p)][e], g[gi],
                                   _mm512_set1_epi8(static_cast<char>(1 << bit)));
    }
    alignas(64) std::uint8_t b[3][64];
    for (int k = 0; k < 3; ++k) _mm512_store_si512(b[k], g[k]);
    for (std::uint64_t j = 0; j < me; ++j)
      o[j] = {std::uint32_t{b[0][j]} | std::uint32_t{b[1][j]} << 8, b[2][j]};
#else
    for (std::uint64_t j = 0; j < me; ++j) {
      std::uint32_t spec = 0, flags = 0;
      for (int p = 0; p < kOut.width; ++p)
        spec |= static_cast<std::uint32_t>((out_[static_cast<std::size_t>(p)][e] >> j) & 1) << p;
      for (int p = 0; p < kFlagWidth; ++p)
        flags |=
            static_cast<std::uint32_t>((out_[static_cast<std::size_t>(kOut.width + p)][e] >> j) & 1)
            << p;
      o[j] = {spec, flags};
    }
#endif
  }
}

inline bool GateUnitImpl::clock(W* vals) {
  if (d_.step == nullptr && vals == nullptr) {  // a counting plug-in run as a plain one
    scratch_.resize(d_.counted);
    vals = scratch_.data();
  }
  if (vals != nullptr)
    d_.step_count(q_.data(), in_.data(), out_.data(), vals);
  else
    d_.step(q_.data(), in_.data(), out_.data());
  ++cycles_;
  if (uniform(out_[kOutBits + 1]) != 1)
    throw std::runtime_error("gate unit: in_ready_o low at full rate");
  const int valid = uniform(out_[kOutBits]);
  if (valid == 0) throw std::runtime_error("gate unit: out_valid_o differs between lanes");
  return valid == 1;
}

// Every cycle accepts one group (idle lanes included, and groups of held inputs while the last
// results drain); a result leaves for the oldest group in flight. The held groups still in
// flight at the end come out, unread, at the start of the next call.
inline void GateUnitImpl::run_full_rate(const Vector* in, std::uint64_t count, UnitResult* out) {
  for (auto& g : in_flight_) g.second = 0;  // an earlier call's: unread
  std::uint64_t sent = 0, got = 0, idle = 0;
  while (got < count) {
    const std::uint64_t n = std::min<std::uint64_t>(kLanes, count - sent);
    if (n > 0) pack(in + sent, n);
    in_flight_.emplace_back(sent, n);
    sent += n;
    if (clock(nullptr)) {
      const auto [first, m] = in_flight_.front();
      in_flight_.pop_front();
      unpack(out + first, m);
      got += m;
      idle = 0;
    } else if (++idle > 1000) {
      throw std::runtime_error("gate unit: no results after 1000 clocks");
    }
  }
}

inline std::uint64_t GateUnitImpl::count_toggles(const Vector* in, std::uint64_t count,
                                                 std::uint64_t* toggles) {
  if (d_.step_count == nullptr)
    throw std::logic_error("this gate plug-in was generated without toggle counting");
  if (count == 0) return 0;
  reset(1);
  const std::uint64_t len = (count + kLanes - 1) / kLanes;
  std::vector<Vector> lanes(kLanes);
  auto fill = [&](std::uint64_t t) {
    for (std::uint64_t j = 0; j < static_cast<std::uint64_t>(kLanes); ++j) {
      lanes[j] = in[std::min(count - 1, j * len + std::min(t, len - 1))];
    }
    pack_any(lanes.data(), kLanes);
  };
  std::vector<W> prev(d_.counted), vals(d_.counted), acc(d_.counted);
  fill(0);
  clock(prev.data());  // from the reset state: not counted
  std::uint64_t t = 1, latency = 0, clocks = 0;
  for (; t < len || latency == 0 || t < len + latency; ++t, ++clocks) {
    fill(t);
    const bool valid = clock(vals.data());
    for (std::size_t k = 0; k < d_.counted; ++k) acc[k] += popcount(vals[k] ^ prev[k]);
    prev.swap(vals);
    if (valid && latency == 0) latency = t;
    if (t > len + 1000) throw std::runtime_error("gate unit: no results after 1000 clocks");
  }
  for (std::size_t k = 0; k < d_.counted; ++k) {
    for (int e = 0; e < kElems; ++e) toggles[k] += acc[k][e];
  }
  return clocks * kLanes;
}

}  // namespace brdf::sim::gates
