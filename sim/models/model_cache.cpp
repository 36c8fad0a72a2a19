#include "sim/models/model_cache.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/util/error.hpp"
#include "sim/util/fs.hpp"
#include "sim/util/hash.hpp"
#include "sim/util/parallel.hpp"
#include "sim/util/process.hpp"

#if !defined(BRDF_SOURCE_DIR) || !defined(BRDF_CXX) || !defined(BRDF_PLUGIN_FLAGS)
#error "BRDF_SOURCE_DIR, BRDF_CXX and BRDF_PLUGIN_FLAGS come from CMake (sim/models/CMakeLists.txt)"
#endif

namespace brdf::sim {
namespace fs = std::filesystem;
namespace {

const std::string kPlugin = "sim/models/unit_plugin.cpp";
// Verilator's runtime: compiled once per cache into a static archive every model links.
const char* const kRuntime[] = {"verilated.cpp", "verilated_threads.cpp", "verilated_fst_c.cpp"};
const std::string kDefines =
    "-DVM_COVERAGE=0 -DVM_SC=0 -DVM_TRACE=1 -DVM_TRACE_VCD=0 -DVM_TRACE_FST=1";

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// What the build needs, checked once: the tool versions that enter every key.
struct Toolchain {
  std::string verilator, cxx, include, ccache;
};
const Toolchain& toolchain(const std::string& label) {
  static std::once_flag once;
  static Toolchain t;
  static std::string missing;
  std::call_once(once, [] {
    auto have = [](const std::string& tool) {
      return util::run_cmd("command -v " + tool + " >/dev/null 2>&1").status == 0;
    };
    if (!have("verilator"))
      missing = "Verilator (the Debian package verilator), which is not on PATH";
    else if (!have("make"))
      missing = "make, which is not on PATH";
    else if (!have(util::shell_quote(BRDF_CXX)))
      missing = std::string("the C++ compiler ") + BRDF_CXX;
    if (!missing.empty()) return;
    t.verilator = first_line(util::run_cmd("verilator --version").out);
    t.cxx = first_line(util::run_cmd(util::shell_quote(BRDF_CXX) + " --version").out);
    t.include = first_line(util::run_cmd("verilator --getenv VERILATOR_ROOT").out) + "/include";
    if (have("ccache")) t.ccache = "ccache ";
  });
  if (!missing.empty()) {
    throw InputError("building the RTL model " + label + " needs " + missing +
                     "; install it (scripts/install-deps.sh) or use --engine golden");
  }
  return t;
}

// The project files `path` includes with "..." (resolved against the source root), recursively.
void project_includes(const std::string& path, std::set<std::string>& seen) {
  if (!seen.insert(path).second) return;
  std::istringstream in(util::read_file(std::string(BRDF_SOURCE_DIR) + "/" + path));
  const std::string dir = fs::path(path).parent_path().string();
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#include \"", 0) != 0) continue;
    const std::string inc = line.substr(10, line.find('"', 10) - 10);
    for (const std::string& cand : {inc, dir + "/" + inc}) {
      if (util::exists(std::string(BRDF_SOURCE_DIR) + "/" + cand)) {
        project_includes(cand, seen);
        break;
      }
    }  // not found: a Verilator or Verilated header
  }
}

// The harness sources compiled into every model, as one text for the key.
const std::string& harness_text() {
  static const std::string text = [] {
    std::set<std::string> files;
    project_includes(kPlugin, files);
    std::string t;
    for (const std::string& f : files)
      t += f + " " + util::hash_hex(util::read_file(std::string(BRDF_SOURCE_DIR) + "/" + f)) + "\n";
    return t;
  }();
  return text;
}

std::string compile_flags() {
  return std::string("-std=c++17 -O2 -fPIC -fvisibility=hidden ") + BRDF_PLUGIN_FLAGS;
}

std::string verilator_args(const ModelRecipe& r) {
  std::string s = "--cc --x-assign fast --x-initial fast --noassert -Wno-fatal --top-module " +
                  r.top + " --prefix " + r.prefix + (r.trace ? " --trace-fst" : "");
  for (const std::string& a : r.args) s += " " + util::shell_quote(a);
  return s;
}

// Holds an exclusive lock on `path` for the object's life.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) throw InputError("cannot lock " + path);
  }
  ~FileLock() { ::close(fd_); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

// <cache>/runtime-<key>/libverilated.a, built once.
std::string runtime_archive(const Toolchain& t) {
  const std::string key =
      util::hash_hex(t.verilator + "\n" + t.cxx + "\n" + compile_flags() + kDefines);
  const std::string dir = model_cache_dir() + "/runtime-" + key;
  const std::string lib = dir + "/libverilated.a";
  const FileLock lock(dir + ".lock");
  if (util::exists(lib)) return lib;
  util::ensure_dir(dir);
  std::string cmd, objs;
  for (const char* src : kRuntime) {
    const std::string obj = dir + "/" + src + ".o";
    cmd += t.ccache + util::shell_quote(BRDF_CXX) + " " + compile_flags() + " " + kDefines + " -I" +
           t.include + " -I" + t.include + "/vltstd -c " + t.include + "/" + src + " -o " + obj +
           " & ";
    objs += " " + obj;
  }
  util::run_or_throw(
      "compiling Verilator's runtime",
      cmd + "wait && ar rcs " + lib + ".tmp" + objs + " && mv " + lib + ".tmp " + lib,
      dir + "/build.log");
  return lib;
}

// Builds the entry for `r` into `tmp`: sources, Verilator, the plug-in.
void build_entry(const ModelRecipe& r, const Toolchain& t, const std::string& tmp,
                 const std::string& key_text, unsigned jobs) {
  write_sources(r.sources, tmp + "/rtl");
  // Relative to the entry, so no entry's path reaches the generated C++ (ccache then hits
  // across entries whose Verilated code is the same).
  std::string list;
  for (const SourceFile& f : r.sources) list += " " + util::shell_quote("rtl/" + f.path);
  const std::string obj = tmp + "/obj";
  const std::string cache = t.ccache.empty() ? "" : " OBJCACHE=ccache";
  util::run_or_throw(
      "verilating " + r.label,
      "cd " + util::shell_quote(tmp) + " && CCACHE_BASEDIR=" + util::shell_quote(tmp) +
          " verilator " + verilator_args(r) +
          " --Mdir obj -CFLAGS -fPIC -CFLAGS -fvisibility=hidden --build -j " +
          std::to_string(jobs) + " -MAKEFLAGS " +
          util::shell_quote("OPT_FAST=-O3 OPT_SLOW=-O1 OPT_GLOBAL=-O2" + cache) + list,
      tmp + "/verilator.log");
  const std::string lib = runtime_archive(t);
  // Hidden and -Bsymbolic: each model's Verilator runtime and classes stay apart from the others'.
  util::run_or_throw("compiling the harness of " + r.label,
                     t.ccache + util::shell_quote(BRDF_CXX) + " " + compile_flags() +
                         " -shared -Wl,-Bsymbolic " + kDefines + " -DBRDF_TOP=" + r.prefix +
                         " -DBRDF_TOP_HEADER='\"" + r.prefix + ".h\"' -I" + obj + " -I" +
                         t.include + " -I" + t.include + "/vltstd -I" + BRDF_SOURCE_DIR + " -o " +
                         tmp + "/model.so " + BRDF_SOURCE_DIR + "/" + kPlugin + " " + obj + "/" +
                         r.prefix + "__ALL.a " + lib + " -lz -pthread",
                     tmp + "/plugin.log");
  fs::remove_all(obj);  // the shared object holds everything; the logs stay
  util::write_file_atomic(tmp + "/key.txt", key_text);
}

// Everything that decides the entry's bits, as one readable text (kept as key.txt).
std::string key_text(const ModelRecipe& r, const Toolchain& t) {
  std::string k = "brdfsim model 1\n" + t.verilator + "\n" + t.cxx + "\n" + compile_flags() + "\n" +
                  verilator_args(r) + "\n" + harness_text();
  for (const SourceFile& s : r.sources) k += s.path + " " + util::hash_hex(s.text) + "\n";
  return k;
}

std::string entry_of(const ModelRecipe& r, const std::string& key) {
  return model_cache_dir() + "/" + r.prefix + "-" + util::hash_hex(key);
}

}  // namespace

std::string model_cache_dir() { return util::cache_root() + "/models"; }

std::string model_entry(const ModelRecipe& r) {
  return entry_of(r, key_text(r, toolchain(r.label)));
}

std::string cached_object(const std::string& entry, const std::string& what,
                          const std::function<void(const std::string& tmp)>& build) {
  const std::string so = entry + "/model.so";
  if (util::exists(so)) return so;
  util::ensure_dir(fs::path(entry).parent_path().string());
  const FileLock lock(entry + ".lock");
  if (util::exists(so)) return so;  // built by another process while this one waited
  std::fprintf(stderr, "brdfsim: building %s (once; cached in %s)\n", what.c_str(), entry.c_str());
  const auto start = std::chrono::steady_clock::now();
  const std::string tmp = entry + ".tmp" + std::to_string(::getpid());
  fs::remove_all(tmp);
  util::ensure_dir(tmp);
  try {
    build(tmp);
  } catch (...) {
    std::fprintf(stderr, "brdfsim: the build of %s failed; its logs stay in %s\n", what.c_str(),
                 tmp.c_str());
    throw;
  }
  fs::remove_all(entry);  // what a deleted model.so left
  fs::rename(tmp, entry);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  std::fprintf(stderr, "brdfsim: built %s in %.1f s\n", what.c_str(), took.count());
  return so;
}

void* load_symbol(const std::string& so, const std::string& name) {
  static std::mutex mu;
  static std::map<std::pair<std::string, std::string>, void*>
      loaded;  // kept loaded: units outlive callers
  const std::lock_guard<std::mutex> lock(mu);
  void*& slot = loaded[{so, name}];
  if (slot == nullptr) {
    void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) throw std::runtime_error("cannot load " + so + ": " + dlerror());
    slot = dlsym(h, name.c_str());
    if (slot == nullptr) throw std::runtime_error(so + " has no " + name);
  }
  return slot;
}

std::string model_library(const ModelRecipe& r, unsigned jobs) {
  const Toolchain& t = toolchain(r.label);
  const std::string key = key_text(r, t);
  return cached_object(
      entry_of(r, key), "the RTL model " + r.label + " (Verilator and C++)",
      [&](const std::string& tmp) { build_entry(r, t, tmp, key, util::thread_count(jobs)); });
}

std::unique_ptr<RtlUnit> load_unit(const std::string& so, int cos_width, int mutsel) {
  using Make = RtlUnit* (*)(int, int);
  const auto make = reinterpret_cast<Make>(load_symbol(so, "brdf_make_unit"));
  return std::unique_ptr<RtlUnit>(make(cos_width, mutsel));
}

}  // namespace brdf::sim
