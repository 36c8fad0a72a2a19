// The parser of `brdfsim eval` input, apart from the command so a fuzzer can drive it alone.
#pragma once

#include <string>
#include <vector>

#include "sim/vector.hpp"

namespace brdf::cli {

/// Parses lines "cos_code n_code": decimal integers separated by blanks, cos in
/// -32768..32767, n in 0..1023; blank lines and '#' comments are skipped. Throws
/// std::invalid_argument "line L: ..." naming the bad value.
std::vector<sim::Vector> parse_eval_input(const std::string& text);

}  // namespace brdf::cli
