// brdfsim budget: the measured error budget of the default formats, stage by stage.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "model/analysis/error_budget.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"

namespace brdf::cli {

Runner add_budget(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "budget",
      "Measured error budget over every legal n and cos code in (0, 1]: what the angle front end, "
      "coefficient quantisation and rounding each add to the output error, against the ideal "
      "(all-exact) paper unit and cos^n");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "Print JSON instead of a table");
  return [json] {
    std::cerr << "budget: 1000 n x 16384 codes...\n";
    const ErrorBudget b = measure_error_budget();
    const double lsb = 1.0 / kOutOne;
    struct Row {
      const char* name;
      const char* what;
      StageError e;
    };
    const Row rows[] = {
        {"front_end", "fixed-point psi (brdf_acos) instead of exact acos", b.front_end},
        {"coeffs", "A, B, C quantised to Q.16", b.coeffs},
        {"rounding", "h1 and f rounded (the golden model itself)", b.rounding},
        {"model", "ideal paper unit (exact angle and decimals) vs cos^n", b.model},
        {"total", "golden model vs cos^n", b.total},
    };
    if (*json) {
      nlohmann::ordered_json j;
      j["psi_max_abs_rad"] = b.psi_max_abs_rad;
      j["psi_at_cos_code"] = b.psi_at_code;
      for (const auto& r : rows) {
        j[r.name] = {{"max_abs", r.e.max_abs}, {"lsb", r.e.max_abs / lsb}, {"n", r.e.at_n}, {"cos_code", r.e.at_code}};
      }
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::printf("angle front end: max |psi - acos(t)| = %.3g rad (at cos code %d)\n\n", b.psi_max_abs_rad,
                b.psi_at_code);
    std::printf("%-10s %-56s %11s %9s %6s %7s\n", "stage", "what changes", "max abs", "out LSB", "at n", "cos");
    for (const auto& r : rows) {
      std::printf("%-10s %-56s %11.3e %9.2f %6d %7d\n", r.name, r.what, r.e.max_abs, r.e.max_abs / lsb,
                  r.e.at_n, r.e.at_code);
    }
    return 0;
  };
}

}  // namespace brdf::cli
