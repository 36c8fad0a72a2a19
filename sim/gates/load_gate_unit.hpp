// The one place the gate engine compiles and loads code: generated C++ (sim/gates/codegen.hpp)
// built into a shared object with the word width of this CPU, an entry of the model cache like
// every Verilated model (sim/models/model_cache.hpp), and loaded from there.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "sim/gates/gate_unit.hpp"

namespace brdf::sim::gates {

/// A word width and how to compile for it.
struct Isa {
  std::string name;   ///< "AVX-512", "AVX2" or "64-bit"
  int lanes = 64;     ///< W
  std::string flags;  ///< compiler flags (-DBRDF_GATE_BYTES=... -m...)
};

/// The widest this CPU runs: AVX-512 (F, BW and VPOPCNTDQ), else AVX2, else 64-bit words.
/// BRDF_GATE_ISA=avx512|avx2|64 in the environment asks for a narrower one.
Isa best_isa();

/// A loaded plug-in (kept loaded for the process: sim/models/model_cache.hpp, load_symbol()).
class GatePlugin {
 public:
  explicit GatePlugin(const std::string& so);
  std::unique_ptr<GateUnit> make() const;

 private:
  GateUnit* (*make_)() = nullptr;
};

/// `source` compiled for `isa` into the model cache (<cache>/models/gates-<hash>/model.so, keyed
/// by the source, the runtime headers it includes and the compiler flags; reused when present)
/// and loaded. `progress` hears when a compilation starts. Throws std::runtime_error when the
/// compiler fails (its log is named) or the object cannot be loaded.
/// `optimise` false compiles at -O0, for a plug-in that runs a short stream (the energy count
/// of a million fragments): GCC's register allocation grows faster than linearly in the one
/// large step function, so paper's OSU netlist with counting takes 3 s at -O0 against 60 s at
/// -O1, and pow-exact's 10 s against more than 40 min at -O2, while the count runs about 2x slower.
std::shared_ptr<const GatePlugin> load_gate_unit(
    const std::string& source, const Isa& isa, bool optimise,
    const std::function<void(const std::string&)>& progress);

}  // namespace brdf::sim::gates
