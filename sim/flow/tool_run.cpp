#include "sim/flow/tool_run.hpp"

#include <cstdint>
#include <cstdio>

namespace brdf::sim::tradeoff {

std::string hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const char* const kSynthDone = "brdfsim-synth-done";

}  // namespace brdf::sim::tradeoff
