#include "sim/gates/gate_engine.hpp"

#include "sim/flow/asic.hpp"
#include "sim/gates/codegen.hpp"
#include "sim/util/fs.hpp"

namespace brdf::sim::gates {

const Library& osu018() {
  static const Library lib = parse_liberty(util::read_file(tradeoff::kOsu018Lib));
  return lib;
}

std::function<std::unique_ptr<RtlUnit>()> GateEngine::factory() const {
  std::shared_ptr<const GatePlugin> p = plugin;
  return [p] { return std::unique_ptr<RtlUnit>(p->make()); };
}

std::shared_ptr<const GateEngine> engine_from_json(
    const std::string& json, const arch::Config& a, NetlistKind kind, bool count_toggles,
    const std::function<void(const std::string&)>& progress) {
  auto e = std::make_shared<GateEngine>();
  e->isa = best_isa();
  e->kind = kind;
  e->netlist = read_yosys_json(json, a.top, kind == NetlistKind::kOsu018 ? &osu018() : nullptr);
  CodegenOptions o;
  o.cos_width = a.cos_width;
  o.count_toggles = count_toggles;
  // A counting plug-in runs the energy's short streams: compiled for compile time.
  e->plugin = load_gate_unit(generate_cpp(e->netlist, o), e->isa, !count_toggles, progress);
  return e;
}

std::shared_ptr<const GateEngine> gate_engine(
    const arch::Config& a, NetlistKind kind, bool count_toggles, const std::string& cache_dir,
    const std::function<void(const std::string&)>& progress) {
  if (progress) progress("yosys: the " + kind_name(kind) + " netlist of " + a.name);
  const Synthesis s = synthesise(a, kind, cache_dir);
  return engine_from_json(s.json, a, kind, count_toggles, progress);
}

}  // namespace brdf::sim::gates
