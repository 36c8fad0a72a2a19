#include "sim/flow/synthesis.hpp"

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <thread>

#include "sim/flow/asic.hpp"
#include "sim/flow/template.hpp"
#include "sim/flow/tradeoff_cache.hpp"
#include "sim/flow/tradeoff_tools.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::tradeoff {

std::string netlist_script(const std::vector<std::string>& files, const arch::Config& a,
                           NetlistKind kind, const std::string& out) {
  if (kind == NetlistKind::kOsu018) return osu_script(files, a, out);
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

namespace {

// One Yosys run into STEM.{ys,stat,json,v}; a failure's message into STEM.failed instead.
void run_yosys(const ConfigRtl& rtl, const arch::Config& a, NetlistKind kind,
               const std::string& stem) {
  // Per process and thread: the trade-off's pool and a second brdfsim may run at once.
  const std::string tmp =
      stem + "." + std::to_string(::getpid()) + "-" +
      std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id()) % 100000);
  util::write_file_atomic(tmp + ".constr", kAsicConstraints);
  write_sources(rtl.sources, tmp + ".rtl/rtl");
  write_script(tmp + ".ys", netlist_script(rtl.files, a, kind, tmp));
  const util::CmdResult r = util::run_cmd("cd " + util::shell_quote(tmp + ".rtl") + " && timeout " +
                                          std::to_string(kAsicTimeoutS) + " yosys -q -s " +
                                          util::shell_quote(tmp + ".ys") + " > " +
                                          util::shell_quote(tmp + ".log") + " 2>&1");
  std::filesystem::remove_all(tmp + ".rtl");
  std::remove((tmp + ".constr").c_str());
  if (r.exit_code() != 0) {
    const std::string why = r.exit_code() == kTimedOut
                                ? "the " + kind_name(kind) + " mapping of " + a.name +
                                      " did not finish in " + std::to_string(kAsicTimeoutS) + " s"
                                : "yosys failed on " + a.name + ": see " + stem + ".log";
    util::replace_file(tmp + ".ys", stem + ".ys");
    util::replace_file(tmp + ".log", stem + ".log");
    util::write_file_atomic(stem + ".failed", why);
    return;
  }
  // The script stays beside the netlist; the last file renamed last: its presence says the set
  // is complete.
  for (const char* ext : {".ys", ".stat", ".json", ".v"}) {
    if (util::exists(tmp + ext)) util::replace_file(tmp + ext, stem + ext);
  }
  std::remove((tmp + ".log").c_str());
  std::remove((stem + ".log").c_str());  // an earlier failure's
}

}  // namespace

Synthesis synthesise(const arch::Config& a, NetlistKind kind, const std::string& cache_dir) {
  const ConfigRtl rtl = config_rtl_for_tools(a);
  std::string key = tool_versions() + "\n" + rtl.text + netlist_script(rtl.files, a, kind, "OUT");
  if (kind == NetlistKind::kOsu018) key += util::read_file(kOsu018Lib);
  const std::string stem =
      cache_dir + "/gates-net/" + a.name + "-" + kind_name(kind) + "-" + util::hash_hex(key);
  const std::string last = stem + (kind == NetlistKind::kOsu018 ? ".v" : ".json");
  Synthesis out;
  out.cached = util::exists(last) || util::exists(stem + ".failed");
  if (!out.cached) {
    util::ensure_dir(cache_dir + "/gates-net");
    run_yosys(rtl, a, kind, stem);
  }
  if (util::exists(stem + ".failed")) throw std::runtime_error(util::read_file(stem + ".failed"));
  out.json = util::read_file(stem + ".json");
  out.stat = util::read_file(stem + ".stat");
  if (kind == NetlistKind::kOsu018) {
    out.verilog_path = stem + ".v";
    out.verilog = util::read_file(out.verilog_path);
  }
  return out;
}

}  // namespace brdf::sim::tradeoff
