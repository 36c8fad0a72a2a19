// The Verilated brdf_unit of any configuration behind RtlUnit: its models are built on first use
// into the model cache (sim/models/model_cache.hpp) and loaded from there.
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/models/config_rtl.hpp"
#include "sim/models/model_cache.hpp"
#include "sim/sweep.hpp"
#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"

#ifndef BRDF_LANES
#error "BRDF_LANES: units in one lanes model (CMake)"
#endif

namespace brdf::sim {
namespace {

// The model `m` of configuration `a`: brdf_unit with the configuration's parameters, or
// BRDF_LANES of them behind sim/lanes/brdf_lanes.sv (no tracing: the bulk runs).
ModelRecipe recipe(const arch::Config& a, Model m) {
  const bool lanes = m == Model::kLanes;
  ModelRecipe r;
  r.label = a.name + (lanes ? " (lanes)" : "");
  r.top = lanes ? "brdf_lanes" : "brdf_unit";
  r.prefix = "V" + a.rtl_name + (lanes ? "_lanes" : "");
  r.sources = {rtl_waivers()};  // first: the waivers apply to the files after them
  for (SourceFile& f : config_rtl(a)) r.sources.push_back(std::move(f));
  if (lanes)
    r.sources.push_back(
        {"lanes/brdf_lanes.sv", util::read_file(rtl_dir() + "/../sim/lanes/brdf_lanes.sv")});
  for (const auto& [k, v] : a.params) r.args.push_back("-G" + k + "=" + std::to_string(v));
  if (lanes) r.args.push_back("-GLanes=" + std::to_string(BRDF_LANES));
  r.trace = !lanes;
  return r;
}

}  // namespace

std::string rtl_model_library(const arch::Config& a, Model model, unsigned jobs) {
  static std::mutex mu;
  static std::map<std::pair<std::string, Model>, std::string> built;  // this process's look-ups
  {
    const std::lock_guard<std::mutex> lock(mu);
    if (auto it = built.find({a.name, model}); it != built.end()) return it->second;
  }
  const std::string so =
      model_library(recipe(a, model), jobs);  // the cache's own lock serialises builds
  const std::lock_guard<std::mutex> lock(mu);
  return built[{a.name, model}] = so;
}

std::string sweep_build_id(const arch::Config& a, bool rtl) {
  std::string id = util::self_exe_hash();
  if (!rtl) return id;
  // Once per configuration: a checkpoint asks at every write, and the key reads the RTL.
  static std::mutex mu;
  static std::map<std::string, std::string> entries;
  const std::lock_guard<std::mutex> lock(mu);
  std::string& entry = entries[a.name];
  if (entry.empty())
    entry = std::filesystem::path(model_entry(recipe(a, Model::kLanes))).filename().string();
  return id + " " + entry;
}

std::unique_ptr<RtlUnit> make_rtl_unit(const arch::Config& a, Model model) {
  return load_unit(rtl_model_library(a, model), a.cos_width);
}

std::vector<UnitResult> run_in_order(RtlUnit& unit, const std::vector<Vector>& in,
                                     StreamStats* stats) {
  StreamStats st;
  const auto got = unit.stream(in, {}, &st);
  if (got.size() != in.size()) {
    throw std::runtime_error("RTL delivered " + std::to_string(got.size()) + " of " +
                             std::to_string(in.size()) + " results");
  }
  std::vector<UnitResult> out(in.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    if (got[k].index != k) throw std::runtime_error("RTL delivered results out of order");
    out[k] = got[k].result;
  }
  if (stats) *stats = st;
  return out;
}

std::vector<UnitResult> evaluate(const arch::Config& a, const std::vector<Vector>& in, bool rtl,
                                 StreamStats* stats) {
  std::vector<UnitResult> out(in.size());
  if (rtl) {
    const auto unit = make_rtl_unit(a, Model::kLanes);
    const std::uint64_t before = unit->cycles();
    if (!in.empty()) unit->run_full_rate(in.data(), in.size(), out.data());
    if (stats) *stats = {unit->cycles() - before, 0, in.size(), in.size(), 0, 0, unit->lanes()};
    return out;
  }
  for (std::size_t k = 0; k < in.size(); ++k) out[k] = a.eval(in[k].cos_code, in[k].n_code);
  if (stats) *stats = {0, 0, in.size(), in.size(), 0, 0, 1};
  return out;
}

std::vector<std::string> rtl_sources() { return rtl_paths(rtl_dir()); }

}  // namespace brdf::sim
