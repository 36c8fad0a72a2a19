#include "sim/systemc/tlm_target.hpp"

#include <stdexcept>

#include "model/formats.hpp"
#include "sim/harness.hpp"
#include "sim/systemc/tlm_map.hpp"

namespace brdf::sc {
namespace {

using tlm::tlm_response_status;
namespace map = tlm_map;

// Loosely timed: the golden model, the time from the registry.
class GoldenEngine final : public BlockEngine {
 public:
  explicit GoldenEngine(const arch::Config& a) : a_(a) {}
  std::uint64_t run(const std::vector<sim::Vector>& in, std::vector<UnitResult>* out) override {
    out->resize(in.size());
    for (std::size_t k = 0; k < in.size(); ++k) (*out)[k] = a_.eval(in[k].cos_code, in[k].n_code);
    return block_cycles(a_, in.size());
  }

 private:
  const arch::Config& a_;
};

// Cycle-accurate: the Verilated RTL through the one harness; the time is what the RTL took. The
// unit is made at the first block, so elaborating a target builds no model.
class RtlEngine final : public BlockEngine {
 public:
  explicit RtlEngine(const arch::Config& a) : a_(a) {}
  std::uint64_t run(const std::vector<sim::Vector>& in, std::vector<UnitResult>* out) override {
    if (!unit_) unit_ = sim::make_rtl_unit(a_);
    sim::StreamStats st;
    *out = sim::run_in_order(*unit_, in, &st);
    return st.cycles;
  }

 private:
  const arch::Config& a_;
  std::unique_ptr<sim::RtlUnit> unit_;
};

bool in_window(std::uint64_t addr, std::uint64_t base) {
  return addr >= base && addr < base + map::kWindowBytes;
}

}  // namespace

const char* fidelity_name(Fidelity f) { return f == Fidelity::LooselyTimed ? "lt" : "ca"; }

std::unique_ptr<BlockEngine> make_block_engine(Fidelity f, const arch::Config& a) {
  if (f == Fidelity::LooselyTimed) return std::make_unique<GoldenEngine>(a);
  return std::make_unique<RtlEngine>(a);
}

std::uint64_t block_cycles(const arch::Config& a, std::uint64_t count) {
  const auto ii = static_cast<std::uint64_t>(a.initiation_interval);
  return 1 + (count - 1) * ii + static_cast<std::uint64_t>(a.latency_cycles);
}

UnitTarget::UnitTarget(const sc_core::sc_module_name& name, const arch::Config& arch,
                       Fidelity fidelity, const sc_core::sc_time& period)
    : sc_module(name), arch_(arch), fidelity_(fidelity), period_(period) {
  engine_ = make_block_engine(fidelity, arch_);
  socket.register_b_transport(this, &UnitTarget::b_transport);
}

void UnitTarget::b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  p.set_dmi_allowed(false);
  p.set_response_status(access(p, delay));
}

// The base protocol's order of checks: address, command, byte enables, burst (length, streaming).
tlm_response_status UnitTarget::access(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  const std::uint64_t addr = p.get_address();
  const bool reg = addr < map::kRegEnd;
  const bool frags = in_window(addr, map::kFragments);
  const bool res = in_window(addr, map::kResults);
  if (!reg && !frags && !res) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  if (reg && addr % map::kRegBytes != 0) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  if ((frags && addr != map::kFragments) || (res && addr != map::kResults)) {
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;  // a block is one burst from the window's start
  }
  const bool write = p.is_write();
  if (!(p.is_read() || write) || write != frags) return tlm::TLM_COMMAND_ERROR_RESPONSE;
  if (p.get_byte_enable_ptr() != nullptr) return tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  const std::uint64_t len = p.get_data_length();
  const std::uint64_t unit = reg ? map::kRegBytes : frags ? map::kFragmentBytes : map::kResultBytes;
  if (len == 0 || len % unit != 0 || (reg && len != unit) || len > map::kWindowBytes ||
      p.get_streaming_width() < len) {
    return tlm::TLM_BURST_ERROR_RESPONSE;
  }
  if (p.get_data_ptr() == nullptr) return tlm::TLM_GENERIC_ERROR_RESPONSE;
  if (reg) return read_register(p);
  return frags ? write_block(p, delay) : read_results(p);
}

tlm_response_status UnitTarget::read_register(tlm::tlm_generic_payload& p) const {
  std::uint32_t v = 0;
  switch (p.get_address()) {
    case map::kId:
      v = map::kIdValue;
      break;
    case map::kLatency:
      v = static_cast<std::uint32_t>(arch_.latency_cycles);
      break;
    case map::kIi:
      v = static_cast<std::uint32_t>(arch_.initiation_interval);
      break;
    case map::kMaxBlockReg:
      v = map::kMaxBlock;
      break;
    case map::kCount:
      v = static_cast<std::uint32_t>(results_.size());
      break;
    default:
      return tlm::TLM_ADDRESS_ERROR_RESPONSE;
  }
  map::put_word(p.get_data_ptr(), v);
  return tlm::TLM_OK_RESPONSE;
}

tlm_response_status UnitTarget::write_block(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
  const std::uint64_t count = p.get_data_length() / map::kFragmentBytes;
  const std::int32_t cos_hi = static_cast<std::int32_t>(pow2(arch_.cos_width - 1)) - 1;
  block_.resize(count);
  for (std::uint64_t k = 0; k < count; ++k) {
    const sim::Vector v = map::get_fragment(p.get_data_ptr() + k * map::kFragmentBytes);
    // The unit's port widths: a wider code would be silently truncated by the RTL.
    if (v.cos_code < -cos_hi - 1 || v.cos_code > cos_hi || v.n_code >= kNCodes) {
      return tlm::TLM_GENERIC_ERROR_RESPONSE;
    }
    block_[k] = v;
  }
  const std::uint64_t cycles = engine_->run(block_, &results_);
  const sc_core::sc_time t = period_ * static_cast<double>(cycles);
  if (fidelity_ == Fidelity::LooselyTimed) {
    delay += t;
  } else {
    sc_core::wait(t);  // the RTL's own cycles pass in the target
  }
  ++blocks_;
  fragments_ += count;
  cycles_ += cycles;
  return tlm::TLM_OK_RESPONSE;
}

tlm_response_status UnitTarget::read_results(tlm::tlm_generic_payload& p) const {
  const std::uint64_t count = p.get_data_length() / map::kResultBytes;
  if (count > results_.size()) return tlm::TLM_BURST_ERROR_RESPONSE;
  for (std::uint64_t k = 0; k < count; ++k) {
    map::put_result(p.get_data_ptr() + k * map::kResultBytes, results_[k]);
  }
  return tlm::TLM_OK_RESPONSE;
}

}  // namespace brdf::sc
