#include "sim/cli/ranges.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "model/formats.hpp"
#include "sim/util/error.hpp"

namespace brdf::cli {

bool parse_int(const std::string& text, long long lo, long long hi, long long& out) {
  if (text.empty() || text.size() > 20) return false;
  const std::size_t digits = (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (digits == text.size()) return false;
  if (text.find_first_not_of("0123456789", digits) != std::string::npos) return false;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi) return false;
  out = v;
  return true;
}

std::vector<std::uint32_t> parse_n_codes(const std::string& text) {
  std::vector<std::uint32_t> out;
  const long long max_code = kNCodes - 1;
  if (text == "all" || text == "legal") {
    const std::uint32_t lo = text == "all" ? 0 : kNMin, hi = text == "all" ? kNCodes - 1 : kNMax;
    for (std::uint32_t n = lo; n <= hi; ++n) out.push_back(n);
    return out;
  }
  std::stringstream ss(text);
  std::string piece;
  while (std::getline(ss, piece, ',')) {
    const auto dash = piece.find('-', 1);
    long long a = 0, b = 0;
    const bool ok = dash == std::string::npos
                        ? parse_int(piece, 0, max_code, a) && (b = a, true)
                        : parse_int(piece.substr(0, dash), 0, max_code, a) &&
                              parse_int(piece.substr(dash + 1), 0, max_code, b) && a <= b;
    if (!ok) {
      throw InputError("bad --n value '" + piece + "': expected an n code 0.." +
                       std::to_string(max_code) + ", a range a-b, 'all' or 'legal'");
    }
    for (long long n = a; n <= b; ++n) out.push_back(static_cast<std::uint32_t>(n));
  }
  if (out.empty()) throw InputError("bad --n value '" + text + "': no n codes");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::pair<std::int32_t, std::int32_t> parse_cos_range(const std::string& text) {
  if (text == "all") return {kCosMinCode, kCosMaxCode};
  const auto colon = text.find(':');
  long long lo = 0, hi = 0;
  const bool ok = colon == std::string::npos
                      ? parse_int(text, kCosMinCode, kCosMaxCode, lo) && (hi = lo, true)
                      : parse_int(text.substr(0, colon), kCosMinCode, kCosMaxCode, lo) &&
                            parse_int(text.substr(colon + 1), kCosMinCode, kCosMaxCode, hi) &&
                            lo <= hi;
  if (!ok) {
    throw InputError(
        "bad --cos value '" + text + "': expected lo:hi with " + std::to_string(kCosMinCode) +
        " <= lo <= hi <= " + std::to_string(kCosMaxCode) + ", a single code, or 'all'");
  }
  return {static_cast<std::int32_t>(lo), static_cast<std::int32_t>(hi)};
}

}  // namespace brdf::cli
