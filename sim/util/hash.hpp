// The one content hash of the project: stable across compilers, libraries and runs (unlike
// std::hash), so it can name files that outlive a process (the trade-off cache, mutate's
// verdicts).
#pragma once

#include <string>

namespace brdf::util {

/// FNV-1a 64 of `text` as 16 lower-case hex digits.
std::string hash_hex(const std::string& text);

}  // namespace brdf::util
