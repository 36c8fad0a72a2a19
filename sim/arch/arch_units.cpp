#include "sim/arch/arch_units.hpp"

#include <fstream>
#include <stdexcept>

#include "Vbrdf_cheb_unit.h"
#include "Vbrdf_e2l_unit.h"
#include "Vbrdf_lyon_unit.h"
#include "Vbrdf_pow_unit.h"
#include "Vbrdf_schlick_unit.h"
#include "Vbrdf_unit.h"
#include "sim/harness_impl.hpp"

namespace brdf::sim {
template class BasicHarness<Vbrdf_pow_unit>;
template class BasicHarness<Vbrdf_e2l_unit>;
template class BasicHarness<Vbrdf_lyon_unit>;
template class BasicHarness<Vbrdf_cheb_unit>;
template class BasicHarness<Vbrdf_schlick_unit>;
}  // namespace brdf::sim

namespace brdf::sim::arch_rtl {
namespace {

template <class Top>
class HarnessBlockUnit final : public BlockUnit {
 public:
  void run_block(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count,
                 UnitResult* out) override {
    h_.stream_fast(
        count, [&](std::uint64_t i) { return Vector{cos_lo + static_cast<std::int32_t>(i), n_code}; },
        [&](std::uint64_t i, const UnitResult& r) { out[i] = r; });
  }
  std::uint64_t cycles() const override { return h_.cycles(); }

 private:
  BasicHarness<Top> h_;
};

template <class Top>
std::vector<Delivered> stream_t(const std::vector<Vector>& in, const StreamOpts& opts,
                                StreamStats* stats) {
  BasicHarness<Top> h;
  std::vector<Delivered> out;
  for (const auto& d : h.stream(in, opts, stats)) out.push_back({d.index, d.result});
  return out;
}

std::invalid_argument unknown(const std::string& name) {
  return std::invalid_argument("unknown architecture '" + name + "' (known: " + arch::names() + ")");
}

}  // namespace

std::unique_ptr<BlockUnit> make_block_unit(const std::string& name) {
  if (name == "paper") return std::make_unique<HarnessBlockUnit<Vbrdf_unit>>();
  if (name == "pow-exact") return std::make_unique<HarnessBlockUnit<Vbrdf_pow_unit>>();
  if (name == "exp2log2") return std::make_unique<HarnessBlockUnit<Vbrdf_e2l_unit>>();
  if (name == "lyon") return std::make_unique<HarnessBlockUnit<Vbrdf_lyon_unit>>();
  if (name == "cheb-rom") return std::make_unique<HarnessBlockUnit<Vbrdf_cheb_unit>>();
  if (name == "schlick") return std::make_unique<HarnessBlockUnit<Vbrdf_schlick_unit>>();
  throw unknown(name);
}

std::vector<Delivered> stream(const std::string& name, const std::vector<Vector>& in,
                              const StreamOpts& opts, StreamStats* stats) {
  if (name == "paper") return stream_t<Vbrdf_unit>(in, opts, stats);
  if (name == "pow-exact") return stream_t<Vbrdf_pow_unit>(in, opts, stats);
  if (name == "exp2log2") return stream_t<Vbrdf_e2l_unit>(in, opts, stats);
  if (name == "lyon") return stream_t<Vbrdf_lyon_unit>(in, opts, stats);
  if (name == "cheb-rom") return stream_t<Vbrdf_cheb_unit>(in, opts, stats);
  if (name == "schlick") return stream_t<Vbrdf_schlick_unit>(in, opts, stats);
  throw unknown(name);
}

std::vector<std::string> rtl_files(const std::string& name) {
  const arch::ArchInfo* a = arch::find(name);
  if (a == nullptr) throw unknown(name);
  const std::string rtl = std::string(BRDF_RTL_DIR) + "/";
  const std::string list = name == "paper" ? rtl + "brdf.f" : rtl + "arch/" + a->top + ".f";
  std::ifstream f(list);
  if (!f) throw std::runtime_error("cannot read " + list);
  std::vector<std::string> files;
  for (std::string line; std::getline(f, line);) {
    if (!line.empty() && line[0] != '#' && line.size() > 3 &&
        line.compare(line.size() - 3, 3, ".sv") == 0) {
      files.push_back(rtl + line);
    }
  }
  return files;
}

void configure_sweep(const std::string& name, SweepConfig& cfg) {
  const arch::ArchInfo* a = arch::find(name);
  if (a == nullptr) throw unknown(name);
  if (name == "paper") return;
  cfg.golden_block = a->eval_block;
  cfg.make_unit = [name] { return make_block_unit(name); };
}

}  // namespace brdf::sim::arch_rtl
