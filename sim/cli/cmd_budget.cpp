// brdfsim budget: the measured error budget of an architecture, stage by stage.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "model/analysis/error_budget.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/provenance.hpp"

namespace brdf::cli {

Runner add_budget(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "budget",
      "Measured error budget over every legal n and cos code in (0, 1]: what each stage adds to "
      "the output error. paper: the angle front end, coefficient quantisation and rounding, "
      "against the ideal (all-exact) paper unit and cos^n; faithful*: each approximation and "
      "rounding, with the margin under one output LSB (2^-15); correct*: the bound eps before the "
      "final rounding, its terms, the exception table and the margin that makes it complete");
  auto json = std::make_shared<bool>(false);
  auto arch_name = std::make_shared<std::string>("paper");
  sub->add_flag("--json", *json, "Print JSON instead of a table");
  sub->add_option("--arch", *arch_name, "paper, a faithful or a correct configuration")
      ->capture_default_str();
  return [json, arch_name] {
    const arch::Config& a = arch_option(*arch_name);
    const bool correct = a.family_id == arch::Family::kCorrect;
    if (a.family_id != arch::Family::kPaper && a.family_id != arch::Family::kFaithful && !correct) {
      throw InputError(
          "--arch " + *arch_name +
          ": no error budget (paper, the faithful and the correct configurations have one)");
    }
    std::cerr << "budget: " << a.name << ", 1000 n x 2^" << a.cos_width - 2 << " codes...\n";
    const ErrorBudget b = measure_error_budget(a);
    const double lsb = 1.0 / kOutOne;
    const bool faithful = a.family_id == arch::Family::kFaithful;
    const double margin = lsb - b.row("total").max_abs;
    if (*json) {
      nlohmann::ordered_json j;
      j["arch"] = b.arch;
      if (!faithful && !correct)
        j["psi_max_abs_rad"] = b.psi_max_abs_rad, j["psi_at_cos_code"] = b.psi_at_code;
      for (const auto& r : b.rows) {
        j[r.name] = {{"max_abs", r.e.max_abs},
                     {"lsb", r.e.max_abs / lsb},
                     {"n", r.e.at_n},
                     {"cos_code", r.e.at_code}};
      }
      if (faithful) j["margin"] = {{"abs", margin}, {"lsb", margin / lsb}};
      if (correct) {
        j["eps_log2"] = std::log2(b.eps);
        j["exceptions"] = b.exceptions;
        j["closest_outside"] = {{"abs", b.closest_outside},
                                {"lsb", b.closest_outside / lsb},
                                {"is_floor", b.closest_is_floor}};
        j["margin"] = {{"abs", b.closest_outside - b.eps},
                       {"lsb", (b.closest_outside - b.eps) / lsb}};
      }
      j["provenance"] = util::provenance();
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    if (!faithful && !correct) {
      std::printf("angle front end: max |psi - acos(t)| = %.3g rad (at cos code %d)\n\n",
                  b.psi_max_abs_rad, b.psi_at_code);
    }
    std::printf("%-12s %-64s %11s %9s %6s %7s\n", "stage", "what changes", "max abs", "out LSB",
                "at n", "cos");
    for (const auto& r : b.rows) {
      std::printf("%-12s %-64s %11.3e %9.3f %6d %7d\n", r.name.c_str(), r.what.c_str(), r.e.max_abs,
                  r.e.max_abs / lsb, r.e.at_n, r.e.at_code);
    }
    if (faithful) {
      std::printf("\nmargin under 2^-15: %.3e (%.3f output LSB)%s\n", margin, margin / lsb,
                  margin > 0 ? "" : "  NOT FAITHFUL");
    }
    if (correct) {
      std::printf(
          "\neps = %.3e = 2^%.2f: %zu inputs lie within eps of a midpoint (the exception table; "
          "the "
          "ties go to the tie detector)\nclosest other non-tie: %s%.3e = 2^%.2f; margin over eps: "
          "%.3e "
          "(%.3e output LSB)%s\n",
          b.eps, std::log2(b.eps), b.exceptions, b.closest_is_floor ? ">= " : "", b.closest_outside,
          std::log2(b.closest_outside), b.closest_outside - b.eps,
          (b.closest_outside - b.eps) / lsb,
          b.row("before_final").max_abs <= b.eps ? "" : "  MEASURED ERROR ABOVE eps");
    }
    return 0;
  };
}

}  // namespace brdf::cli
