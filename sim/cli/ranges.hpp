// Parsers for the slice options shared by sweep and wave: --n and --cos.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace brdf::cli {

/// "all" (0..1023, the illegal codes too), "legal" (1..1000), or a comma list of codes and
/// inclusive ranges "a-b", e.g. "1,8,30-34". Sorted, without repeats. Throws InputError naming
/// the bad piece.
std::vector<std::uint32_t> parse_n_codes(const std::string& text);

/// "all" (every code) or "lo:hi" (inclusive, signed decimal codes). Throws InputError.
std::pair<std::int32_t, std::int32_t> parse_cos_range(const std::string& text);

/// A strict decimal integer (optional sign), the whole text; false if not one or out of range.
bool parse_int(const std::string& text, long long lo, long long hi, long long& out);

}  // namespace brdf::cli
