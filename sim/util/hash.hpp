// The one content hash of the project: stable across compilers, libraries and runs (unlike
// std::hash), so it can name files that outlive a process (the trade-off cache, mutate's
// verdicts, a sweep's checkpoint).
#pragma once

#include <string>

namespace brdf::util {

/// FNV-1a 64 of `text` as 16 lower-case hex digits.
std::string hash_hex(const std::string& text);

/// hash_hex of the running executable's bytes (/proc/self/exe), computed once per process: it
/// holds every Verilated and golden model, so it names the build of the models a result came from.
const std::string& self_exe_hash();

}  // namespace brdf::util
