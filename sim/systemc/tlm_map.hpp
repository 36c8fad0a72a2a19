// The TLM-2.0 register and stream map of the unit (docs/systemc.md, "TLM-2.0 target"): what an
// initiator writes and reads through the target's socket, and the one encoding of a fragment and
// of a result in the payload's bytes, shared by the target and the example initiator.
//
//   0x00000  ID         RO  4 bytes  kIdValue ("BRDF")
//   0x00004  LATENCY    RO  4 bytes  accept-to-result cycles of the configured architecture
//   0x00008  II         RO  4 bytes  initiation interval, cycles
//   0x0000C  MAX_BLOCK  RO  4 bytes  fragments a block may hold (kMaxBlock)
//   0x00010  COUNT      RO  4 bytes  results of the last block, readable from RESULTS
//   0x10000  FRAGMENTS  WO  window   a write of 8*K bytes at its start is a block of K fragments
//   0x20000  RESULTS    RO  window   a read of 8*K bytes at its start, K <= COUNT, gives the
//                                    last block's first K results, in input order
//
// Every word is 32 bits, little endian, whatever the host. A fragment is two words: the cos code
// (two's complement, sign-extended: the architecture's Q1.(cos_width - 2)) and the n code
// (0..1023). A result is two words: spec (Q1.15 code) and flags (bit 0 n clamped, bit 1 cos
// saturated), as brdf_unit's ports.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/shell.hpp"
#include "sim/vector.hpp"

namespace brdf::tlm_map {

constexpr std::uint64_t kId = 0x00000, kLatency = 0x00004, kIi = 0x00008, kMaxBlockReg = 0x0000c,
                        kCount = 0x00010;
constexpr std::uint64_t kRegBytes = 4;
constexpr std::uint64_t kRegEnd = 0x00014;  ///< first address after the registers
constexpr std::uint64_t kFragments = 0x10000;
constexpr std::uint64_t kResults = 0x20000;
constexpr std::uint32_t kIdValue = 0x42524446;  // "BRDF"
constexpr std::uint32_t kMaxBlock = 4096;
constexpr std::uint64_t kFragmentBytes = 8, kResultBytes = 8;
constexpr std::uint64_t kWindowBytes = kMaxBlock * kFragmentBytes;  // both windows' size

inline void put_word(unsigned char* p, std::uint32_t w) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(w >> (8 * i));
}
inline std::uint32_t get_word(const unsigned char* p) {
  std::uint32_t w = 0;
  for (int i = 0; i < 4; ++i) w |= std::uint32_t{p[i]} << (8 * i);
  return w;
}

inline void put_fragment(unsigned char* p, const sim::Vector& v) {
  put_word(p, static_cast<std::uint32_t>(v.cos_code));
  put_word(p + 4, v.n_code);
}
inline sim::Vector get_fragment(const unsigned char* p) {
  return {static_cast<std::int32_t>(get_word(p)), get_word(p + 4)};
}
inline void put_result(unsigned char* p, const UnitResult& r) {
  put_word(p, r.spec);
  put_word(p + 4, r.flags);
}
inline UnitResult get_result(const unsigned char* p) { return {get_word(p), get_word(p + 4)}; }

}  // namespace brdf::tlm_map
