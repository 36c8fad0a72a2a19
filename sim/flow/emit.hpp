// brdfsim emit: one configuration's RTL handed over as self-contained IP. The folder holds only
// the modules and tables the configuration elaborates (found by Yosys' `hierarchy`, not a list
// kept by hand), brdf_unit with the configuration's parameters as its defaults and a header of
// its ports, formats, latency and II, the file list brdf.f, the lint waivers, a vector file of
// inputs with their golden outputs and a self-checking test bench. Nothing in it points back
// into the repository.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "model/shell.hpp"

namespace brdf::sim::emit {

/// One input of the vector file and the golden model's answer.
struct Vector {
  std::int32_t cos;  ///< cos code, Q1.(cos_width - 2) two's complement
  std::uint32_t n;   ///< n code, legal or not
  UnitResult out;
};

/// The rule the vectors follow, in words (for --help and the README).
std::string vector_rule();
/// The vectors of `a`, by vector_rule(), with the golden outputs.
std::vector<Vector> make_vectors(const arch::Config& a);

/// The header of the emitted IP as plain lines (ports, formats, latency, II), from Config and
/// model/formats.hpp. `top_text` is brdf_unit.sv: every port named must be one of its words.
std::vector<std::string> header_lines(const arch::Config& a, const std::string& top_text);

/// The test bench tb_brdf_unit.sv for `a` and `count` vectors in the file `vector_file`.
std::string bench_text(const arch::Config& a, std::size_t count, const std::string& vector_file);
/// The Yosys script (sim/flow/templates/emit_hierarchy.ys) that elaborates `a`'s hierarchy from
/// `files` and lists its modules into `list`.
std::string hierarchy_script(const std::vector<std::string>& files, const arch::Config& a,
                             const std::string& list);
/// DIR/README.md: the header (`top_text` as for header_lines), the files (`rtl` the RTL's paths,
/// in compile order), the commands that run the bench, lint and synthesis, the vectors' rule.
std::string readme_text(const arch::Config& a, const std::string& top_text,
                        const std::vector<std::string>& rtl, std::size_t vectors);
/// The vector file's text: a comment header, then one "cos n spec flags" line (hex) a vector.
std::string vector_file_text(const arch::Config& a, const std::vector<Vector>& v);

struct EmittedFile {
  std::string path;  ///< relative to the folder
  std::uintmax_t bytes;
};
struct Result {
  std::string dir;
  std::vector<EmittedFile> files;
  std::vector<std::string> modules;  ///< the modules of the elaborated hierarchy
  std::size_t vectors = 0;
};

/// Writes the IP of `a` into `out_dir`: built in a sibling folder first and moved there at the
/// end, so a failure leaves nothing behind. An existing `out_dir` must be empty or an earlier
/// emit's folder (which is replaced). Throws InputError naming --out, or a missing Yosys.
Result emit_ip(const arch::Config& a, const std::string& out_dir);

}  // namespace brdf::sim::emit
