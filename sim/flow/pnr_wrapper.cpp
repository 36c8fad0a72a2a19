#include "sim/flow/pnr_wrapper.hpp"

#include <stdexcept>

#include "model/formats.hpp"
#include "sim/flow/template.hpp"

namespace brdf::sim::pnr {
namespace {

// Stream ports other than cos: in_valid, out_ready (inputs); in_ready, out_valid (outputs).
constexpr int kCtrlIn = 2, kCtrlOut = 2;

// "#(.Arch(2), .CosWidth(16)) " or "" for no parameters.
std::string param_list(const std::vector<std::pair<std::string, int>>& params) {
  if (params.empty()) return "";
  std::string s = "#(";
  for (const auto& [k, v] : params)
    s += (s.size() > 2 ? ", ." : ".") + k + "(" + std::to_string(v) + ")";
  return s + ") ";
}

// A template filled to stand on lines of its own inside another: without its final newline,
// which the @FIELD@'s line gives.
std::string fragment(const std::string& name, const Fields& fields) {
  std::string text = fill_template(name, fields);
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

}  // namespace

const char* harness_name(Harness h) { return h == Harness::kRegistered ? "registered" : "shift"; }

const std::vector<Device>& devices() {
  // User IOs: HX8K ct256 206, UP5K sg48 39 (nextpnr-ice40 counts 96 IO sites on the UP5K die,
  // but only the bonded ones can be placed: 50 pins fail with "Unable to find a placement
  // location for cell 'in_cos_i[14]$sb_io'").
  static const std::vector<Device> v = {
      {"hx8k", "HX8K", "--hx8k --package ct256", 206, 7680, 0},
      {"up5k", "UP5K", "--up5k --package sg48", 39, 5280, 8},
  };
  return v;
}

const Device* find_device(const std::string& id) {
  for (const Device& d : devices()) {
    if (d.id == id) return &d;
  }
  return nullptr;
}

std::string device_names() {
  std::string s;
  for (const Device& d : devices()) s += (s.empty() ? "" : ", ") + d.id;
  return s;
}

int registered_pins(int cos_width) {
  return 2 /* clk, rst */ + kCtrlIn + cos_width + kNWidth + kCtrlOut + kOut.width + kFlagWidth;
}

Harness harness_for(const Device& d, int cos_width) {
  return registered_pins(cos_width) <= d.io_pins ? Harness::kRegistered : Harness::kShift;
}

Wrapper make_wrapper(const Unit& u, Harness h) {
  const int cos_width = u.cos_width;
  if (u.top.empty() || u.tag.empty())
    throw std::invalid_argument("pnr wrapper: empty top module name");
  if (cos_width < 2 || cos_width > 32) {
    throw std::invalid_argument("pnr wrapper: cos width " + std::to_string(cos_width) +
                                " outside 2..32");
  }
  Wrapper w;
  w.harness = h;
  w.module = u.tag + (h == Harness::kRegistered ? "_pnr_reg" : "_pnr_shift");
  // The buses: in = {in_valid, out_ready, cos, n}, out = {in_ready, out_valid, spec, flags}.
  const auto msb = [](int w) { return std::to_string(w - 1); };
  // Both forms share the buses (pnr_buses.sv) and the register stage around the unit
  // (pnr_stage.sv); each form (pnr_reg.sv, pnr_shift.sv) adds its ports and their wiring.
  const Fields buses = {{"IN_BITS", std::to_string(kCtrlIn + cos_width + kNWidth)},
                        {"OUT_BITS", std::to_string(kCtrlOut + kOut.width + kFlagWidth)},
                        {"SPEC_MSB", msb(kOut.width)},
                        {"FLAGS_MSB", msb(kFlagWidth)}};
  const Fields stage = {{"TOP", u.top},
                        {"PARAMS", param_list(u.params)},
                        {"COS_HI", std::to_string(kNWidth + cos_width - 1)},
                        {"COS_LO", std::to_string(kNWidth)},
                        {"N_MSB", msb(kNWidth)}};
  Fields f = {{"MODULE", w.module},
              {"TOP", u.top},
              {"BUSES", fragment("pnr_buses.sv", buses)},
              {"STAGE", fragment("pnr_stage.sv", stage)}};
  if (h == Harness::kRegistered) {
    f.insert(f.end(), {{"COS_MSB", msb(cos_width)},
                       {"COS_FRAC", std::to_string(cos_width - 2)},
                       {"N_MSB", msb(kNWidth)},
                       {"SPEC_MSB", msb(kOut.width)},
                       {"FLAGS_MSB", msb(kFlagWidth)}});
  }
  w.text = fill_template(h == Harness::kRegistered ? "pnr_reg.sv" : "pnr_shift.sv", f);
  return w;
}

}  // namespace brdf::sim::pnr
