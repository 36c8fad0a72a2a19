// How brdfsim's subcommands plug into main(): each cmd_*.cpp defines one add_*() that registers
// its options on a CLI11 subcommand and returns the function that runs it.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/util/error.hpp"  // InputError: main() prints it and exits with code 2

namespace brdf::cli {

using Runner = std::function<int()>;

/// The configuration an --arch value names (arch::resolve()); InputError with its reason: the
/// unknown name and the known ones, or the bad knob and its legal range.
inline const arch::Config& arch_option(const std::string& name) {
  try {
    return arch::resolve(name);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--arch: ") + e.what());
  }
}

/// The pieces of a comma-separated option value, empty pieces left out ("a,,b," -> a, b).
inline std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text + ",") {
    if (c != ',') {
      cur += c;
    } else if (!cur.empty()) {
      out.push_back(cur);
      cur.clear();
    }
  }
  return out;
}

/// The configurations of a comma-separated --arch list: a piece KEY=VALUE continues the knob
/// spec before it ("paper,exp2log2:w=17,l=9,faithful" -> paper, exp2log2:w=17,l=9, faithful).
inline std::vector<std::string> arch_list(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& piece : comma_list(text)) {
    const bool knob = piece.size() > 2 && piece[1] == '=' && !out.empty() &&
                      out.back().find(':') != std::string::npos;
    if (knob) {
      out.back() += "," + piece;
    } else {
      out.push_back(piece);
    }
  }
  return out;
}

/// Adds --arch (one configuration, or with `list` a comma-separated list of them) to `sub`, with
/// the knob syntax in its help footer.
inline CLI::Option* add_arch_option(CLI::App* sub, std::string& value, const std::string& what) {
  sub->footer(arch::spec_help());
  return sub->add_option("--arch", value,
                         what + ": a configuration of the manifest (" + arch::names() +
                             ") or FAMILY:KEY=VALUE,... (below)");
}

Runner add_info(CLI::App& app);
Runner add_coeffs(CLI::App& app);
Runner add_gen(CLI::App& app);  // sim/cli/cmd_gen.cpp, as are the other add_gen_*()
Runner add_gen_rtl(CLI::App& app);
Runner add_gen_btable(CLI::App& app);
Runner add_paper(CLI::App& app);
Runner add_sweep(CLI::App& app);
Runner add_eval(CLI::App& app);
Runner add_wave(CLI::App& app);
Runner add_merge(CLI::App& app);
Runner add_bench(CLI::App& app);
Runner add_budget(CLI::App& app);
Runner add_hardest(CLI::App& app);
Runner add_borders(CLI::App& app);
Runner add_scene(CLI::App& app);
Runner add_tradeoff(CLI::App& app);  // sim/cli/cmd_tradeoff.cpp
Runner add_design(CLI::App& app);    // sim/cli/cmd_design.cpp
Runner add_formal(CLI::App& app);
Runner add_mutate(CLI::App& app);
Runner add_models(CLI::App& app);  // sim/cli/cmd_models.cpp
Runner add_emit(CLI::App& app);    // sim/cli/cmd_emit.cpp
Runner add_energy(CLI::App& app);  // sim/cli/cmd_energy.cpp
Runner add_gen_arch_rtl(CLI::App& app);
Runner add_gen_fit_tables(CLI::App& app);
Runner add_docs(CLI::App& app);  // sim/cli/cmd_docs.cpp

}  // namespace brdf::cli
