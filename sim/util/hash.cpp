#include "sim/util/hash.hpp"

#include <cstdint>
#include <cstdio>

#include "sim/util/fs.hpp"

namespace brdf::util {

std::string hash_hex(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const std::string& self_exe_hash() {
  static const std::string h = hash_hex(read_file("/proc/self/exe"));
  return h;
}

}  // namespace brdf::util
