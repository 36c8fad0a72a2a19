// brdfsim info: the unit's formats, legal ranges, internal widths and latency.
#include <iostream>
#include <nlohmann/json.hpp>

#include "model/acos_frontend.hpp"
#include "model/core_spec.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"

namespace brdf::cli {
namespace {

nlohmann::ordered_json format_json(const FixedFormat& f) {
  return {{"width", f.width}, {"frac_bits", f.frac}, {"signed", f.is_signed}};
}

nlohmann::ordered_json info_json() {
  nlohmann::ordered_json j;
  j["cos"] = format_json(kCos);
  j["cos"]["one_code"] = kCosOne;
  j["n"] = {{"width", kNWidth}, {"min", kNMin}, {"max", kNMax}};
  j["out"] = format_json(kOut);
  j["out"]["one_code"] = kOutOne;
  j["flags"] = {
      {"width", kFlagWidth}, {"n_out_of_range", kFlagNRange}, {"cos_above_one", kFlagCosHigh}};
  j["latency_cycles"] = kLatencyCycles;
  j["initiation_interval"] = 1;
  j["psi"] = format_json(kPsi);
  j["acos"] = {{"segment_bits", kAcosSegBits},    {"fraction_bits", kAcosFracBits},
               {"entries", kAcosEntries},         {"base_width", acos_base_width()},
               {"diff_width", acos_diff_width()}, {"stages", kAcosStages}};
  j["core"] = {{"coef_frac_bits", kCoefFrac},
               {"h1_frac_bits", kH1Frac},
               {"widths",
                {{"A", spec::kAWidth},
                 {"B", spec::kBWidth},
                 {"s1", spec::kS1Width},
                 {"h1", spec::kH1Width},
                 {"s2", spec::kS2Width},
                 {"f", spec::kFWidth}}},
               {"stages", kCoreStages}};
  return j;
}

}  // namespace

Runner add_info(CLI::App& app) {
  auto* sub =
      app.add_subcommand("info", "Print the unit's formats, legal ranges, widths and latency");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "Print JSON instead of a table");
  return [json] {
    const auto j = info_json();
    if (*json) {
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << "cos input   Q1." << kCos.frac << " signed, " << kCos.width
              << " bits (1.0 = " << kCosOne << ", codes above saturate and set flag bit 1)\n"
              << "n           " << kNWidth << " bits unsigned, legal " << kNMin << ".." << kNMax
              << " (others clamp and set flag bit 0)\n"
              << "output      Q1." << kOut.frac << " unsigned, " << kOut.width
              << " bits (1.0 = " << kOutOne << ")\n"
              << "psi         Q1." << kPsi.frac << " unsigned, " << kPsi.width << " bits\n"
              << "latency     " << kLatencyCycles << " cycles, one result per clock\n"
              << "widths      A " << spec::kAWidth << ", B " << spec::kBWidth << ", s1 "
              << spec::kS1Width << ", h1 " << spec::kH1Width << ", s2 " << spec::kS2Width << ", f "
              << spec::kFWidth << " bits\n";
    return 0;
  };
}

}  // namespace brdf::cli
