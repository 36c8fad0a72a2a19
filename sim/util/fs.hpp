// File helpers: whole-file reads, output that never leaves a partial file behind, and checks
// made before a long run.
#pragma once

#include <string>

namespace brdf::util {

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

/// Writes `content` to `path` through a temporary file in the same directory and a rename, so a
/// failure (disk full, killed process) leaves either the old file or none. Throws InputError
/// naming the path when it cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);

/// Renames the finished temporary `tmp` (in the directory of `path`) over `path`; on failure
/// removes `tmp` and throws InputError naming `path`.
void replace_file(const std::string& tmp, const std::string& path);

/// Fails early (InputError naming the path) if `path` could not be written later; leaves
/// nothing behind.
void check_writable(const std::string& path);

/// Creates directory `dir` (and parents); throws InputError naming it on failure.
void ensure_dir(const std::string& dir);

/// The root of brdfsim's caches (the trade-off's tool results, the model cache's models/):
/// $XDG_CACHE_HOME/brdfsim when XDG_CACHE_HOME is set, else the build tree's cache/ folder.
std::string cache_root();

/// Whether anything (file, directory, ...) exists at `path`.
bool exists(const std::string& path);

}  // namespace brdf::util
