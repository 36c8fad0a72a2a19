#include "sim/gates/load_gate_unit.hpp"

#include <cstdlib>
#include <stdexcept>

#include "sim/models/model_cache.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::gates {
namespace {

// The headers the generated source includes, as the cache key must see them.
std::string runtime_text() {
  std::string t;
  for (const char* f : {"sim/gates/gate_runtime.hpp", "sim/gates/gate_unit.hpp", "sim/harness.hpp",
                        "sim/vector.hpp", "model/shell.hpp", "model/golden.hpp", "model/fixed.hpp",
                        "model/formats.hpp"}) {
    t += std::string(f) + "\n" + util::read_file(std::string(BRDF_SOURCE_DIR) + "/" + f) + "\n";
  }
  return t;
}

}  // namespace

Isa best_isa() {
  const char* env = std::getenv("BRDF_GATE_ISA");
  const std::string want = env != nullptr ? env : "";
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                      __builtin_cpu_supports("avx512vpopcntdq");
  if (avx512 && (want.empty() || want == "avx512")) {
    return {"AVX-512", 512, "-DBRDF_GATE_BYTES=64 -mavx512f -mavx512bw -mavx512vpopcntdq"};
  }
  if (__builtin_cpu_supports("avx2") && (want.empty() || want == "avx512" || want == "avx2")) {
    return {"AVX2", 256, "-DBRDF_GATE_BYTES=32 -mavx2"};
  }
  return {"64-bit", 64, "-DBRDF_GATE_BYTES=8"};
}

GatePlugin::GatePlugin(const std::string& so)
    : make_(reinterpret_cast<GateUnit* (*)()>(load_symbol(so, "brdf_make_gate_unit"))) {}

std::unique_ptr<GateUnit> GatePlugin::make() const { return std::unique_ptr<GateUnit>(make_()); }

std::shared_ptr<const GatePlugin> load_gate_unit(
    const std::string& source, const Isa& isa, bool optimise,
    const std::function<void(const std::string&)>& progress) {
  // Hidden and -Bsymbolic: the plug-in's inline copies stay apart from brdfsim's own.
  const std::string flags = std::string("-std=c++17 ") + (optimise ? "-O2" : "-O0") +
                            " -fPIC -shared -fvisibility=hidden -Wl,-Bsymbolic " + isa.flags;
  const std::string entry =
      model_cache_dir() + "/gates-" +
      util::hash_hex(std::string(BRDF_CXX) + "\n" + flags + "\n" + runtime_text() + source);
  const std::string what = "the gate netlist for " + isa.name + " (" +
                           std::to_string(source.size() / 1024) + " kB of C++)";
  if (progress && !util::exists(entry + "/model.so")) progress("compiling " + what);
  const std::string so = cached_object(entry, what, [&](const std::string& tmp) {
    util::write_file_atomic(tmp + "/gates.cpp", source);
    util::run_or_throw("compiling the gate plug-in",
                       std::string(BRDF_CXX) + " " + flags + " -I" + BRDF_SOURCE_DIR + " -o " +
                           util::shell_quote(tmp + "/model.so") + " " +
                           util::shell_quote(tmp + "/gates.cpp"),
                       tmp + "/compile.log");
  });
  return std::make_shared<const GatePlugin>(so);
}

}  // namespace brdf::sim::gates
