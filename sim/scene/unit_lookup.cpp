#include "sim/scene/unit_lookup.hpp"

#include <stdexcept>

#include "model/arch.hpp"
#include "sim/arch/arch_units.hpp"
#include "sim/harness.hpp"

namespace brdf::scene {

const std::vector<std::string>& available_archs() {
  // Every architecture of the trade-off registry with brdf_unit's 16-bit input (the renderer
  // quantises cos to Q1.14), "paper" (brdf_unit) first.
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

std::vector<UnitResult> stream_rtl(sim::UnitHarness& unit, const std::vector<sim::Vector>& in,
                                   UnitRunStats* stats) {
  sim::StreamStats st;
  const auto got = unit.stream(in, {}, &st);
  if (got.size() != in.size())
    throw std::runtime_error("RTL delivered " + std::to_string(got.size()) + " of " +
                             std::to_string(in.size()) + " results");
  std::vector<UnitResult> out(in.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    if (got[k].index != k) throw std::runtime_error("RTL delivered results out of order");
    out[k] = got[k].result;
  }
  if (stats) *stats = {st.accepted, st.cycles};
  return out;
}

}  // namespace

std::vector<UnitResult> run_unit(const std::vector<sim::Vector>& in, Engine engine,
                                 const std::string& arch, UnitRunStats* stats) {
  check_arch(arch);
  if (engine == Engine::kRtl && arch == "paper") {
    sim::UnitHarness unit;
    return stream_rtl(unit, in, stats);
  }
  std::vector<UnitResult> out(in.size());
  if (engine == Engine::kRtl) {
    sim::StreamStats st;
    const auto got = sim::arch_rtl::stream(arch, in, {}, &st);
    if (got.size() != in.size())
      throw std::runtime_error(arch + " RTL delivered " + std::to_string(got.size()) + " of " +
                               std::to_string(in.size()) + " results");
    for (std::size_t k = 0; k < got.size(); ++k) {
      if (got[k].index != k) throw std::runtime_error(arch + " RTL delivered results out of order");
      out[k] = got[k].result;
    }
    if (stats) *stats = {st.accepted, st.cycles};
    return out;
  }
  const arch::VectorEval golden = arch::find(arch)->eval;
  for (std::size_t k = 0; k < in.size(); ++k) out[k] = golden(in[k].cos_code, in[k].n_code);
  if (stats) *stats = {in.size(), 0};
  return out;
}

std::vector<UnitResult> trace_unit(const std::vector<sim::Vector>& in, const std::string& arch,
                                   const std::string& fst_path, UnitRunStats* stats) {
  check_arch(arch);
  if (arch != "paper") {
    throw std::invalid_argument("--trace-pixel traces the paper unit only, not '" + arch + "'");
  }
  sim::UnitHarness unit;
  unit.open_trace(fst_path);
  auto out = stream_rtl(unit, in, stats);
  unit.close_trace();
  return out;
}

}  // namespace brdf::scene
