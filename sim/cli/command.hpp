// How brdfsim's subcommands plug into main(): each cmd_*.cpp defines one add_*() that registers
// its options on a CLI11 subcommand and returns the function that runs it.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace brdf::cli {

/// Bad input from the user (a value, a file, a line): main() prints it and exits with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Runner = std::function<int()>;

Runner add_info(CLI::App& app);
Runner add_coeffs(CLI::App& app);
Runner add_gen(CLI::App& app);            // sim/cli/cmd_gen.cpp, with the four below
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
Runner add_tradeoff(CLI::App& app);     // sim/arch/cmd_arch.cpp
Runner add_gen_arch_rtl(CLI::App& app);
Runner add_gen_fit_tables(CLI::App& app);

}  // namespace brdf::cli
