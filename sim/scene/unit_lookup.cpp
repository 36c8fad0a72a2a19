#include "sim/scene/unit_lookup.hpp"

#include <stdexcept>

#include "model/arch.hpp"
#include "sim/harness.hpp"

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
  for (const auto& a : available_archs()) {
    if (a == name) return true;
  }
  return false;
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
  if (stats) *stats = {in.size(), st.cycles};
  return out;
}

std::vector<UnitResult> trace_unit(const std::vector<sim::Vector>& in, const std::string& arch,
                                   const std::string& fst_path, UnitRunStats* stats) {
  check_arch(arch);
  const auto unit = sim::make_rtl_unit(arch);
  unit->open_trace(fst_path);
  sim::StreamStats st;
  auto out = sim::run_in_order(*unit, in, &st);
  unit->close_trace();
  if (stats) *stats = {st.accepted, st.cycles};
  return out;
}

}  // namespace brdf::scene
