# The RTL's configurations as CMake sees them, and the one SystemC build of brdf_unit.
#
# brdfsim links no Verilated model: each configuration's models (its unit with FST tracing, and
# BRDF_LANES copies of it behind sim/lanes/brdf_lanes.sv for the bulk runs) are built on first use
# into the model cache (sim/models/model_cache.hpp) and loaded from there. CMake has a target for
# each configuration of model/arch_manifest.def, model-<name>, which builds both into the cache
# (`brdfsim models --arch <name>`), and `models` for all of them.
#
# Sets BRDF_RTL_FILES (absolute paths, compile order), BRDF_ARCH_NAMES (CLI names),
# BRDF_ARCH_<name>_RTL (rtl name), BRDF_ARCH_<name>_PARAMS (Verilator -G options), which the
# lint, Icarus and Yosys tests read, and BRDF_HANDSHAKE_NAMES: the first configuration of each
# family and input width, whose single-unit models the handshake tests run.

# Chosen by measurement (`brdfsim bench`; scripts/bench-lanes builds and benches other counts): with the falling-edge inputs, 4 lanes ran the full sweep in 1.27 s, 8
# lanes in 2.15 to 2.44 s, no faster than the single-unit model.
set(BRDF_LANES 4 CACHE STRING "Units in one lanes model")

file(STRINGS ${PROJECT_SOURCE_DIR}/rtl/brdf.f BRDF_RTL_FILES REGEX "^[^#].*\\.sv$")
list(TRANSFORM BRDF_RTL_FILES PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/rtl/brdf.f ${PROJECT_SOURCE_DIR}/model/arch_manifest.def)

# The manifest: BRDF_FAMILY(Name, id) and BRDF_CONFIG("name", Family, CosWidth, LogBits,
# ExpBits, Frac). brdf_unit's parameters: Arch and CosWidth always, the exp2log2 knobs when set
# (the rule of brdf::arch::all()).
file(STRINGS ${PROJECT_SOURCE_DIR}/model/arch_manifest.def manifest REGEX "^BRDF_(FAMILY|CONFIG)\\(")
set(BRDF_ARCH_NAMES "")
set(BRDF_HANDSHAKE_NAMES "")
set(seen_family_widths "")
foreach(line ${manifest})
  if(line MATCHES "^BRDF_FAMILY\\(([A-Za-z0-9]+), *([0-9]+)\\)")
    set(family_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  elseif(line MATCHES "^BRDF_CONFIG\\(\"([^\"]+)\", *([A-Za-z0-9]+), *([0-9]+), *([0-9]+), *([0-9]+), *([0-9]+)\\)")
    set(name ${CMAKE_MATCH_1})
    set(family_width "${CMAKE_MATCH_2}-${CMAKE_MATCH_3}")  # before a REGEX below resets the matches
    set(params -GArch=${family_${CMAKE_MATCH_2}} -GCosWidth=${CMAKE_MATCH_3})
    if(NOT CMAKE_MATCH_4 EQUAL 0)
      list(APPEND params -GLogBits=${CMAKE_MATCH_4} -GExpBits=${CMAKE_MATCH_5} -GFrac=${CMAKE_MATCH_6})
    endif()
    if(CMAKE_MATCH_2 STREQUAL "Paper")
      set(rtl brdf_unit)
    else()
      string(REGEX REPLACE "[^A-Za-z0-9]" "_" snake ${name})
      set(rtl brdf_unit_${snake})
    endif()
    list(APPEND BRDF_ARCH_NAMES ${name})
    if(NOT family_width IN_LIST seen_family_widths)
      list(APPEND seen_family_widths ${family_width})
      list(APPEND BRDF_HANDSHAKE_NAMES ${name})
    endif()
    set(BRDF_ARCH_${name}_RTL ${rtl})
    set(BRDF_ARCH_${name}_PARAMS ${params})
  else()
    message(FATAL_ERROR "model/arch_manifest.def: cannot read '${line}'")
  endif()
endforeach()

# brdf_verilate(target PREFIX Vname PARAMS -GArch=1 ...): the SystemC model of brdf_unit
# (sim/systemc/), the one Verilated build CMake itself makes. The eval code is compiled at -O3,
# the run-once code at -O1.
function(brdf_verilate target)
  cmake_parse_arguments(V "" "PREFIX" "PARAMS" ${ARGN})
  verilate(${target} SYSTEMC TRACE_FST
    SOURCES ${BRDF_RTL_FILES}
    TOP_MODULE brdf_unit
    PREFIX ${V_PREFIX}
    OPT_FAST -O3
    OPT_SLOW -O1
    VERILATOR_ARGS --x-assign fast --x-initial fast --noassert -Wno-fatal ${V_PARAMS}
      ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt)
endfunction()
