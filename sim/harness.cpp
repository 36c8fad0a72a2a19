// brdf_unit's harness, compiled once; sim/harness_impl.hpp holds the definitions.
#include "Vbrdf_unit.h"
#include "sim/harness_impl.hpp"

namespace brdf::sim {

template class BasicHarness<Vbrdf_unit>;

}  // namespace brdf::sim
