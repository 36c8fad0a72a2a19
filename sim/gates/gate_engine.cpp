#include "sim/gates/gate_engine.hpp"

#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "sim/flow/asic.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/flow/template.hpp"
#include "sim/gates/codegen.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::gates {

std::string yosys_script(const std::vector<std::string>& files, const arch::Config& a,
                         NetlistKind kind, const std::string& out) {
  if (kind == NetlistKind::kOsu018) return tradeoff::osu_script(files, a, out);
  Fields f = rtl_fields(files, a);
  f.insert(f.end(), {{"OUT", out}, {"ABC", abc_script_option(a, false)}});
  return fill_template("gates_generic.ys", f);
}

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

Synthesis synthesise(const arch::Config& a, NetlistKind kind, const std::string& cache_dir) {
  const tradeoff::ConfigRtl rtl = tradeoff::config_rtl_for_tools(a);
  std::string key =
      tradeoff::tool_versions() + "\n" + rtl.text + yosys_script(rtl.files, a, kind, "OUT");
  if (kind == NetlistKind::kOsu018) key += util::read_file(tradeoff::kOsu018Lib);
  const std::string stem =
      cache_dir + "/gates-net/" + a.name + "-" + kind_name(kind) + "-" + util::hash_hex(key);
  const std::string last = stem + (kind == NetlistKind::kOsu018 ? ".v" : ".json");
  Synthesis out;
  out.cached = util::exists(last);
  if (!out.cached) {
    util::ensure_dir(cache_dir + "/gates-net");
    const std::string tmp = stem + "." + std::to_string(::getpid());
    util::write_file_atomic(tmp + ".constr", tradeoff::kAsicConstraints);
    write_sources(rtl.sources, tmp + ".rtl/rtl");
    write_script(tmp + ".ys", yosys_script(rtl.files, a, kind, tmp));
    const util::CmdResult r = util::run_cmd("cd " + util::shell_quote(tmp + ".rtl") +
                                            " && yosys -q -s " + util::shell_quote(tmp + ".ys") +
                                            " > " + util::shell_quote(tmp + ".log") + " 2>&1");
    if (r.exit_code() != 0)
      throw std::runtime_error("yosys failed on " + a.name + ": see " + tmp + ".log");
    // The script stays beside the netlist; the last file renamed last: its presence says the set
    // is complete.
    for (const char* ext : {".ys", ".stat", ".json", ".v"}) {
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
    const arch::Config& a, NetlistKind kind, bool count_toggles,
    const std::function<void(const std::string&)>& progress) {
  const std::string dir = util::cache_root();
  if (progress) progress("yosys: the " + kind_name(kind) + " netlist of " + a.name);
  const Synthesis s = synthesise(a, kind, dir);
  return engine_from_json(s.json, a, kind, count_toggles, progress);
}

}  // namespace brdf::sim::gates
