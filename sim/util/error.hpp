// The one exception for bad input, shared by the library and every executable.
#pragma once

#include <stdexcept>

namespace brdf {

/// Bad input from the user (a value, a file, a line): brdfsim and brdf_sc_pipeline print the
/// message, which names the bad value, and exit with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace brdf
