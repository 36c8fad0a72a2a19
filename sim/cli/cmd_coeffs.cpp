// brdfsim coeffs: b(n), the exact eq. 3.5 parabola and the paper's fit, per n.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "model/coeff_table.hpp"
#include "model/formats.hpp"
#include "sim/cli/command.hpp"

namespace brdf::cli {
namespace {

nlohmann::ordered_json quad_json(const Quadratic& q) {
  return {{"A", q.A}, {"B", q.B}, {"C", q.C}};
}

}  // namespace

Runner add_coeffs(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "coeffs",
      "Per n: b(n) (largest bound with the eq. 3.5 parabola within the target relative error), "
      "the exact eq. 3.5 A B C, the paper's fitted A B C, and each one's max relative error "
      "inside [0, b]");
  struct Opts {
    std::vector<int> n;
    bool all = false, json = false;
    double target = 0.02;
  };
  auto o = std::make_shared<Opts>();
  auto* n_opt = sub->add_option("--n", o->n, "Exponent(s), 1..10000 (the unit's range is 1..1000)")
                    ->check(CLI::Range(1, 10000));
  auto* all_opt = sub->add_flag("--all", o->all, "Every n of the unit, 1..1000");
  n_opt->excludes(all_opt);
  sub->add_flag("--json", o->json, "Print a JSON list instead of a table");
  sub->add_option("--target", o->target, "Target relative error for b(n)")
      ->check(CLI::Range(1e-6, 0.5))
      ->capture_default_str();
  return [o] {
    std::vector<int> ns = o->n;
    if (o->all) {
      for (int n = kNMin; n <= kNMax; ++n) ns.push_back(n);
    }
    if (ns.empty()) throw InputError("coeffs: give --n N (repeatable) or --all");
    if (ns.size() > 50) std::cerr << "coeffs: solving b(n) for " << ns.size() << " n...\n";
    const auto rows = coeff_table(ns, o->target);
    if (o->json) {
      nlohmann::ordered_json j = nlohmann::ordered_json::array();
      for (const auto& r : rows) {
        j.push_back({{"n", r.n},
                     {"b", r.b},
                     {"cheb", quad_json(r.cheb)},
                     {"paper", quad_json(r.paper)},
                     {"cheb_max_rel", r.cheb_max_rel},
                     {"paper_max_rel", r.paper_max_rel},
                     {"target", o->target}});
      }
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::printf("%6s %9s | %11s %9s %8s %8s | %11s %9s %5s %8s\n", "n", "b(rad)", "cheb A", "B",
                "C", "max rel", "paper A", "B", "C", "max rel");
    for (const auto& r : rows) {
      std::printf("%6d %9.6f | %11.4f %9.4f %8.5f %7.3f%% | %11.4f %9.4f %5.2f %7.2f%%\n", r.n, r.b,
                  r.cheb.A, r.cheb.B, r.cheb.C, 100 * r.cheb_max_rel, r.paper.A, r.paper.B,
                  r.paper.C, 100 * r.paper_max_rel);
    }
    return 0;
  };
}

}  // namespace brdf::cli
