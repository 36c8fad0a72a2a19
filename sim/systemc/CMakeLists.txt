# SystemC shading pipeline around the Verilated brdf_unit. See docs/systemc.md.
# Executables stay in <build>/sim/systemc/ (brdfsim bench looks for brdf_sc_pipeline there).
#
# The paper's unit is Verilated a second time, as a SystemC module (PREFIX Vbrdf_unit_sc), by the
# brdf_verilate() of sim/verilate.cmake, the one Verilated model CMake builds (every other one
# comes from the model cache). Its library carries a verilated.cpp built for SystemC, so
# brdf_sc_pipeline links neither brdf_sim nor brdf_cli, which load the cache's models: the
# eval-format parser is compiled in directly and brdf_util (plain C++) is linked. brdf_harness_bench
# and the TLM target below use no SystemC-Verilated model and do link them.

add_executable(brdf_sc_pipeline
  sc_main.cpp
  report.cpp
  scoreboard.cpp
  ${PROJECT_SOURCE_DIR}/sim/cli/eval_parse.cpp
  ${PROJECT_SOURCE_DIR}/sim/cli/ranges.cpp
)
brdf_verilate(brdf_sc_pipeline PREFIX Vbrdf_unit_sc PARAMS ${BRDF_ARCH_paper_PARAMS})
verilator_link_systemc(brdf_sc_pipeline)
target_include_directories(brdf_sc_pipeline PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(brdf_sc_pipeline PRIVATE brdf_model brdf_util nlohmann_json::nlohmann_json)
# verilated_types.h and the SystemC headers trip -Wunused-parameter.
target_compile_options(brdf_sc_pipeline PRIVATE -Wall -Wextra -Wno-unused-parameter)

# The plain C++ harness on the same random vectors, for the speed ratio (scripts/bench_systemc.sh).
add_executable(brdf_harness_bench harness_bench.cpp)
target_link_libraries(brdf_harness_bench PRIVATE brdf_sim)
target_compile_options(brdf_harness_bench PRIVATE -Wall -Wextra -Wno-unused-parameter)

# ---- TLM-2.0 target (docs/systemc.md): the unit behind a socket, loosely timed (golden model) or
# cycle-accurate (Verilated RTL) ----------------------------------------------------------------
# No SystemC-Verilated model here: the cycle-accurate fidelity runs the ordinary Verilated units
# through brdf_sim's one harness (every architecture of the build), so this links brdf_sim and
# SystemC itself (Debian ships only systemc.pc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BRDF_SYSTEMC REQUIRED IMPORTED_TARGET systemc)
add_library(brdf_tlm_target STATIC tlm_target.cpp shader_core.cpp)
target_link_libraries(brdf_tlm_target PUBLIC brdf_sim PkgConfig::BRDF_SYSTEMC)
target_compile_options(brdf_tlm_target PRIVATE -Wall -Wextra -Wno-unused-parameter)
add_executable(brdf_tlm tlm_main.cpp)
target_link_libraries(brdf_tlm PRIVATE brdf_tlm_target brdf_cli)
target_compile_options(brdf_tlm PRIVATE -Wall -Wextra -Wno-unused-parameter)

# ---- CTest: each scenario in its own process (SystemC elaborates once per process) ----------
set(_sc $<TARGET_FILE:brdf_sc_pipeline>)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/ctest)
file(MAKE_DIRECTORY ${_out})

# 10^6 random transactions, random back-pressure and gaps, one unit: 0 mismatches/lost/dup.
add_test(NAME systemc_random_1e6
  COMMAND ${_sc} --transactions 1000000 --stall 0.3 --gap 0.2 --seed 11
          --json ${_out}/random_1e6.json)
set_tests_properties(systemc_random_1e6 PROPERTIES LABELS "systemc" TIMEOUT 600)

# Four units behind the dispatcher, both policies, independent back-pressure per unit.
add_test(NAME systemc_4units_first_free
  COMMAND ${_sc} --transactions 200000 --units 4 --dispatch first-free --stall 0.3 --gap 0.1
          --seed 12 --json ${_out}/4units_first_free.json)
add_test(NAME systemc_4units_rr
  COMMAND ${_sc} --transactions 200000 --units 4 --dispatch rr --stall 0.3 --gap 0.1
          --seed 13 --json ${_out}/4units_rr.json)
set_tests_properties(systemc_4units_first_free systemc_4units_rr PROPERTIES LABELS "systemc")

# A fragment-file run gives byte for byte the output of the C++ harness (brdfsim eval --engine
# rtl) for the same file, with 1 and 4 units and back-pressure.
add_test(NAME systemc_fragments_vs_harness
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fragments_vs_harness.sh ${_sc} $<TARGET_FILE:brdfsim>
          ${_out}/fragments)
set_tests_properties(systemc_fragments_vs_harness PROPERTIES LABELS "systemc")

# The same check on a real scene's fragment stream (a bundled 1280x720 scene).
add_test(NAME systemc_scene_vs_harness
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_vs_harness.sh ${_sc} $<TARGET_FILE:brdfsim>
          ${PROJECT_SOURCE_DIR}/scenes/plane_blinn.json ${_out}/scene)
set_tests_properties(systemc_scene_vs_harness PROPERTIES LABELS "systemc")

# A sequence's per-frame streams (brdfsim scene --frames) through the pipeline: a frame time
# for each frame, every result checked against the golden reference.
add_test(NAME systemc_sequence_frame_times
  COMMAND sh -c "$<TARGET_FILE:brdfsim> scene ${PROJECT_SOURCE_DIR}/scenes/obj/showcase.obj --engine golden --size 160x90 --frames 3 --orbit 15 --out ${_out}/sequence --dump-fragments ${_out}/sequence/f.txt > ${_out}/sequence.log && ${CMAKE_CURRENT_SOURCE_DIR}/sequence_frame_times.sh ${_sc} ${_out}/sequence 2")
set_tests_properties(systemc_sequence_frame_times PROPERTIES LABELS "systemc;scene")

# The same for a glTF file's sequence and a Cornell box lit by its Ke lamp (16 light samples).
add_test(NAME systemc_sequence_frame_times_gltf
  COMMAND sh -c "$<TARGET_FILE:brdfsim> scene ${PROJECT_SOURCE_DIR}/scenes/gltf/clearcoat.gltf --engine golden --size 160x90 --frames 2 --out ${_out}/sequence_gltf --dump-fragments ${_out}/sequence_gltf/f.txt > ${_out}/sequence_gltf.log && ${CMAKE_CURRENT_SOURCE_DIR}/sequence_frame_times.sh ${_sc} ${_out}/sequence_gltf 2")
set_tests_properties(systemc_sequence_frame_times_gltf PROPERTIES LABELS "systemc;scene")

# An FST of a short run is readable and holds the output port.
add_test(NAME systemc_fst
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fst_check.sh ${_sc} ${_out}/fst)
set_tests_properties(systemc_fst PROPERTIES LABELS "systemc")

# Bad options are refused with exit code 2 and a message naming the value.
add_test(NAME systemc_bad_options
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_options.sh ${_sc} ${_out}/bad)
set_tests_properties(systemc_bad_options PROPERTIES LABELS "systemc")

# Both TLM fidelities give, byte for byte, `brdfsim eval --engine rtl`'s results for the default
# scene's fragment stream, in the same cycles.
add_test(NAME systemc_tlm_scene
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tlm_vs_harness.sh $<TARGET_FILE:brdf_tlm>
          $<TARGET_FILE:brdfsim> ${PROJECT_SOURCE_DIR}/scenes/default.json ${_out}/tlm_scene)
add_test(NAME systemc_tlm_scene_gltf
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tlm_vs_harness.sh $<TARGET_FILE:brdf_tlm>
          $<TARGET_FILE:brdfsim> ${PROJECT_SOURCE_DIR}/scenes/gltf/clearcoat.gltf ${_out}/tlm_gltf)
add_test(NAME systemc_tlm_scene_cornell
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tlm_vs_harness.sh $<TARGET_FILE:brdf_tlm>
          $<TARGET_FILE:brdfsim> ${PROJECT_SOURCE_DIR}/scenes/obj/cornell.obj ${_out}/tlm_cornell)
set_tests_properties(systemc_tlm_scene_gltf systemc_tlm_scene_cornell PROPERTIES LABELS "systemc;scene")
# Bad options: exit code 2 and a message naming the value.
add_test(NAME systemc_tlm_bad_options
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tlm_bad_options.sh $<TARGET_FILE:brdf_tlm> ${_out}/tlm_bad)
set_tests_properties(systemc_tlm_scene systemc_tlm_bad_options PROPERTIES LABELS "systemc")

# SystemC prints its banner to stderr before sc_main; keep the test logs to the reports.
set_tests_properties(systemc_random_1e6 systemc_4units_first_free systemc_4units_rr
                     systemc_fragments_vs_harness systemc_scene_vs_harness systemc_fst
                     systemc_sequence_frame_times systemc_sequence_frame_times_gltf
                     systemc_tlm_scene_gltf systemc_tlm_scene_cornell
                     systemc_bad_options systemc_tlm_scene systemc_tlm_bad_options
  PROPERTIES ENVIRONMENT "SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1")
