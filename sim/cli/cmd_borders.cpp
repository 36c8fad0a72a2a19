// brdfsim borders: the numerical-stability report. The jump of B(n) and of the output at each
// border of the paper's B(n) pieces, and each internal width used against declared.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "model/analysis/border_report.hpp"
#include "sim/cli/command.hpp"
#include "sim/util/provenance.hpp"

namespace brdf::cli {
namespace {

nlohmann::ordered_json borders_json(const std::vector<BorderJump>& bs,
                                    const std::vector<WidthUse>& ws) {
  nlohmann::ordered_json j;
  j["borders"] = nlohmann::ordered_json::array();
  for (const auto& b : bs) {
    j["borders"].push_back(
        {{"n_lo", b.n_lo},
         {"n_hi", b.n_hi},
         {"b_fit",
          {{"lo", b.b_fit_lo},
           {"hi", b.b_fit_hi},
           {"jump", b.b_fit_jump},
           {"step_inside", b.b_fit_step},
           {"jump_q16", b.b_q_jump}}},
         {"b_exact", {{"lo", b.b_exact_lo}, {"hi", b.b_exact_hi}, {"jump", b.b_exact_jump}}},
         {"out_lsb",
          {{"max_rise", b.out_max_rise},
           {"rise_cos_code", b.out_rise_code},
           {"max_fall", b.out_max_fall},
           {"fall_cos_code", b.out_fall_code},
           {"inside_max_rise", b.inside_max_rise},
           {"inside_max_fall", b.inside_max_fall},
           {"ref_max_fall", b.ref_max_fall}}}});
  }
  j["widths"] = nlohmann::ordered_json::array();
  for (const auto& w : ws) {
    j["widths"].push_back({{"name", w.name},
                           {"signed", w.is_signed},
                           {"declared", w.declared},
                           {"needed", w.needed},
                           {"min", w.min},
                           {"max", w.max},
                           {"bound", w.bound},
                           {"min_at", {w.min_cos, w.min_n}},
                           {"max_at", {w.max_cos, w.max_n}}});
  }
  j["provenance"] = util::provenance();
  return j;
}

}  // namespace

Runner add_borders(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "borders",
      "Numerical stability: the jump of B(n) (paper fit, RTL, exact eq. 3.5) and of the output "
      "at the B(n) interval borders 31/32, 63/64, 255/256, and every internal width used "
      "(measured over all inputs) against the width declared in rtl/common/brdf_pkg.sv");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "Print JSON instead of tables");
  return [json] {
    const auto bs = measure_border_jumps();
    const auto ws = measure_widths();
    if (*json) {
      std::cout << borders_json(bs, ws).dump(2) << "\n";
      return 0;
    }
    std::printf(
        "B(n) and output at the interval borders (output in LSBs of 2^-15; a rise is a "
        "step the wrong way, cos^n falls with n)\n");
    std::printf("%9s | %9s %9s %9s %9s | %10s | %8s %8s | %8s %8s | %8s\n", "border", "B fit lo",
                "B fit hi", "jump", "step in", "exact jump", "max rise", "max fall", "in rise",
                "in fall", "ref fall");
    for (const auto& b : bs) {
      std::printf("%4d/%-4d | %9.4f %9.4f %+9.4f %+9.4f | %+10.5f | %8d %8d | %8d %8d | %8.1f\n",
                  b.n_lo, b.n_hi, b.b_fit_lo, b.b_fit_hi, b.b_fit_jump, b.b_fit_step,
                  b.b_exact_jump, b.out_max_rise, b.out_max_fall, b.inside_max_rise,
                  b.inside_max_fall, b.ref_max_fall);
    }
    std::printf(
        "\nInternal widths over every input (needed: smallest width holding the observed "
        "range)\n%5s %8s %6s %21s %21s %16s\n",
        "name", "declared", "needed", "min", "max", "analytic bound");
    for (const auto& w : ws) {
      std::printf("%5s %8d %6d %21lld %21lld %16lld%s\n", w.name.c_str(), w.declared, w.needed,
                  static_cast<long long>(w.min), static_cast<long long>(w.max),
                  static_cast<long long>(w.bound), w.needed > w.declared ? "  OVERFLOW" : "");
    }
    return 0;
  };
}

}  // namespace brdf::cli
