#include "sim/scene/unit_lookup.hpp"

#include <stdexcept>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/util/clock.hpp"

namespace brdf::scene {

const std::vector<const arch::Config*>& available_archs() {
  static const std::vector<const arch::Config*> archs = [] {
    std::vector<const arch::Config*> v;
    for (const auto& a : arch::all()) {
      if (renders(a)) v.push_back(&a);
    }
    return v;
  }();
  return archs;
}

// The renderer quantises cos to Q1.14, the contract of brdf_unit's default input.
bool renders(const arch::Config& a) { return a.cos_width == kCos.width; }

void check_renders(const arch::Config& a) {
  if (!renders(a)) {
    throw std::invalid_argument("architecture " + a.name + " takes " + std::to_string(a.cos_width) +
                                "-bit cos codes; the scene feeds 16-bit Q1.14 codes");
  }
}

std::vector<UnitResult> run_unit(const std::vector<sim::Vector>& in, Engine engine,
                                 const arch::Config& arch, UnitRunStats* stats) {
  sim::StreamStats st;
  auto out = sim::evaluate(arch, in, engine == Engine::kRtl, &st);
  if (stats) *stats = {in.size(), st.cycles, st.lanes};
  return out;
}

ResultCache::ResultCache(Engine engine, const arch::Config& arch) : engine_(engine), arch_(arch) {
  check_renders(arch_);
}

std::vector<UnitResult> ResultCache::lookup(const std::vector<sim::Vector>& distinct,
                                            UnitRunStats* stats, std::uint64_t* fresh) {
  std::vector<sim::Vector> missing;
  for (const auto& v : distinct) {
    if (!known_.count(input_key(v.cos_code, v.n_code))) missing.push_back(v);
  }
  const std::vector<UnitResult> got =
      missing.empty() ? std::vector<UnitResult>() : run_unit(missing, engine_, arch_, stats);
  if (missing.empty() && stats) *stats = {};
  for (std::size_t k = 0; k < missing.size(); ++k)
    known_.emplace(input_key(missing[k].cos_code, missing[k].n_code), got[k]);
  if (fresh) *fresh = missing.size();
  std::vector<UnitResult> out;
  out.reserve(distinct.size());
  for (const auto& v : distinct) out.push_back(known_.at(input_key(v.cos_code, v.n_code)));
  return out;
}

std::vector<UnitResult> trace_unit(const std::vector<sim::Vector>& in, const arch::Config& arch,
                                   const std::string& fst_path, UnitRunStats* stats) {
  check_renders(arch);
  const auto unit = sim::make_rtl_unit(arch);
  unit->open_trace(fst_path, util::period_ps(util::kDefaultClockMhz));  // 10 ns a clock
  sim::StreamStats st;
  auto out = sim::run_in_order(*unit, in, &st);
  unit->close_trace();
  if (stats) *stats = {st.accepted, st.cycles, st.lanes};
  return out;
}

}  // namespace brdf::scene
