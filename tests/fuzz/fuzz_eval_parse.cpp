// libFuzzer target for brdf::cli::parse_eval_input (`brdfsim eval` input): it must never crash,
// hang or throw anything but std::invalid_argument naming the line, and every vector it accepts
// must be in range and survive a round trip through its text form. Built and run by run_fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "model/formats.hpp"
#include "sim/cli/eval_parse.hpp"

namespace {
void require(bool ok) {
  if (!ok) std::abort();  // libFuzzer records the input as a crash
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<brdf::sim::Vector> v;
  try {
    v = brdf::cli::parse_eval_input(text);
  } catch (const std::invalid_argument& e) {
    require(std::string(e.what()).rfind("line ", 0) == 0);  // the message names the line
    return 0;
  }
  std::string again;
  for (const auto& x : v) {
    require(x.cos_code >= brdf::kCosMinCode && x.cos_code <= brdf::kCosMaxCode);
    require(x.n_code < brdf::kNCodes);
    again += std::to_string(x.cos_code) + " " + std::to_string(x.n_code) + "\n";
  }
  const auto back = brdf::cli::parse_eval_input(again);
  require(back.size() == v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    require(back[i].cos_code == v[i].cos_code && back[i].n_code == v[i].n_code);
  }
  return 0;
}
