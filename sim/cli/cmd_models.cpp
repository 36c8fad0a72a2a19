// brdfsim models: builds configurations' Verilated models into the model cache ahead of use (the
// CMake targets model-<name> and models run it); every other command builds what it needs itself.
#include <iostream>

#include "model/arch.hpp"
#include "sim/cli/command.hpp"
#include "sim/harness.hpp"
#include "sim/models/model_cache.hpp"
#include "sim/util/parallel.hpp"

namespace brdf::cli {

Runner add_models(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "models",
      "Builds the Verilated models of configurations into the model cache (" +
          sim::model_cache_dir() +
          "; $XDG_CACHE_HOME/brdfsim/models when set) and prints where each is. Every command "
          "builds the model it needs on first use; this does it ahead of time.");
  auto archs = std::make_shared<std::string>("all");
  auto which = std::make_shared<std::string>("both");
  auto jobs = std::make_shared<unsigned>(1);
  add_arch_option(sub, *archs, "Comma-separated configurations, or all (every one of the manifest)")
      ->capture_default_str();
  sub->add_option("--model", *which,
                  "single (the unit, with tracing), lanes (the bulk-run model) or both")
      ->check(CLI::IsMember({"single", "lanes", "both"}))
      ->capture_default_str();
  sub->add_option("--jobs", *jobs, "Models built at once (each with its share of the cores)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  return [archs, which, jobs] {
    std::vector<const arch::Config*> configs;
    if (*archs == "all") {
      for (const arch::Config& a : arch::all()) configs.push_back(&a);
    } else {
      for (const std::string& n : arch_list(*archs)) configs.push_back(&arch_option(n));
    }
    if (configs.empty()) throw InputError("--arch '" + *archs + "' names no configuration");
    std::vector<std::pair<const arch::Config*, sim::Model>> todo;
    for (const arch::Config* n : configs) {
      for (const sim::Model m : {sim::Model::kSingle, sim::Model::kLanes}) {
        if (*which == "both" || (*which == "lanes") == (m == sim::Model::kLanes))
          todo.emplace_back(n, m);
      }
    }
    std::vector<std::string> paths(todo.size());
    const unsigned each = std::max(1u, util::thread_count(0) / *jobs);
    util::parallel_for(todo.size(), *jobs, [&](std::size_t k) {
      paths[k] = sim::rtl_model_library(*todo[k].first, todo[k].second, each);
    });
    for (std::size_t k = 0; k < todo.size(); ++k) {
      std::cout << todo[k].first->name
                << (todo[k].second == sim::Model::kLanes ? " lanes  " : " single ") << paths[k]
                << "\n";
    }
    return 0;
  };
}

}  // namespace brdf::cli
