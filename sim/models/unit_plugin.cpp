// The plug-in every Verilated model of the model cache is compiled into
// (sim/models/model_cache.hpp): not part of the build, compiled at run time against one Verilated
// class, BRDF_TOP (header BRDF_TOP_HEADER), and loaded with dlopen. Its one entry point makes a
// reset unit behind the one harness (sim/harness_impl.hpp).
#include BRDF_TOP_HEADER
#include "sim/harness_impl.hpp"

namespace {

// A mutant netlist (`brdfsim mutate`) has an input mutsel that switches one mutant on.
template <class T, class = void>
struct HasMutsel : std::false_type {};
template <class T>
struct HasMutsel<T, std::void_t<decltype(std::declval<T&>().mutsel)>> : std::true_type {};

template <class Top>
brdf::sim::RtlUnit* make_unit(int cos_width, int mutsel) {
  if constexpr (HasMutsel<Top>::value) {
    return new brdf::sim::BasicHarness<Top>(cos_width, [mutsel](Top& top) {
      top.mutsel = static_cast<std::remove_reference_t<decltype(top.mutsel)>>(mutsel);
    });
  } else {
    static_cast<void>(mutsel);
    return new brdf::sim::BasicHarness<Top>(cos_width);
  }
}

}  // namespace

/// A reset unit of BRDF_TOP; `mutsel` goes to its mutsel input when it has one (0: unmutated).
extern "C" __attribute__((visibility("default"))) brdf::sim::RtlUnit* brdf_make_unit(int cos_width,
                                                                                     int mutsel) {
  return make_unit<BRDF_TOP>(cos_width, mutsel);
}
