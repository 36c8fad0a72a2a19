// UnitTarget: the unit as a TLM-2.0 target (IEEE 1666 base protocol, blocking transport) behind
// a tlm_utils::simple_target_socket, with the register and stream map of tlm_map.hpp. One
// socket, two fidelities of the same architecture (a name of brdf::arch::all()):
//
// - loosely timed: the golden model (Config::eval) computes a block; the target adds the block's
//   time, block_cycles() clocks at the configured period, to the transport's delay argument and
//   returns at once (temporal decoupling: the initiator decides when to synchronise).
// - cycle-accurate: the architecture's Verilated RTL, clocked cycle by cycle by the one C++
//   harness (sim::RtlUnit, full rate, the sink always ready), computes the block; the target waits
//   the cycles the RTL took (so it must be called from an SC_THREAD) and leaves the delay alone.
//
// A malformed payload gets a TLM error response and changes nothing: an unmapped or misaligned
// address, a write to a read-only or a read of a write-only location, TLM_IGNORE_COMMAND, a
// byte-enable array, a streaming width below the length, a length that is not a whole number of
// fragments or results, and codes outside the architecture's ranges. No DMI, no debug transport.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>
#include <vector>

#include "model/arch.hpp"
#include "sim/vector.hpp"

namespace brdf::sc {

enum class Fidelity { LooselyTimed, CycleAccurate };

/// "lt" or "ca".
const char* fidelity_name(Fidelity f);

/// Computes a block behind the socket: the results of `in`, in input order, and the clock cycles
/// the unit takes for them.
class BlockEngine {
 public:
  virtual ~BlockEngine() = default;
  virtual std::uint64_t run(const std::vector<sim::Vector>& in, std::vector<UnitResult>* out) = 0;
};

/// The engine of fidelity `f` for architecture `a`. Throws std::logic_error for the
/// cycle-accurate fidelity of an architecture this build has no Verilated model of.
std::unique_ptr<BlockEngine> make_block_engine(Fidelity f, const arch::Config& a);

/// Cycles of `count` fragments (count >= 1) streamed into an idle unit with the sink always
/// ready, by the architecture's registry entry: the first is accepted in cycle 1, one more every
/// initiation interval, and the last result leaves latency cycles after the last accept.
std::uint64_t block_cycles(const arch::Config& a, std::uint64_t count);

class UnitTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<UnitTarget> socket{"socket"};

  UnitTarget(const sc_core::sc_module_name& name, const arch::Config& arch, Fidelity fidelity,
             const sc_core::sc_time& period);

  Fidelity fidelity() const { return fidelity_; }
  const arch::Config& arch() const { return arch_; }
  std::uint64_t blocks() const { return blocks_; }
  std::uint64_t fragments() const { return fragments_; }
  /// Clock cycles of every block so far.
  std::uint64_t cycles() const { return cycles_; }

 private:
  void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
  tlm::tlm_response_status access(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
  tlm::tlm_response_status read_register(tlm::tlm_generic_payload& p) const;
  tlm::tlm_response_status write_block(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);
  tlm::tlm_response_status read_results(tlm::tlm_generic_payload& p) const;

  const arch::Config& arch_;
  Fidelity fidelity_;
  sc_core::sc_time period_;
  std::unique_ptr<BlockEngine> engine_;
  std::vector<sim::Vector> block_;
  std::vector<UnitResult> results_;
  std::uint64_t blocks_ = 0, fragments_ = 0, cycles_ = 0;
};

}  // namespace brdf::sc
