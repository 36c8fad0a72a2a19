#include "sim/scene/unit_lookup.hpp"

#include <stdexcept>
#include <utility>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/util/clock.hpp"

namespace brdf::scene {

const std::vector<std::string>& available_archs() {
  // Every architecture of the registry with a 16-bit input (the renderer quantises cos to
  // Q1.14), "paper" first.
  static const std::vector<std::string> archs = [] {
    std::vector<std::string> v;
    for (const auto& a : arch::all()) {
      if (a.cos_width == kCos.width) v.push_back(a.name);
    }
    return v;
  }();
  return archs;
}

bool is_arch(const std::string& name) {
  const arch::ArchInfo* a = arch::find(name);  // a manifest name or a knob spec
  return a != nullptr && a->cos_width == kCos.width;
}

namespace {

void check_arch(const std::string& arch) {
  if (!is_arch(arch)) throw std::invalid_argument("unknown architecture '" + arch + "'");
}

}  // namespace

std::vector<UnitResult> run_unit(const std::vector<sim::Vector>& in, Engine engine,
                                 const std::string& arch, UnitRunStats* stats) {
  check_arch(arch);
  sim::StreamStats st;
  auto out = sim::evaluate(arch, in, engine == Engine::kRtl, &st);
  if (stats) *stats = {in.size(), st.cycles, st.lanes};
  return out;
}

ResultCache::ResultCache(Engine engine, std::string arch)
    : engine_(engine), arch_(std::move(arch)) {
  check_arch(arch_);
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

std::vector<UnitResult> trace_unit(const std::vector<sim::Vector>& in, const std::string& arch,
                                   const std::string& fst_path, UnitRunStats* stats) {
  check_arch(arch);
  const auto unit = sim::make_rtl_unit(arch);
  unit->open_trace(fst_path, util::period_ps(util::kDefaultClockMhz));  // 10 ns a clock
  sim::StreamStats st;
  auto out = sim::run_in_order(*unit, in, &st);
  unit->close_trace();
  if (stats) *stats = {st.accepted, st.cycles, st.lanes};
  return out;
}

}  // namespace brdf::scene
