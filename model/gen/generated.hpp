// Every file of the repository that a program writes, and what writes it: the one list behind
// `brdfsim gen` (write them all) and `brdfsim gen --check` (fail on any difference, and on any
// orphan: a generated-looking file or an RTL source that nothing produces or lists).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace brdf::gen {

struct GeneratedFile {
  std::string path;                                   ///< relative to the repository root
  std::string from;                                   ///< what it is generated from, for messages
  std::function<std::string(unsigned threads)> text;  ///< its contents (the fits take threads)
  bool slow = false;  ///< solves fits (seconds to minutes): `gen --check --fast` skips it
};

/// The generated files, in the order `gen` writes them (the tables the RTL reads last, after the
/// fits they are made from).
const std::vector<GeneratedFile>& generated_files();

struct CheckResult {
  std::vector<std::string> differ;   ///< generated files whose contents differ (or are missing)
  std::vector<std::string> orphans;  ///< files that nothing generates and no list names
  std::vector<std::string> skipped;  ///< slow files not regenerated (--fast)
  bool ok() const { return differ.empty() && orphans.empty(); }
};

/// The .sv files rtl/brdf.f under `root` lists, relative to `root` ("rtl/common/brdf_pkg.sv"),
/// in compile order: the one reader of the RTL file list in C++.
std::vector<std::string> rtl_file_list(const std::string& root);

/// Compares every generated file under `root` with a fresh generation and looks for orphans:
/// any file under rtl/ that is neither generated, nor listed in rtl/brdf.f, nor one of the
/// hand-written lists (brdf.f, lint/waivers.vlt), and any model/*.inc nothing generates.
CheckResult check(const std::string& root, bool fast, unsigned threads);

}  // namespace brdf::gen
