#include "sim/systemc/shader_core.hpp"

#include <algorithm>

#include "sim/systemc/tlm_map.hpp"

namespace brdf::sc {

namespace map = tlm_map;

void set_payload(tlm::tlm_generic_payload& p, tlm::tlm_command cmd, std::uint64_t addr,
                 unsigned char* data, unsigned len) {
  p.set_command(cmd);
  p.set_address(addr);
  p.set_data_ptr(data);
  p.set_data_length(len);
  p.set_streaming_width(len);
  p.set_byte_enable_ptr(nullptr);
  p.set_byte_enable_length(0);
  p.set_dmi_allowed(false);
  p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
}

tlm::tlm_response_status transport(tlm::tlm_initiator_socket<>& socket, tlm::tlm_command cmd,
                                   std::uint64_t addr, unsigned char* data, unsigned len) {
  tlm::tlm_generic_payload p;
  set_payload(p, cmd, addr, data, len);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  socket->b_transport(p, delay);
  sc_core::wait(delay);  // a loosely timed target's annotation: synchronise at once
  return p.get_response_status();
}

ShaderCore::ShaderCore(const sc_core::sc_module_name& name,
                       const std::vector<sim::Vector>& fragments, unsigned block)
    : sc_module(name), fragments_(fragments), block_(block) {
  SC_THREAD(run);
}

bool ShaderCore::check(tlm::tlm_response_status s, const std::string& what) {
  if (s == tlm::TLM_OK_RESPONSE) return true;
  tlm::tlm_generic_payload p;
  p.set_response_status(s);
  error_ = what + ": " + p.get_response_string();
  return false;
}

void ShaderCore::run() {
  unsigned char word[4];
  if (!check(transport(socket, tlm::TLM_READ_COMMAND, map::kId, word, 4), "read ID")) return;
  if (map::get_word(word) != map::kIdValue) {
    error_ = "read ID: not a brdf unit";
    return;
  }
  if (!check(transport(socket, tlm::TLM_READ_COMMAND, map::kMaxBlockReg, word, 4),
             "read MAX_BLOCK")) {
    return;
  }
  const std::size_t block = std::min<std::size_t>(block_, map::get_word(word));
  // The results come back in the buffer the fragments went out in.
  static_assert(map::kResultBytes == map::kFragmentBytes, "one buffer for both windows");
  std::vector<unsigned char> buf(block * map::kFragmentBytes);
  results_.reserve(fragments_.size());
  for (std::size_t first = 0; first < fragments_.size(); first += block) {
    const std::size_t count = std::min(block, fragments_.size() - first);
    for (std::size_t k = 0; k < count; ++k) {
      map::put_fragment(&buf[k * map::kFragmentBytes], fragments_[first + k]);
    }
    const auto len = static_cast<unsigned>(count * map::kFragmentBytes);
    const std::string at = "block " + std::to_string(blocks_);
    if (!check(transport(socket, tlm::TLM_WRITE_COMMAND, map::kFragments, buf.data(), len),
               at + ": write FRAGMENTS") ||
        !check(transport(socket, tlm::TLM_READ_COMMAND, map::kResults, buf.data(), len),
               at + ": read RESULTS")) {
      return;
    }
    for (std::size_t k = 0; k < count; ++k) {
      results_.push_back(map::get_result(&buf[k * map::kResultBytes]));
    }
    ++blocks_;
  }
  done_ = true;
}

}  // namespace brdf::sc
