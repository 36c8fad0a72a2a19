cmake_minimum_required(VERSION 3.16)
project(brdfsim VERSION 0.17.0 LANGUAGES CXX)

# Release by default: verilate() compiles the model at -O0 otherwise (27x slower sweeps).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)  # SystemC 2.3.4 from Debian is built for C++17
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Compiles go through ccache when it is installed (scripts/install-deps.sh installs it): a rebuild,
# or a second clone on the same machine, compiles only what changed. Paths are hashed relative to
# the checkout (CCACHE_BASEDIR), so another clone's Verilated files hit too.
option(BRDF_CCACHE "Compile through ccache when it is installed" ON)
find_program(BRDF_CCACHE_PROGRAM ccache)
if(BRDF_CCACHE AND BRDF_CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      ${BRDF_CCACHE_PROGRAM})
endif()

option(BRDF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(BRDF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Before any add_subdirectory(), so that tests defined in subsystems register with CTest.
enable_testing()

find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT})  # the SystemC model only
find_package(Catch2 2 REQUIRED)

# ---- model/: plain C++, no Verilator, no SystemC -----------------------------------------
# brdf_model: the golden model of every configuration, the installed package.
add_library(brdf_model STATIC
  model/acos_frontend.cpp
  model/arch.cpp
  model/arch_fit.cpp
  model/arch_registry.cpp
  model/arch_spec.cpp
  model/e2l.cpp
  model/faithful.cpp
  model/correct.cpp
  model/quad.cpp
  model/chebyshev.cpp
  model/coeff_table.cpp
  model/golden.cpp
  model/metrics.cpp
  model/nearest.cpp
  model/reference.cpp
)
# In the tree "model/golden.hpp"; installed, <brdf/golden.hpp> (cmake/package.cmake).
target_include_directories(brdf_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:include>)
target_compile_options(brdf_model PRIVATE -Wall -Wextra -Wpedantic)
# GMP (libgmp-dev) decides the exact reference's rare near-midpoint cases (model/nearest.cpp).
find_library(BRDF_GMP_LIBRARY gmp)
if(NOT BRDF_GMP_LIBRARY)
  message(FATAL_ERROR "GMP not found: run scripts/install-deps.sh (libgmp-dev)")
endif()
target_link_libraries(brdf_model PUBLIC Threads::Threads gmp)
include(cmake/package.cmake)

# brdf_model_tools: the model's tools, the fits and analyses and the generators of every file
# the RTL reads.
add_library(brdf_model_tools STATIC
  model/analysis/border_report.cpp
  model/analysis/error_budget.cpp
  model/analysis/fit_search.cpp
  model/analysis/hard_cases.cpp
  model/analysis/hardest.cpp
  model/gen/generated.cpp
  model/gen/rom_pkg.cpp
  model/gen/rtl_pkg.cpp
)
target_link_libraries(brdf_model_tools PUBLIC brdf_model)
target_compile_options(brdf_model_tools PRIVATE -Wall -Wextra -Wpedantic)

# ---- rtl/: the configurations CMake knows (lint, Icarus, Yosys tests; model-<name> targets) --
include(sim/verilate.cmake)

# ---- sim/ ---------------------------------------------------------------------------------
# sim/util/: files, processes, timing, caches and the bad-input error; plain C++, so the SystemC
# executable links it too.
add_library(brdf_util STATIC
  sim/util/fs.cpp
  sim/util/hash.cpp
  sim/util/process.cpp
  sim/util/provenance.cpp
)
target_include_directories(brdf_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_util PUBLIC nlohmann_json::nlohmann_json)
target_compile_options(brdf_util PRIVATE -Wall -Wextra -Wpedantic)
# The caches' default home (util::cache_root()) without XDG_CACHE_HOME; the commit every report's
# provenance names (util::provenance(): git at run time, this configure-time value without it).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty
                OUTPUT_VARIABLE BRDF_BUILD_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
target_compile_definitions(brdf_util PRIVATE BRDF_BUILD_DIR="${PROJECT_BINARY_DIR}"
                           BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BRDF_BUILD_COMMIT="${BRDF_BUILD_COMMIT}")

# brdf_models: the model cache and make_rtl_unit(). No Verilator header: each model and its
# harness (sim/harness_impl.hpp, sim/models/unit_plugin.cpp) are compiled at run time, with this
# compiler and, in a sanitizer build, its sanitizer flags (part of every model's key).
if(BRDF_SANITIZE)
  set(BRDF_PLUGIN_FLAGS "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all")
else()
  set(BRDF_PLUGIN_FLAGS "")
endif()
add_library(brdf_models STATIC
  sim/models/config_rtl.cpp
  sim/models/model_cache.cpp
  sim/rtl_units.cpp
)
target_include_directories(brdf_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_models PUBLIC brdf_model_tools brdf_util ${CMAKE_DL_LIBS})
target_compile_definitions(brdf_models PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BRDF_CXX="${CMAKE_CXX_COMPILER}" BRDF_PLUGIN_FLAGS="${BRDF_PLUGIN_FLAGS}"
                           BRDF_LANES=${BRDF_LANES})
target_compile_options(brdf_models PRIVATE -Wall -Wextra -Wpedantic)

# brdf_sim: the sweep engine, the regression sets, the reports, the bench and waveforms, over
# the RtlUnit interface.
add_library(brdf_sim STATIC
  sim/bench.cpp
  sim/regression.cpp
  sim/sweep.cpp
  sim/sweep_checkpoint.cpp
  sim/sweep_merge.cpp
  sim/sweep_report.cpp
  sim/wave.cpp
  sim/report/docs_pages.cpp
  sim/report/docs_tables.cpp
  sim/report/paper_report.cpp
  sim/report/plot.cpp
)
target_include_directories(brdf_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_sim PUBLIC brdf_models nlohmann_json::nlohmann_json)
target_compile_options(brdf_sim PRIVATE -Wall -Wextra)
# The report writers and the checkpoint files: JSON and text, no hot loop; -O1 as for brdfsim.
set_source_files_properties(sim/sweep_checkpoint.cpp sim/sweep_merge.cpp sim/sweep_report.cpp
                            sim/report/docs_pages.cpp sim/report/docs_tables.cpp
                            PROPERTIES COMPILE_OPTIONS -O1)

# Subsystems with their own lists: the trade-off flow, the scene renderer, SystemC.
add_subdirectory(sim/flow)
add_subdirectory(sim/gates)
add_subdirectory(sim/scene)
add_subdirectory(sim/systemc)

# Input parsing of the CLI, in a library so tests and fuzzers link it too.
add_library(brdf_cli STATIC
  sim/cli/eval_parse.cpp
  sim/cli/ranges.cpp
)
target_link_libraries(brdf_cli PUBLIC brdf_sim)
target_compile_options(brdf_cli PRIVATE -Wall -Wextra -Wno-unused-parameter)

add_executable(brdfsim
  sim/cli/main.cpp
  sim/cli/cmd_info.cpp
  sim/cli/cmd_coeffs.cpp
  sim/cli/cmd_gen.cpp
  sim/cli/cmd_paper.cpp
  sim/cli/cmd_sweep.cpp
  sim/cli/cmd_eval.cpp
  sim/cli/cmd_wave.cpp
  sim/cli/cmd_merge.cpp
  sim/cli/cmd_bench.cpp
  sim/cli/cmd_budget.cpp
  sim/cli/cmd_hardest.cpp
  sim/cli/cmd_borders.cpp
  sim/cli/cmd_scene.cpp
  sim/cli/cmd_tradeoff.cpp
  sim/cli/cmd_design.cpp
  sim/cli/cmd_formal.cpp
  sim/cli/cmd_models.cpp
  sim/cli/cmd_emit.cpp
  sim/cli/cmd_mutate.cpp
  sim/cli/cmd_energy.cpp
  sim/cli/cmd_docs.cpp
)
target_link_libraries(brdfsim PRIVATE brdf_cli brdf_scene brdf_flow brdf_gates)
target_compile_options(brdfsim PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(brdfsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# brdfsim's own files are its commands: options and dispatch, no hot loop (the sweep's code is in
# the libraries, at -O3). Each includes header-only CLI11 and nlohmann/json, whose inline code
# took most of its compile time, once per file: as two unity files at -O1 they cost 30 CPU s
# instead of 239 (ccache off, GCC 12). Editing one command recompiles its half.
set_target_properties(brdfsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 11)
target_compile_options(brdfsim PRIVATE -O1)
# bench finds the Icarus test bench and the SystemC executable through these.
target_compile_definitions(brdfsim PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                           BRDF_BINARY_DIR="${PROJECT_BINARY_DIR}")

# The models of every manifest configuration, built into the model cache ahead of use:
# model-<name> for one, models for all (the RTL tests' fixture builds them the same way).
add_custom_target(models COMMAND brdfsim models --arch all USES_TERMINAL)
foreach(name ${BRDF_ARCH_NAMES})
  add_custom_target(model-${name} COMMAND brdfsim models --arch ${name} USES_TERMINAL)
endforeach()

# ---- tests/ -------------------------------------------------------------------------------
add_subdirectory(tests)
