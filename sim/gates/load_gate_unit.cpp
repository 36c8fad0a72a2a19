#include "sim/gates/load_gate_unit.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/process.hpp"

namespace brdf::sim::gates {
namespace {

// The headers the generated source includes, as the cache key must see them.
std::string runtime_text() {
  std::string t;
  for (const char* f : {"sim/gates/gate_runtime.hpp", "sim/gates/gate_unit.hpp", "sim/harness.hpp", "sim/vector.hpp",
                        "model/shell.hpp", "model/golden.hpp", "model/fixed.hpp", "model/formats.hpp"}) {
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

GatePlugin::GatePlugin(const std::string& so) : handle_(dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL)) {
  if (handle_ == nullptr) throw std::runtime_error(std::string("cannot load ") + so + ": " + dlerror());
  make_ = reinterpret_cast<GateUnit* (*)()>(dlsym(handle_, "brdf_make_gate_unit"));
  if (make_ == nullptr) throw std::runtime_error(so + " has no brdf_make_gate_unit");
}

GatePlugin::~GatePlugin() { dlclose(handle_); }

std::unique_ptr<GateUnit> GatePlugin::make() const { return std::unique_ptr<GateUnit>(make_()); }

std::shared_ptr<const GatePlugin> load_gate_unit(const std::string& source, const Isa& isa,
                                                 const std::string& cache_dir,
                                                 const std::function<void(const std::string&)>& progress) {
  // Hidden and -Bsymbolic: the plug-in's inline copies stay apart from brdfsim's own.
  const std::string flags = "-std=c++17 -O2 -fPIC -shared -fvisibility=hidden -Wl,-Bsymbolic " + isa.flags;
  const std::string dir = cache_dir + "/gates";
  const std::string so = dir + "/" + util::hash_hex(std::string(BRDF_CXX) + "\n" + flags + "\n" + runtime_text() + source) + ".so";
  if (!util::exists(so)) {
    util::ensure_dir(dir);
    const std::string tmp = so + "." + std::to_string(::getpid());
    util::write_file_atomic(tmp + ".cpp", source);
    if (progress) progress("compiling the gate netlist for " + isa.name + " (" + std::to_string(source.size() / 1024) + " kB of C++)");
    const util::CmdResult r = util::run_cmd(std::string(BRDF_CXX) + " " + flags + " -I" + BRDF_SOURCE_DIR + " -o " +
                                            util::shell_quote(tmp) + " " + util::shell_quote(tmp + ".cpp") + " > " +
                                            util::shell_quote(tmp + ".log") + " 2>&1");
    if (r.exit_code() != 0) throw std::runtime_error("compiling the gate plug-in failed: see " + tmp + ".log");
    util::replace_file(tmp, so);
    std::remove((tmp + ".cpp").c_str());
    std::remove((tmp + ".log").c_str());
  }
  return std::make_shared<const GatePlugin>(so);
}

}  // namespace brdf::sim::gates
