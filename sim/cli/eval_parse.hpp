// The `brdfsim eval` file formats, apart from the command so a fuzzer can drive the parser alone
// and brdf_sc_pipeline (which compiles this file in) reads and writes the same files.
//
// Input:  "cos_code n_code" per line.
// Output: "cos_code n_code spec_code flags" per line, in input order.
#pragma once

#include <string>
#include <vector>

#include "model/golden.hpp"
#include "sim/vector.hpp"

namespace brdf::cli {

/// Parses lines "cos_code n_code": decimal integers separated by blanks, cos in
/// -32768..32767, n in 0..1023; blank lines and '#' comments are skipped. Throws
/// std::invalid_argument "line L: ..." naming the bad value.
std::vector<sim::Vector> parse_eval_input(const std::string& text);

/// "cos_code n_code\n" per fragment: a file that parse_eval_input() reads.
std::string format_fragments(const std::vector<sim::Vector>& in);

/// "cos_code n_code spec_code flags\n" per fragment: what `brdfsim eval` writes.
std::string format_results(const std::vector<sim::Vector>& in, const std::vector<UnitResult>& res);

}  // namespace brdf::cli
