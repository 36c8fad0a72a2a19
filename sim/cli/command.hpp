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

/// The architecture an --arch value names; InputError naming it and the known ones otherwise.
inline const arch::ArchInfo& arch_option(const std::string& name) {
  const arch::ArchInfo* a = arch::find(name);
  if (a == nullptr) {
    throw InputError("--arch: unknown architecture '" + name + "' (known: " + arch::names() + ")");
  }
  return *a;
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

Runner add_info(CLI::App& app);
Runner add_coeffs(CLI::App& app);
Runner add_gen(CLI::App& app);            // sim/cli/cmd_gen.cpp, as are the other add_gen_*()
Runner add_gen_rtl(CLI::App& app);
Runner add_gen_btable(CLI::App& app);
Runner add_paper(CLI::App& app);
Runner add_sweep(CLI::App& app);
Runner add_eval(CLI::App& app);
Runner add_wave(CLI::App& app);
Runner add_merge(CLI::App& app);
Runner add_bench(CLI::App& app);
Runner add_budget(CLI::App& app);
Runner add_borders(CLI::App& app);
Runner add_scene(CLI::App& app);
Runner add_tradeoff(CLI::App& app);     // sim/cli/cmd_tradeoff.cpp
Runner add_formal(CLI::App& app);
Runner add_mutate(CLI::App& app);
Runner add_energy(CLI::App& app);     // sim/cli/cmd_energy.cpp
Runner add_gen_arch_rtl(CLI::App& app);
Runner add_gen_fit_tables(CLI::App& app);

}  // namespace brdf::cli
