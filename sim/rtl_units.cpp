// The Verilated brdf_unit of every configuration of model/arch_manifest.def, behind RtlUnit:
// sim/verilate.cmake writes the list of classes (brdf_tops.inc) and their headers.
#include <stdexcept>

#include "brdf_tops_includes.inc"
#include "model/arch.hpp"
#include "model/gen/generated.hpp"
#include "sim/harness.hpp"
#include "sim/harness_impl.hpp"

namespace brdf::sim {
namespace {

struct TopEntry {
  const char* arch;
  std::unique_ptr<RtlUnit> (*make)(int cos_width);
  std::unique_ptr<RtlUnit> (*make_lanes)(int cos_width);
};
template <class Top>
std::unique_ptr<RtlUnit> make_t(int cos_width) {
  return std::make_unique<BasicHarness<Top>>(cos_width);
}
const TopEntry kTops[] = {
#define BRDF_TOP(arch, cls, lanes) TopEntry{arch, &make_t<cls>, &make_t<lanes>},
#include "brdf_tops.inc"
#undef BRDF_TOP
};

const arch::ArchInfo& known(const std::string& name) {
  const arch::ArchInfo* a = arch::find(name);
  if (a == nullptr) throw std::invalid_argument("unknown architecture '" + name + "' (known: " + arch::names() + ")");
  return *a;
}

}  // namespace

std::unique_ptr<RtlUnit> make_rtl_unit(const std::string& arch_name, Model model) {
  const arch::ArchInfo* a = &known(arch_name);
  for (const TopEntry& t : kTops) {
    if (arch_name == t.arch) return (model == Model::kLanes ? t.make_lanes : t.make)(a->cos_width);
  }
  throw std::logic_error("architecture '" + arch_name + "': no Verilated model (sim/verilate.cmake)");
}

std::vector<std::string> rtl_archs() {
  std::vector<std::string> v;
  for (const arch::ArchInfo& a : arch::all()) {
    for (const TopEntry& t : kTops) {
      if (a.name == t.arch) v.push_back(a.name);
    }
  }
  return v;
}

std::vector<UnitResult> run_in_order(RtlUnit& unit, const std::vector<Vector>& in, StreamStats* stats) {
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

std::vector<UnitResult> evaluate(const std::string& arch_name, const std::vector<Vector>& in, bool rtl,
                                 StreamStats* stats) {
  std::vector<UnitResult> out(in.size());
  if (rtl) {
    const auto unit = make_rtl_unit(arch_name, Model::kLanes);
    const std::uint64_t before = unit->cycles();
    if (!in.empty()) unit->run_full_rate(in.data(), in.size(), out.data());
    if (stats) *stats = {unit->cycles() - before, 0, in.size(), in.size(), 0, 0, unit->lanes()};
    return out;
  }
  const arch::ArchInfo* a = &known(arch_name);
  for (std::size_t k = 0; k < in.size(); ++k) out[k] = a->eval(in[k].cos_code, in[k].n_code);
  if (stats) *stats = {0, 0, in.size(), in.size(), 0, 0, 1};
  return out;
}

std::vector<std::string> rtl_sources() {
  const std::string root = std::string(BRDF_RTL_DIR) + "/..";
  std::vector<std::string> files = gen::rtl_file_list(root);
  if (files.empty()) throw std::runtime_error("cannot read " + root + "/rtl/brdf.f");
  for (auto& f : files) f = root + "/" + f;
  return files;
}

}  // namespace brdf::sim
