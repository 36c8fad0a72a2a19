// ShaderCore: the example TLM-2.0 initiator, a shader core that streams a fragment list (a
// scene's `brdfsim scene --dump-fragments` file) to a UnitTarget in blocks: it reads the ID and
// MAX_BLOCK registers once, then for each block writes the fragments to the FRAGMENTS window and
// reads the results back from RESULTS (tlm_map.hpp). It synchronises after every transaction
// (waits out the delay a loosely timed target annotated), so sc_time_stamp() at the end is the
// stream's time at the unit's clock. An error response stops the stream and is reported.
#pragma once

#include <cstdint>
#include <string>
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <vector>

#include "model/shell.hpp"
#include "sim/vector.hpp"

namespace brdf::sc {

/// Sets `p` up for a plain access of the base protocol: `len` bytes at `addr`, no byte enables,
/// the streaming width the length, the response TLM_INCOMPLETE_RESPONSE.
void set_payload(tlm::tlm_generic_payload& p, tlm::tlm_command cmd, std::uint64_t addr,
                 unsigned char* data, unsigned len);

/// One blocking transport of such a payload through `socket`; the delay is waited out before
/// returning. Returns the response status.
tlm::tlm_response_status transport(tlm::tlm_initiator_socket<>& socket, tlm::tlm_command cmd,
                                   std::uint64_t addr, unsigned char* data, unsigned len);

class ShaderCore : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<ShaderCore> socket{"socket"};

  SC_HAS_PROCESS(ShaderCore);
  /// `fragments` must outlive the simulation; `block` fragments per transaction at most (the
  /// target's MAX_BLOCK caps it).
  ShaderCore(const sc_core::sc_module_name& name, const std::vector<sim::Vector>& fragments,
             unsigned block);

  bool done() const { return done_; }
  /// Empty when every block went through; otherwise what failed.
  const std::string& error() const { return error_; }
  /// Results in input order (as far as the stream got).
  const std::vector<UnitResult>& results() const { return results_; }
  std::uint64_t blocks() const { return blocks_; }

 private:
  void run();
  bool check(tlm::tlm_response_status s, const std::string& what);

  const std::vector<sim::Vector>& fragments_;
  unsigned block_;
  std::vector<UnitResult> results_;
  std::uint64_t blocks_ = 0;
  bool done_ = false;
  std::string error_;
};

}  // namespace brdf::sc
