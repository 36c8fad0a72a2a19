// Fragment files in the `brdfsim eval` formats. Reading is brdf::cli::parse_eval_input()
// (sim/cli/eval_parse.cpp, compiled into the SystemC executable: linking brdf_cli would pull in
// the non-SystemC Verilated model, and both Verilated libraries carry their own verilated.cpp).
//
// Input:  "cos_code n_code" per line (parse_eval_input).
// Output: "cos_code n_code spec_code flags" per line, in input order, exactly as `brdfsim eval`.
#pragma once

#include <string>
#include <vector>

#include "model/golden.hpp"
#include "sim/vector.hpp"

namespace brdf::sc {

/// "cos_code n_code\n" per fragment: a file that parse_eval_input() and `brdfsim eval` read.
std::string format_fragments(const std::vector<sim::Vector>& in);

/// "cos_code n_code spec_code flags\n" per fragment, as `brdfsim eval` writes.
std::string format_results(const std::vector<sim::Vector>& in, const std::vector<UnitResult>& res);

}  // namespace brdf::sc
