// The mutant plug-in of `brdfsim mutate` (sim/flow/mutate.hpp): compiled at run time against the
// Verilated netlist that holds every mutant behind the input mutsel, then loaded with dlopen.
// Not part of the build: brdfsim compiles it with the netlist's Vmutant class.
#include "Vmutant.h"
#include "sim/harness_impl.hpp"

/// A reset unit of the netlist with mutant `mutsel` switched on (0: the unmutated design).
extern "C" __attribute__((visibility("default"))) brdf::sim::RtlUnit* brdf_make_mutant_unit(int cos_width,
                                                                                           int mutsel) {
  return new brdf::sim::BasicHarness<Vmutant>(cos_width, [mutsel](Vmutant& top) {
    top.mutsel = static_cast<std::remove_reference_t<decltype(top.mutsel)>>(mutsel);
  });
}
