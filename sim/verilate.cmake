# Every Verilated build of brdf_unit goes through brdf_verilate(); one static library
# brdf_v_<rtl name> per configuration of model/arch_manifest.def (the one manifest the C++
# registry reads too), from the one file list rtl/brdf.f.
#
# Each configuration has two models: V<rtl>, the unit itself with FST tracing (waveforms,
# back-pressure streams), and V<rtl>_lanes, BRDF_LANES copies of it behind sim/lanes/brdf_lanes.sv
# without tracing (the bulk runs: sweep, eval, scene, tradeoff).
#
# Sets BRDF_RTL_FILES (absolute paths, compile order), BRDF_ARCH_NAMES (CLI names),
# BRDF_ARCH_<name>_RTL (rtl name), BRDF_ARCH_<name>_PARAMS (Verilator -G options) and
# BRDF_ARCH_LIBS, and writes <build>/sim/brdf_tops.inc (BRDF_TOP("name", Vclass, Vlanes) lines)
# and brdf_tops_includes.inc (their headers) for sim/rtl_units.cpp.

# BRDF_RTL_CONFIGS (a list of CLI names) builds only those configurations' models; empty: all.
# The sanitizer pass (tests/sanitize.sh) uses it: the harness and the model, not the 23 copies
# of Verilator's output, are what it checks.
set(BRDF_RTL_CONFIGS "" CACHE STRING "Configurations to verilate (empty: every one of the manifest)")
# Chosen by measurement (`brdfsim bench`, README, Benchmark; scripts/bench-lanes builds and
# benches other counts): with the falling-edge inputs, 4 lanes ran the full sweep in 1.27 s, 8
# lanes in 2.15 to 2.44 s, no faster than the single-unit model.
set(BRDF_LANES 4 CACHE STRING "Units in one lanes model")

file(STRINGS ${PROJECT_SOURCE_DIR}/rtl/brdf.f BRDF_RTL_FILES REGEX "^[^#].*\\.sv$")
list(TRANSFORM BRDF_RTL_FILES PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/rtl/brdf.f ${PROJECT_SOURCE_DIR}/model/arch_manifest.def)

# Verilator's runtime, compiled once. verilate() adds verilated.cpp (8 s of CPU at -O3, more than
# any model file), verilated_threads.cpp and, with tracing, verilated_fst_c.cpp to every target it
# is given: 56 copies for 28 configurations, of which the linker keeps one. None of them reads a
# VM_TRACE or VM_SC macro, so one plain C++ build serves every model; the SystemC model keeps its
# own (verilated.h reads VM_SC).
set(BRDF_VERILATOR_RUNTIME ${VERILATOR_ROOT}/include/verilated.cpp
    ${VERILATOR_ROOT}/include/verilated_threads.cpp ${VERILATOR_ROOT}/include/verilated_fst_c.cpp)
add_library(brdf_verilated STATIC ${BRDF_VERILATOR_RUNTIME})
target_include_directories(brdf_verilated PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_compile_definitions(brdf_verilated PRIVATE VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_VCD=0
                           VM_TRACE_FST=1)
find_package(ZLIB REQUIRED)  # FST compression
target_link_libraries(brdf_verilated PUBLIC Threads::Threads ZLIB::ZLIB)
set_target_properties(brdf_verilated PROPERTIES POSITION_INDEPENDENT_CODE ON)

# brdf_verilate(target PREFIX Vname [TOP module] [PARAMS -GArch=1 ...] [SYSTEMC] [NO_TRACE])
# The eval code (Verilator's "fast" files) is compiled at -O3; the code that runs once per model
# (construction, constant pools, trace set-up: the "slow" files, half of every model's files) at
# -O1, which compiles faster and costs no simulation time.
function(brdf_verilate target)
  cmake_parse_arguments(V "SYSTEMC;NO_TRACE" "PREFIX;TOP" "PARAMS" ${ARGN})
  set(options "")
  if(V_SYSTEMC)
    list(APPEND options SYSTEMC)
  endif()
  if(NOT V_NO_TRACE)
    list(APPEND options TRACE_FST)
  endif()
  set(sources ${BRDF_RTL_FILES})
  if(NOT V_TOP)
    set(V_TOP brdf_unit)
  elseif(V_TOP STREQUAL "brdf_lanes")
    list(APPEND sources ${PROJECT_SOURCE_DIR}/sim/lanes/brdf_lanes.sv)
  endif()
  verilate(${target} ${options}
    SOURCES ${sources}
    TOP_MODULE ${V_TOP}
    PREFIX ${V_PREFIX}
    OPT_FAST -O3
    OPT_SLOW -O1
    VERILATOR_ARGS --x-assign fast --x-initial fast --noassert -Wno-fatal ${V_PARAMS}
      ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt)
  if(NOT V_SYSTEMC)
    get_target_property(target_sources ${target} SOURCES)
    list(REMOVE_ITEM target_sources ${BRDF_VERILATOR_RUNTIME})
    set_property(TARGET ${target} PROPERTY SOURCES ${target_sources})
    target_link_libraries(${target} PUBLIC brdf_verilated)
  endif()
endfunction()

# The manifest: BRDF_FAMILY(Name, id) and BRDF_CONFIG("name", Family, CosWidth, LogBits,
# ExpBits, Frac). brdf_unit's parameters: Arch and CosWidth always, the exp2log2 knobs when set
# (the rule of brdf::arch::all()).
file(STRINGS ${PROJECT_SOURCE_DIR}/model/arch_manifest.def manifest REGEX "^BRDF_(FAMILY|CONFIG)\\(")
set(BRDF_ARCH_NAMES "")
set(BRDF_ARCH_LIBS "")
set(tops_inc "")
set(tops_includes "")
foreach(line ${manifest})
  if(line MATCHES "^BRDF_FAMILY\\(([A-Za-z0-9]+), *([0-9]+)\\)")
    set(family_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  elseif(line MATCHES "^BRDF_CONFIG\\(\"([^\"]+)\", *([A-Za-z0-9]+), *([0-9]+), *([0-9]+), *([0-9]+), *([0-9]+)\\)")
    set(name ${CMAKE_MATCH_1})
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
    set(BRDF_ARCH_${name}_RTL ${rtl})
    set(BRDF_ARCH_${name}_PARAMS ${params})
    if(BRDF_RTL_CONFIGS AND NOT name IN_LIST BRDF_RTL_CONFIGS)
      continue()
    endif()
    add_library(brdf_v_${rtl} STATIC)
    brdf_verilate(brdf_v_${rtl} PREFIX V${rtl} PARAMS ${params})
    add_library(brdf_v_${rtl}_lanes STATIC)
    brdf_verilate(brdf_v_${rtl}_lanes PREFIX V${rtl}_lanes TOP brdf_lanes NO_TRACE
                  PARAMS ${params} -GLanes=${BRDF_LANES})
    set_target_properties(brdf_v_${rtl} brdf_v_${rtl}_lanes PROPERTIES POSITION_INDEPENDENT_CODE ON)
    list(APPEND BRDF_ARCH_LIBS brdf_v_${rtl} brdf_v_${rtl}_lanes)
    string(APPEND tops_inc "BRDF_TOP(\"${name}\", V${rtl}, V${rtl}_lanes)\n")
    string(APPEND tops_includes "#include \"V${rtl}.h\"\n#include \"V${rtl}_lanes.h\"\n")
  else()
    message(FATAL_ERROR "model/arch_manifest.def: cannot read '${line}'")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/sim/brdf_tops.inc CONTENT "${tops_inc}")
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/sim/brdf_tops_includes.inc CONTENT "${tops_includes}")
