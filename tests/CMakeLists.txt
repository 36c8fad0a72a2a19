include(Catch)

# Catch2's main, compiled once for all test binaries.
add_library(brdf_catch_main STATIC catch_main.cpp)
target_link_libraries(brdf_catch_main PUBLIC Catch2::Catch2)

# ---- model tests: no Verilator ------------------------------------------------------------
add_executable(test_model
  model/test_chebyshev.cpp
  model/test_fixed.cpp
  model/test_border_report.cpp
  model/test_golden.cpp
  model/test_hard_cases.cpp
  model/test_metrics.cpp
  model/test_paper_fit.cpp
  model/test_reference.cpp
  model/test_rtl_tables.cpp
)
target_link_libraries(test_model PRIVATE brdf_model brdf_catch_main)
target_compile_definitions(test_model PRIVATE BRDF_RTL_DIR="${PROJECT_SOURCE_DIR}/rtl"
                                              BRDF_MODEL_DIR="${PROJECT_SOURCE_DIR}/model")
catch_discover_tests(test_model TEST_SPEC "~[.exhaustive]" PROPERTIES LABELS "model")
add_test(NAME model_widths_exhaustive COMMAND test_model "[widths][.exhaustive]")
set_tests_properties(model_widths_exhaustive PROPERTIES LABELS "exhaustive")

# ---- RTL tests: the Verilated unit against the golden model --------------------------------
add_executable(test_rtl
  rtl/test_hard_cases.cpp
  rtl/test_stream.cpp
)
target_link_libraries(test_rtl PRIVATE brdf_sim brdf_catch_main)
catch_discover_tests(test_rtl PROPERTIES LABELS "rtl")

# ---- tool-level tests: lint, Icarus, Yosys, the CLI -------------------------------------
add_test(NAME rtl_lint
  COMMAND verilator --lint-only -Wall ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt
          ${BRDF_RTL_FILES} --top-module brdf_unit)
set_tests_properties(rtl_lint PROPERTIES LABELS "rtl;tools")

add_test(NAME rtl_yosys_synth
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl/yosys_synth.sh ${PROJECT_SOURCE_DIR}/rtl)
set_tests_properties(rtl_yosys_synth PROPERTIES LABELS "rtl;tools")

add_test(NAME rtl_icarus_bitexact
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl/icarus_run.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/rtl ${CMAKE_CURRENT_BINARY_DIR}/icarus)
set_tests_properties(rtl_icarus_bitexact PROPERTIES LABELS "rtl;tools")

add_test(NAME cli_behaviour
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(cli_behaviour PROPERTIES LABELS "cli")

# The full 67,108,864-vector sweep: RTL against golden, zero mismatches.
add_test(NAME sweep_exhaustive
  COMMAND $<TARGET_FILE:brdfsim> sweep --quiet --no-plots --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_full)
set_tests_properties(sweep_exhaustive PROPERTIES LABELS "exhaustive" TIMEOUT 1800)
add_subdirectory(scene)

# libFuzzer on the input parsers: built with Debian's clang (ASan + UBSan) by a script, apart
# from the g++ build. Label `fuzz`: every seed of tests/fuzz/corpus_* run once (seconds);
# label `fuzz-timed`: 20 s of fuzzing from those seeds (scripts/test leaves it out).
find_program(BRDF_CLANGXX NAMES clang++ clang++-14)
if(BRDF_CLANGXX)
  set(fuzz_targets eval_parse)
  if(EXISTS ${PROJECT_SOURCE_DIR}/sim/scene/scene_parse.cpp)
    list(APPEND fuzz_targets scene_parse)
  endif()
  foreach(t ${fuzz_targets})
    add_test(NAME fuzz_${t}_corpus
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${t} ${CMAKE_CURRENT_BINARY_DIR}/fuzz replay)
    add_test(NAME fuzz_${t}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${t} ${CMAKE_CURRENT_BINARY_DIR}/fuzz 20)
    set_tests_properties(fuzz_${t}_corpus PROPERTIES LABELS "fuzz" TIMEOUT 300
                         ENVIRONMENT "BRDF_FUZZ_CXX=${BRDF_CLANGXX}")
    set_tests_properties(fuzz_${t} PROPERTIES LABELS "fuzz-timed" TIMEOUT 300
                         ENVIRONMENT "BRDF_FUZZ_CXX=${BRDF_CLANGXX}")
  endforeach()
else()
  message(STATUS "clang++ not found: the fuzz tests are skipped (scripts/install-deps.sh installs it)")
endif()
