// The model cache: every Verilated model brdfsim runs (a configuration's unit, its lanes model,
// a mutant netlist) is built on first use into a shared object under the cache and loaded with
// dlopen; nothing Verilated is linked into brdfsim. An entry is keyed by everything that decides
// its bits and its code: the source texts, the top, the Verilator arguments, the harness sources
// (sim/models/unit_plugin.cpp and what it includes), the Verilator and compiler versions and the
// compile flags. A second use of the same key loads the finished entry at once.
//
// Entries are built in a temporary folder and renamed into place, under a lock file, so two
// processes asking for the same model build it once and a killed build leaves nothing behind.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/harness.hpp"
#include "sim/models/config_rtl.hpp"

namespace brdf::sim {

/// What one Verilated model is built from.
struct ModelRecipe {
  std::string label;                ///< for progress and errors: "paper (lanes)"
  std::string top;                  ///< top module
  std::string prefix;               ///< the Verilated class, "Vbrdf_unit"
  std::vector<SourceFile> sources;  ///< in compile order (.sv, .v, .vlt), written into the entry
  std::vector<std::string> args;    ///< further Verilator arguments: -G..., -Wno-...
  bool trace = true;                ///< FST tracing compiled in (off until opened)
};

/// The cache folder: <cache root>/models (util::cache_root()).
std::string model_cache_dir();

/// The folder of `r`'s entry: <cache>/models/<prefix>-<key hash> (nothing is built).
std::string model_entry(const ModelRecipe& r);

/// The entry's shared object, built first when missing (a progress line on stderr), with `jobs`
/// compiles at once (0: one per core). Throws
/// InputError naming what is missing when Verilator, make or the compiler is not installed, and
/// std::runtime_error naming the log when a build fails.
std::string model_library(const ModelRecipe& r, unsigned jobs = 0);

/// The shared object ENTRY/model.so of cache entry folder `entry`, made first when missing by
/// build(tmp) into a temporary folder renamed into place, under the entry's lock (a progress
/// line names `what`). The one build-once step of every compiled model: Verilated RTL, mutant
/// netlists, the gate engine's generated C++.
std::string cached_object(const std::string& entry, const std::string& what,
                          const std::function<void(const std::string& tmp)>& build);

/// Symbol `name` of shared object `so`, loaded once per process and kept loaded.
void* load_symbol(const std::string& so, const std::string& name);

/// A reset unit of the model in shared object `so` (loaded once per process, kept loaded), with
/// input `mutsel` set to `mutsel` when the model has one (a mutant netlist).
std::unique_ptr<RtlUnit> load_unit(const std::string& so, int cos_width, int mutsel = 0);

}  // namespace brdf::sim
