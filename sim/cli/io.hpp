// File output that never leaves a partial file behind, and checked input.
#pragma once

#include <string>

namespace brdf::cli {

/// Writes `content` to `path` through a temporary file in the same directory and a rename, so a
/// failure (disk full, killed process) leaves either the old file or none. Throws InputError
/// naming the path when it cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);

/// Fails early (InputError naming the path) if `path` could not be written later; leaves
/// nothing behind.
void check_writable(const std::string& path);

/// Creates directory `dir` (and parents); throws InputError naming it on failure.
void ensure_dir(const std::string& dir);

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace brdf::cli
