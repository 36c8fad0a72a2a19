#include "sim/gates/gate_engine.hpp"

#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "sim/flow/asic.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/flow/yosys_chparam.hpp"
#include "sim/gates/codegen.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::gates {
namespace {

const char* const kGenericGates = "abc -g AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX";

// The script with OUT for its output stem; paths relative to the checkout.
std::string script(const tradeoff::ConfigRtl& rtl, const arch::ArchInfo& a, NetlistKind kind) {
  if (kind == NetlistKind::kOsu018) return tradeoff::osu_script(rtl, a);
  std::string s = "read_verilog -sv";
  for (const auto& f : rtl.files) s += " " + f;
  return s + "; " + yosys_chparam(a) + "synth -flatten -top " + a.top + "; " + kGenericGates +
         "; opt_clean -purge; tee -q -o OUT.stat stat; write_json OUT.json";
}

}  // namespace

std::string kind_name(NetlistKind k) { return k == NetlistKind::kGeneric ? "generic" : "osu018"; }

NetlistKind parse_netlist_kind(const std::string& text) {
  if (text == "generic") return NetlistKind::kGeneric;
  if (text == "osu018") return NetlistKind::kOsu018;
  throw std::invalid_argument("unknown netlist '" + text + "' (known: generic, osu018)");
}

const Library& osu018() {
  static const Library lib = parse_liberty(util::read_file(tradeoff::kOsu018Lib));
  return lib;
}

Synthesis synthesise(const arch::ArchInfo& a, NetlistKind kind, const std::string& cache_dir) {
  const tradeoff::ConfigRtl rtl = tradeoff::config_rtl_for_tools(a);
  const std::string s = script(rtl, a, kind);
  std::string key = tradeoff::tool_versions() + "\n" + rtl.text + s;
  if (kind == NetlistKind::kOsu018) key += util::read_file(tradeoff::kOsu018Lib);
  const std::string stem = cache_dir + "/gates-net/" + a.name + "-" + kind_name(kind) + "-" + util::hash_hex(key);
  const std::string last = stem + (kind == NetlistKind::kOsu018 ? ".v" : ".json");
  Synthesis out;
  out.cached = util::exists(last);
  if (!out.cached) {
    util::ensure_dir(cache_dir + "/gates-net");
    const std::string tmp = stem + "." + std::to_string(::getpid());
    util::write_file_atomic(tmp + ".constr", tradeoff::kAsicConstraints);
    write_sources(rtl.sources, tmp + ".rtl/rtl");
    const util::CmdResult r = util::run_cmd("cd " + util::shell_quote(tmp + ".rtl") + " && yosys -q -p " +
                                            util::shell_quote(tradeoff::with_out(s, tmp)) + " > " +
                                            util::shell_quote(tmp + ".log") + " 2>&1");
    if (r.exit_code() != 0) throw std::runtime_error("yosys failed on " + a.name + ": see " + tmp + ".log");
    // The last file renamed last: its presence says the set is complete.
    for (const char* ext : {".stat", ".json", ".v"}) {
      if (util::exists(tmp + ext)) util::replace_file(tmp + ext, stem + ext);
    }
    std::remove((tmp + ".constr").c_str());
    std::filesystem::remove_all(tmp + ".rtl");
    std::remove((tmp + ".log").c_str());
  }
  out.json = util::read_file(stem + ".json");
  out.stat = util::read_file(stem + ".stat");
  if (kind == NetlistKind::kOsu018) {
    out.verilog_path = stem + ".v";
    out.verilog = util::read_file(out.verilog_path);
  }
  return out;
}

std::function<std::unique_ptr<RtlUnit>()> GateEngine::factory() const {
  std::shared_ptr<const GatePlugin> p = plugin;
  return [p] { return std::unique_ptr<RtlUnit>(p->make()); };
}

std::shared_ptr<const GateEngine> engine_from_json(const std::string& json, const arch::ArchInfo& a,
                                                   NetlistKind kind, bool count_toggles,
                                                   const std::function<void(const std::string&)>& progress) {
  auto e = std::make_shared<GateEngine>();
  e->isa = best_isa();
  e->kind = kind;
  e->netlist = read_yosys_json(json, a.top, kind == NetlistKind::kOsu018 ? &osu018() : nullptr);
  CodegenOptions o;
  o.cos_width = a.cos_width;
  o.count_toggles = count_toggles;
  e->plugin = load_gate_unit(generate_cpp(e->netlist, o), e->isa, progress);
  return e;
}

std::shared_ptr<const GateEngine> gate_engine(const arch::ArchInfo& a, NetlistKind kind, bool count_toggles,
                                              const std::function<void(const std::string&)>& progress) {
  const std::string dir = util::cache_root();
  if (progress) progress("yosys: the " + kind_name(kind) + " netlist of " + a.name);
  const Synthesis s = synthesise(a, kind, dir);
  return engine_from_json(s.json, a, kind, count_toggles, progress);
}

}  // namespace brdf::sim::gates
