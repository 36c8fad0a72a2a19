// brdfsim: the command-line front of the golden model, the Verilated unit and their reports.
#include <iostream>
#include <vector>

#include "sim/cli/command.hpp"
#include "sim/cli/exit_codes.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "brdfsim: bit-exact model and co-simulation of the Romanyuk et al. (2022) Chebyshev-parabola "
      "specular unit"};
  app.require_subcommand(1);
  using Add = brdf::cli::Runner (*)(CLI::App&);
  const std::vector<Add> adds = {
      brdf::cli::add_sweep,      brdf::cli::add_eval,         brdf::cli::add_wave,
      brdf::cli::add_merge,      brdf::cli::add_bench,        brdf::cli::add_info,
      brdf::cli::add_budget,     brdf::cli::add_hardest,      brdf::cli::add_coeffs,
      brdf::cli::add_paper,      brdf::cli::add_gen,          brdf::cli::add_gen_rtl,
      brdf::cli::add_gen_btable, brdf::cli::add_borders,      brdf::cli::add_scene,
      brdf::cli::add_tradeoff,   brdf::cli::add_design,       brdf::cli::add_formal,
      brdf::cli::add_mutate,     brdf::cli::add_models,       brdf::cli::add_emit,
      brdf::cli::add_energy,     brdf::cli::add_gen_arch_rtl, brdf::cli::add_gen_fit_tables,
      brdf::cli::add_docs};
  std::vector<std::pair<CLI::App*, brdf::cli::Runner>> runners;
  for (Add add : adds) {
    brdf::cli::Runner r = add(app);
    runners.emplace_back(app.get_subcommands({}).back(), std::move(r));
  }
  if (const int rc = brdf::cli::parse_args(app, argc, argv); rc >= 0) return rc;
  return brdf::cli::run_reporting("brdfsim", [&] {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
    return 1;
  });
}
