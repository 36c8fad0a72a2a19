include(Catch)

# Catch2's main, compiled once for all test binaries.
add_library(brdf_catch_main STATIC catch_main.cpp)
target_link_libraries(brdf_catch_main PUBLIC Catch2::Catch2)
# Catch2 2.x compiles its whole runner here: 31 s at -O3, about half at -O1, which also serves
# the tests that only check results; test_model and test_gates, whose exhaustive loops inline
# the model's and the gate runtime's headers, keep -O3.
target_compile_options(brdf_catch_main PRIVATE -O1)

# ---- model/ tests: no Verilator; label `model` (`ctest -L model`) is every one of them --------
add_executable(test_model
  model/analysis/test_border_report.cpp
  model/analysis/test_error_budget.cpp
  model/analysis/test_hard_cases.cpp
  model/analysis/test_hardest.cpp
  model/test_arch_fit.cpp
  model/test_arch_model.cpp
  model/test_chebyshev.cpp
  model/test_config.cpp
  model/test_correct.cpp
  model/test_fixed.cpp
  model/test_golden.cpp
  model/test_metrics.cpp
  model/test_nearest.cpp
  model/test_paper_fit.cpp
  model/test_reference.cpp
)
target_link_libraries(test_model PRIVATE brdf_model_tools brdf_catch_main)
catch_discover_tests(test_model TEST_SPEC "~[.exhaustive]" PROPERTIES LABELS "model")
add_test(NAME model_widths_exhaustive COMMAND test_model "[widths][.exhaustive]")
set_tests_properties(model_widths_exhaustive PROPERTIES LABELS "exhaustive")
# The exact reference's fast path against an incremental exact k^n on every legal input.
add_test(NAME model_nearest_exhaustive COMMAND test_model "[nearest][.exhaustive]")
set_tests_properties(model_nearest_exhaustive PROPERTIES LABELS "exhaustive")
# correct's bound eps against its measured error, every input.
add_test(NAME model_correct_exhaustive COMMAND test_model "[correct][.exhaustive]")
set_tests_properties(model_correct_exhaustive PROPERTIES LABELS "exhaustive")

# ---- sim/ tests: one binary and one label per folder of sim/ (sim/*.cpp: test_sim) ---------
# sim/: the sweep's reports (JSON, per-n CSV, the shard merge) and the waveform's .gtkw.
add_executable(test_sim
  sim/test_sweep_merge.cpp
  sim/test_sweep_report.cpp
  sim/test_wave.cpp
)
target_link_libraries(test_sim PRIVATE brdf_sim brdf_catch_main)
target_compile_definitions(test_sim PRIVATE
                           BRDF_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/sim/data")
catch_discover_tests(test_sim PROPERTIES LABELS "sim")

# sim/flow/: the trade-off's and design's flow (knob series, place-and-route harnesses, the tool
# cache, the templates, the logs of formal, mutate and the ASIC step).
add_executable(test_flow
  sim/flow/test_asic_log.cpp
  sim/flow/test_design.cpp
  sim/flow/test_formal_mutate.cpp
  sim/flow/test_knob_report.cpp
  sim/flow/test_pnr_wrapper.cpp
  sim/flow/test_templates.cpp
  sim/flow/test_tradeoff_cache.cpp
)
target_link_libraries(test_flow PRIVATE brdf_flow brdf_gates brdf_catch_main)
target_compile_definitions(test_flow PRIVATE BRDF_RTL_DIR="${PROJECT_SOURCE_DIR}/rtl"
                                             BRDF_FLOW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/sim/flow/data")
catch_discover_tests(test_flow PROPERTIES LABELS "flow")

# sim/models/: the model cache's keys and a configuration's RTL.
add_executable(test_models sim/models/test_model_cache.cpp)
target_link_libraries(test_models PRIVATE brdf_models brdf_catch_main)
catch_discover_tests(test_models PROPERTIES LABELS "models")

# sim/util/: hashes, the thread pool, provenance.
add_executable(test_util
  sim/util/test_hash.cpp
  sim/util/test_parallel.cpp
  sim/util/test_provenance.cpp
)
target_link_libraries(test_util PRIVATE brdf_util Threads::Threads brdf_catch_main)
catch_discover_tests(test_util PROPERTIES LABELS "util")

# The results pages (sim/report/docs_*): filled from hand-written JSON, and `brdfsim docs --check`
# on the committed pages, then on a copy with one number edited.
add_executable(test_report sim/report/test_docs.cpp)
target_link_libraries(test_report PRIVATE brdf_sim brdf_catch_main)
catch_discover_tests(test_report PROPERTIES LABELS "report")
add_test(NAME docs_check
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/report/docs_check_test.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/docs ${CMAKE_CURRENT_BINARY_DIR}/docs_check)
set_tests_properties(docs_check PROPERTIES LABELS "report;cli")

# ---- RTL tests: every architecture's Verilated unit against its golden model --------------
add_executable(test_rtl
  rtl/test_correct.cpp
  rtl/test_lanes.cpp
  rtl/test_stream.cpp
)
target_link_libraries(test_rtl PRIVATE brdf_sim brdf_catch_main)
# The configurations the RTL tests run (tests/rtl/rtl_check.hpp): a chosen few in the sanitizer
# build, whose models are built with its flags; empty: every one of the manifest.
set(BRDF_RTL_CONFIGS "" CACHE STRING "Configurations the RTL tests run (empty: every one of the manifest)")
if(BRDF_RTL_CONFIGS)
  set(lanes_configs ${BRDF_RTL_CONFIGS})
  set(single_configs "")
  foreach(name ${BRDF_HANDSHAKE_NAMES})
    if(name IN_LIST BRDF_RTL_CONFIGS)
      list(APPEND single_configs ${name})
    endif()
  endforeach()
else()
  set(lanes_configs ${BRDF_ARCH_NAMES})
  set(single_configs ${BRDF_HANDSHAKE_NAMES})
endif()
string(REPLACE ";" "," lanes_configs "${lanes_configs}")
string(REPLACE ";" "," single_configs "${single_configs}")
target_compile_definitions(test_rtl PRIVATE BRDF_RTL_CONFIGS="${lanes_configs}"
                                            BRDF_HANDSHAKE_CONFIGS="${single_configs}")
catch_discover_tests(test_rtl TEST_SPEC "~[.exhaustive]" PROPERTIES LABELS "rtl" FIXTURES_REQUIRED rtl_models)
# correct: every input through the RTL is the golden model's code and the nearest one; a planted
# wrong table entry fails the same check.
add_test(NAME rtl_correct_exhaustive COMMAND test_rtl "[correct][.exhaustive]")
set_tests_properties(rtl_correct_exhaustive PROPERTIES LABELS "exhaustive" TIMEOUT 1800 FIXTURES_REQUIRED rtl_models)

# The models the tests use, built into the model cache first (once; later runs find them): every
# configuration's lanes model, and the single-unit model of each family and input width.
add_test(NAME rtl_models_build
  COMMAND sh -c "\"$0\" models --jobs 2 --model lanes --arch \"$1\" && \"$0\" models --jobs 2 --model single --arch \"$2\""
          $<TARGET_FILE:brdfsim> ${lanes_configs} ${single_configs})
set_tests_properties(rtl_models_build PROPERTIES LABELS "rtl" FIXTURES_SETUP rtl_models TIMEOUT 3600)

# ---- SystemC: the TLM-2.0 target through its socket (its own sc_main runs Catch) ------------
add_executable(test_tlm_target sim/systemc/test_tlm_target.cpp)
target_link_libraries(test_tlm_target PRIVATE brdf_tlm_target brdf_cli Catch2::Catch2)
target_compile_definitions(test_tlm_target PRIVATE BRDF_HANDSHAKE_CONFIGS="${single_configs}")
target_compile_options(test_tlm_target PRIVATE -Wall -Wextra -Wno-unused-parameter)
catch_discover_tests(test_tlm_target PROPERTIES LABELS "systemc" FIXTURES_REQUIRED rtl_models
                     ENVIRONMENT "SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1")

# ---- tool-level tests: lint and Icarus for every configuration, Yosys, the CLI ------------
# Every configuration of model/arch_manifest.def from rtl/brdf.f alone, with its parameters.
foreach(name ${BRDF_ARCH_NAMES})
  set(rtl ${BRDF_ARCH_${name}_RTL})
  set(icarus_params "")
  foreach(p ${BRDF_ARCH_${name}_PARAMS})
    string(REGEX REPLACE "^-G" "-Pbrdf_unit." p ${p})
    list(APPEND icarus_params ${p})
  endforeach()
  add_test(NAME rtl_lint_${name}
    COMMAND verilator --lint-only -Wall ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt
            ${BRDF_RTL_FILES} --top-module brdf_unit ${BRDF_ARCH_${name}_PARAMS})
  add_test(NAME rtl_icarus_${name}
    COMMAND iverilog -g2012 -o ${CMAKE_CURRENT_BINARY_DIR}/${rtl}.vvp -s brdf_unit ${icarus_params}
            ${BRDF_RTL_FILES})
  set_tests_properties(rtl_lint_${name} rtl_icarus_${name} PROPERTIES LABELS "rtl;tools")
endforeach()

# The simulation-only lanes wrapper around every configuration (sim/verilate.cmake): the paper's
# parameters stand for all, the wrapper passes them through.
add_test(NAME rtl_lint_lanes
  COMMAND verilator --lint-only -Wall ${PROJECT_SOURCE_DIR}/rtl/lint/waivers.vlt ${BRDF_RTL_FILES}
          ${PROJECT_SOURCE_DIR}/sim/lanes/brdf_lanes.sv --top-module brdf_lanes -GLanes=${BRDF_LANES})
set_tests_properties(rtl_lint_lanes PROPERTIES LABELS "rtl;tools")

add_test(NAME rtl_yosys_synth
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl/yosys_synth.sh ${PROJECT_SOURCE_DIR}/rtl)
set_tests_properties(rtl_yosys_synth PROPERTIES LABELS "rtl;tools")

add_test(NAME rtl_icarus_bitexact
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl/icarus_run.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/rtl ${CMAKE_CURRENT_BINARY_DIR}/icarus)
set_tests_properties(rtl_icarus_bitexact PROPERTIES LABELS "rtl;tools")

# The faithful unit, in Yosys and bit-exact under Icarus too: its parameters as NAME=VALUE.
set(faithful_params "")
foreach(p ${BRDF_ARCH_faithful_PARAMS})
  string(REGEX REPLACE "^-G" "" p ${p})
  list(APPEND faithful_params ${p})
endforeach()
add_test(NAME rtl_yosys_synth_faithful
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl/yosys_synth.sh ${PROJECT_SOURCE_DIR}/rtl ${faithful_params})
add_test(NAME rtl_icarus_bitexact_faithful
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rtl/icarus_run.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/rtl ${CMAKE_CURRENT_BINARY_DIR}/icarus_faithful 20000 faithful
          ${faithful_params})
set_tests_properties(rtl_yosys_synth_faithful rtl_icarus_bitexact_faithful PROPERTIES LABELS "rtl;tools")

# Waveforms in the unit's time base: 10 ns a clock at 100 MHz, other clocks, the .gtkw zoom.
add_test(NAME wave_time_base
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/wave_time_base.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/wave_time_base)
set_tests_properties(wave_time_base PROPERTIES LABELS "cli")

add_test(NAME cli_behaviour
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(cli_behaviour PROPERTIES LABELS "cli")

# ---- `brdfsim emit`: each configuration as IP, checked from a copy of its folder alone -----------
# Label `emit` (in scripts/test): two configurations not in the manifest, and the bench failing
# on a wrong expected value plus emit's bad input. Label `emit-full` (left out of scripts/test):
# every manifest configuration.
set(emit_script ${CMAKE_CURRENT_SOURCE_DIR}/sim/flow/emit_test.sh)
add_test(NAME emit_exp2log2_w17
  COMMAND ${emit_script} $<TARGET_FILE:brdfsim> ${CMAKE_CURRENT_BINARY_DIR}/emit exp2log2:w=17,l=9,e=6,f=19)
add_test(NAME emit_faithful_w24
  COMMAND ${emit_script} $<TARGET_FILE:brdfsim> ${CMAKE_CURRENT_BINARY_DIR}/emit faithful:w=24,l=7,e=7,f=22)
add_test(NAME emit_bench_fails
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/flow/emit_fail_test.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/emit_fail)
set_tests_properties(emit_exp2log2_w17 emit_faithful_w24 emit_bench_fails PROPERTIES LABELS "emit" TIMEOUT 600)
foreach(name ${BRDF_ARCH_NAMES})
  add_test(NAME emit_${name}
    COMMAND ${emit_script} $<TARGET_FILE:brdfsim> ${CMAKE_CURRENT_BINARY_DIR}/emit_full ${name})
  set_tests_properties(emit_${name} PROPERTIES LABELS "emit-full" TIMEOUT 600)
endforeach()

# ---- the installed package: an outside project against `cmake --install`'s prefix ----------
add_test(NAME package_consumer
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${PROJECT_BINARY_DIR}
          $<TARGET_FILE:brdfsim> ${CMAKE_CURRENT_BINARY_DIR}/package)
set_tests_properties(package_consumer PROPERTIES LABELS "package" TIMEOUT 300)

# docs/usage.md's sharded sweep (GNU parallel) and scripts/slurm-sweep's array: 2 shards merge to
# the bits of one run.
add_test(NAME cli_shard_usage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/shard_test.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/docs/usage.md ${PROJECT_SOURCE_DIR}/scripts/slurm-sweep)
set_tests_properties(cli_shard_usage PROPERTIES LABELS "cli" TIMEOUT 300)

# Label `kill-resume`: the whole paper sweep SIGKILLed at random times (at least 5 kills) and
# resumed, and a sharded run with one shard killed, equal to one run; SIGTERM/SIGINT exit 75;
# checkpoints of other options, another build or corrupt ones refused.
add_test(NAME sweep_kill_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_resume_test.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/kill_resume)
set_tests_properties(sweep_kill_resume PROPERTIES LABELS "kill-resume" TIMEOUT 600)

# Label `slurm` (scripts/test leaves it out): a one-node Slurm cluster started as root by the
# test runs scripts/slurm-sweep's array (plain, with a task requeued, with a task failing) and
# the merge after it. Needs `scripts/install-deps.sh --slurm`.
add_test(NAME slurm_cluster
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_cluster_test.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/scripts/slurm-sweep ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm_cluster PROPERTIES LABELS "slurm" TIMEOUT 1200 RUN_SERIAL TRUE)

# ---- generated files: `brdfsim gen --check` ----------------------------------------------
# The fast check (everything but the fits) on the tree, and the proof that it fails on a changed
# table entry and on an orphan, in a scratch copy. The full check (the fits solved again) runs
# under the `exhaustive` label.
add_test(NAME gen_check
  COMMAND $<TARGET_FILE:brdfsim> gen --check --fast --root ${PROJECT_SOURCE_DIR})
set_tests_properties(gen_check PROPERTIES LABELS "gen")
add_test(NAME gen_check_fails
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_check_test.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gen)
set_tests_properties(gen_check_fails PROPERTIES LABELS "gen")
# gen-btable --out FILE writes FILE itself (it once wrote b_table.inc into FILE's folder).
add_test(NAME gen_btable_out
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" gen-btable --out \"$1/sub/b.inc\" && cmp \"$1/sub/b.inc\" \"$2\" && [ ! -e \"$1/sub/b_table.inc\" ]"
          $<TARGET_FILE:brdfsim> ${CMAKE_CURRENT_BINARY_DIR}/gen_btable ${PROJECT_SOURCE_DIR}/model/b_table.inc)
set_tests_properties(gen_btable_out PROPERTIES LABELS "gen")
add_test(NAME gen_check_full
  COMMAND $<TARGET_FILE:brdfsim> gen --check --root ${PROJECT_SOURCE_DIR})
set_tests_properties(gen_check_full PROPERTIES LABELS "exhaustive" TIMEOUT 1800)

# ---- trust: the stream contract proven, the quick suite graded by mutation ----------------
# Label `formal`: P1..P5 by k-induction for every configuration, and the proof failing (with a
# counterexample VCD) on protocol bugs planted in a scratch copy of rtl/.
add_test(NAME formal_stream_contract
  COMMAND brdfsim formal --arch all --out ${CMAKE_CURRENT_BINARY_DIR}/formal)
add_test(NAME formal_planted_bug
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/formal/planted_bug_test.sh $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/formal_bug)
set_tests_properties(formal_stream_contract formal_planted_bug PROPERTIES LABELS "formal" TIMEOUT 1200)
# Label `mutation`: a small run keeps the flow working (netlist, plug-in, mutant 0 passing,
# grading); label `mutation-full`: the graded runs of the README, survivors swept exhaustively,
# and --resume reusing the verdicts of an earlier run
# (scripts/test leaves them out).
add_test(NAME mutate_quick
  COMMAND brdfsim mutate --arch paper --mutants 50 --seed 7 --no-classify
          --out ${CMAKE_CURRENT_BINARY_DIR}/mutate_quick)
set_tests_properties(mutate_quick PROPERTIES LABELS "mutation" TIMEOUT 1200)
add_test(NAME mutate_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/flow/mutate_resume_test.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/mutate_resume)
set_tests_properties(mutate_resume PROPERTIES LABELS "mutation-full" TIMEOUT 1800)
foreach(name paper exp2log2-w16-l8-e6-f18)
  add_test(NAME mutate_full_${name}
    COMMAND brdfsim mutate --arch ${name} --mutants 500 --out ${CMAKE_CURRENT_BINARY_DIR}/mutate_${name})
  set_tests_properties(mutate_full_${name} PROPERTIES LABELS "mutation-full" TIMEOUT 7200)
endforeach()

# ---- the trade-off and every architecture's exhaustive sweep ------------------------------
# The fast path of `brdfsim tradeoff`: a slice of n codes, no synthesis.
# Its own empty cache each time, so the sweeps run rather than being read back.
add_test(NAME arch_tradeoff_quick
  COMMAND sh -c "rm -rf \"$1\" && exec \"$0\" tradeoff --quick --skip-synth --quiet --out \"$2\" --cache \"$1\""
          $<TARGET_FILE:brdfsim> ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_quick_cache
          ${CMAKE_CURRENT_BINARY_DIR}/tradeoff_quick)
set_tests_properties(arch_tradeoff_quick PROPERTIES LABELS "arch" TIMEOUT 300)

# A small `brdfsim design` (8-bit input, generic cells) from its own empty cache, its winner
# checked by `brdfsim sweep`. Label `design`: a few Yosys runs and one model build.
add_test(NAME design_small
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/flow/design_run.sh $<TARGET_FILE:brdfsim>
          ${CMAKE_CURRENT_BINARY_DIR}/design_small)
set_tests_properties(design_small PROPERTIES LABELS "design" TIMEOUT 1200)

# Every architecture's full sweep: RTL against golden, zero mismatches (the paper's unit:
# sweep_exhaustive, the README's main job).
foreach(name ${BRDF_ARCH_NAMES})
  if(name STREQUAL "paper")
    set(test sweep_exhaustive)
  else()
    set(test arch_sweep_exhaustive_${name})
  endif()
  set(nearest "")  # a correct* configuration must also give the nearest code everywhere
  if(name MATCHES "^correct")
    set(nearest --require-nearest)
  endif()
  add_test(NAME ${test}
    COMMAND brdfsim sweep --arch ${name} --quiet --no-plots ${nearest} --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_${name})
  set_tests_properties(${test} PROPERTIES LABELS "exhaustive" TIMEOUT 1800 FIXTURES_REQUIRED rtl_models)
  # The synthesised netlist swept by the gate engine: synthesis kept the behaviour, every input.
  # A Yosys run and a compilation each (a minute or two): label `exhaustive` for the three
  # README configurations, `gates-full` (left out of scripts/test) for the others.
  add_test(NAME gates_sweep_exhaustive_${name}
    COMMAND brdfsim sweep --engine gates --arch ${name} --quiet --no-plots
            --out ${CMAKE_CURRENT_BINARY_DIR}/gates_sweep_${name})
  if(name MATCHES "^(paper|exp2log2-w16-l8-e6-f18|faithful)$")
    set(label exhaustive)
  else()
    set(label gates-full)
  endif()
  set_tests_properties(gates_sweep_exhaustive_${name} PROPERTIES LABELS "${label}" TIMEOUT 1800)
endforeach()
# The OSU-mapped netlist of the three README configurations, swept the same way.
foreach(name paper exp2log2-w16-l8-e6-f18 faithful)
  add_test(NAME gates_osu018_sweep_exhaustive_${name}
    COMMAND brdfsim sweep --engine gates --netlist osu018 --arch ${name} --quiet --no-plots
            --out ${CMAKE_CURRENT_BINARY_DIR}/gates_osu018_sweep_${name})
  set_tests_properties(gates_osu018_sweep_exhaustive_${name} PROPERTIES LABELS "exhaustive" TIMEOUT 1800)
endforeach()
add_subdirectory(scene)

# ---- the gate engine: Yosys and a run-time compilation (a minute the first time) -----------
add_executable(test_gates sim/gates/test_gate_engine.cpp)
target_link_libraries(test_gates PRIVATE brdf_gates brdf_catch_main)
catch_discover_tests(test_gates PROPERTIES LABELS "gates" TIMEOUT 900)

# libFuzzer on the input parsers: built with Debian's clang (ASan + UBSan) by a script, apart
# from the g++ build. Label `fuzz`: every seed of tests/fuzz/corpus_* run once (seconds);
# label `fuzz-timed`: 20 s of fuzzing from those seeds (scripts/test leaves it out).
find_program(BRDF_CLANGXX NAMES clang++ clang++-14)
if(BRDF_CLANGXX)
  set(fuzz_targets eval_parse scene_parse)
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

# The test binaries that check results and drive tools, at -O1 like brdf_catch_main: their
# work is in the libraries (-O3). test_model, test_rtl and test_gates keep -O3.
foreach(t test_sim test_flow test_models test_util test_report test_tlm_target)
  target_compile_options(${t} PRIVATE -O1)
endforeach()
