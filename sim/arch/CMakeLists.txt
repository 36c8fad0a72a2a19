# Alternative architectures of the trade-off (issue 5): one Verilated model per RTL top, the
# BlockUnit/stream() registry over them (arch_units.cpp), the `brdfsim tradeoff` engine, tests.
# Each top's files are listed in rtl/arch/<top>.f (paths relative to rtl/, compile order).

# brdf_verilate_arch(top [listdir]): listdir holds <top>.f (default rtl/arch).
function(brdf_verilate_arch top)
  set(listdir ${PROJECT_SOURCE_DIR}/rtl/arch)
  if(ARGC GREATER 1)
    set(listdir ${ARGV1})
  endif()
  file(STRINGS ${listdir}/${top}.f files REGEX "^[^#].*\\.sv$")
  list(TRANSFORM files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${listdir}/${top}.f)
  add_library(brdf_v_${top} STATIC)
  verilate(brdf_v_${top}
    SOURCES ${files}
    TOP_MODULE ${top}
    PREFIX V${top}
    TRACE_FST
    OPT_FAST -O3
    VERILATOR_ARGS --x-assign fast --x-initial fast --noassert -Wno-fatal
      ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt)
  set_target_properties(brdf_v_${top} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

brdf_verilate_arch(brdf_pow_unit)
brdf_verilate_arch(brdf_lyon_unit)
brdf_verilate_arch(brdf_cheb_unit)
brdf_verilate_arch(brdf_mmx_unit)
brdf_verilate_arch(brdf_seg_unit)
brdf_verilate_arch(brdf_schlick_unit)

# exp2log2: the default (rtl/arch/brdf_e2l_unit.f) and every knob configuration the generator
# wrote (rtl/arch/e2l/*.f, from kE2lConfigs in model/e2l.hpp). arch_units.cpp includes the two
# generated lists below to instantiate a harness per top.
file(GLOB e2l_knob_lists CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/arch/e2l/*.f)
set(e2l_tops brdf_e2l_unit)
brdf_verilate_arch(brdf_e2l_unit)
foreach(list ${e2l_knob_lists})
  get_filename_component(top ${list} NAME_WE)
  list(APPEND e2l_tops ${top})
  brdf_verilate_arch(${top} ${PROJECT_SOURCE_DIR}/rtl/arch/e2l)
endforeach()
set(e2l_includes "")
set(e2l_xlist "")
set(e2l_libs "")
set(e2l_lint "")
foreach(top ${e2l_tops})
  string(APPEND e2l_includes "#include \"V${top}.h\"\n")
  string(APPEND e2l_xlist "BRDF_E2L_TOP(${top})\n")
  list(APPEND e2l_libs brdf_v_${top})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/e2l_includes.inc CONTENT "${e2l_includes}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/e2l_tops.inc CONTENT "${e2l_xlist}")

add_library(brdf_arch STATIC
  arch_units.cpp
  cmd_arch.cpp
  cmd_fit.cpp
  knob_report.cpp
  pnr_wrapper.cpp
  tradeoff.cpp
  tradeoff_plots.cpp
  tool_run.cpp
)
target_link_libraries(brdf_arch PUBLIC brdf_sim brdf_v_brdf_pow_unit ${e2l_libs}
                                       brdf_v_brdf_lyon_unit brdf_v_brdf_cheb_unit
                                       brdf_v_brdf_mmx_unit brdf_v_brdf_seg_unit
                                       brdf_v_brdf_schlick_unit)
target_compile_definitions(brdf_arch PRIVATE BRDF_RTL_DIR="${PROJECT_SOURCE_DIR}/rtl")
target_include_directories(brdf_arch PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(brdf_arch PRIVATE -Wall -Wextra -Wno-unused-parameter)

# ---- tests/arch: label "arch" (fast) and "exhaustive" (full sweeps) ------------------------
include(Catch)
add_executable(test_arch
  ${PROJECT_SOURCE_DIR}/tests/arch/test_arch_fit.cpp
  ${PROJECT_SOURCE_DIR}/tests/arch/test_arch_model.cpp
  ${PROJECT_SOURCE_DIR}/tests/arch/test_arch_rtl.cpp
  ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp
)
target_link_libraries(test_arch PRIVATE brdf_arch Catch2::Catch2)
target_compile_definitions(test_arch PRIVATE BRDF_RTL_DIR="${PROJECT_SOURCE_DIR}/rtl")
catch_discover_tests(test_arch PROPERTIES LABELS "arch")

set(arch_lists)
foreach(top brdf_pow_unit brdf_e2l_unit brdf_lyon_unit brdf_cheb_unit brdf_schlick_unit
            brdf_mmx_unit brdf_seg_unit)
  list(APPEND arch_lists ${PROJECT_SOURCE_DIR}/rtl/arch/${top}.f)
endforeach()
foreach(list ${arch_lists} ${e2l_knob_lists})
  get_filename_component(top ${list} NAME_WE)
  file(STRINGS ${list} lint_files REGEX "^[^#].*\\.sv$")
  list(TRANSFORM lint_files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  add_test(NAME arch_lint_${top}
    COMMAND verilator --lint-only -Wall ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt ${lint_files}
            --top-module ${top})
  set_tests_properties(arch_lint_${top} PROPERTIES LABELS "arch;tools")
  # The three-tool subset: Icarus must elaborate every top too (Yosys runs in `brdfsim tradeoff`).
  add_test(NAME arch_icarus_${top}
    COMMAND iverilog -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/${top}.vvp -s ${top} ${lint_files})
  set_tests_properties(arch_icarus_${top} PROPERTIES LABELS "arch;tools")
endforeach()

# The fast path of `brdfsim tradeoff`: a slice of n codes, no synthesis.
add_test(NAME arch_tradeoff_quick
  COMMAND brdfsim tradeoff --quick --skip-synth --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_quick)
set_tests_properties(arch_tradeoff_quick PROPERTIES LABELS "arch" TIMEOUT 300)

# Every architecture's full 67,108,864-vector sweep: RTL against golden, zero mismatches.
# exp2log2 knob configurations: brdf_e2l_w16_l8_e6_f22_unit is `--arch exp2log2-w16-l8-e6-f22`.
set(e2l_knob_names)
foreach(list ${e2l_knob_lists})
  get_filename_component(top ${list} NAME_WE)
  string(REGEX REPLACE "^brdf_e2l_(.*)_unit$" "\\1" tag ${top})
  string(REPLACE "_" "-" tag ${tag})
  list(APPEND e2l_knob_names exp2log2-${tag})
endforeach()
foreach(a pow-exact exp2log2 lyon cheb-rom schlick minimax segmented ${e2l_knob_names})
  add_test(NAME arch_sweep_exhaustive_${a}
    COMMAND brdfsim sweep --arch ${a} --quiet --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_${a})
  set_tests_properties(arch_sweep_exhaustive_${a} PROPERTIES LABELS "exhaustive" TIMEOUT 1800)
endforeach()
