# The tool flow of the trade-off (`brdfsim tradeoff`): every architecture's sweep, Yosys,
# nextpnr on generated harnesses, the tables and plots. The Verilated models come from
# sim/verilate.cmake.
add_library(brdf_flow STATIC
  asic.cpp
  formal.cpp
  mutate.cpp
  knob_report.cpp
  pnr_wrapper.cpp
  tradeoff.cpp
  tradeoff_cache.cpp
  tradeoff_plots.cpp
  tradeoff_progress.cpp
  tradeoff_tools.cpp
)
target_link_libraries(brdf_flow PUBLIC brdf_sim ${CMAKE_DL_LIBS})
# mutate compiles sim/flow/mutant_plugin.cpp at run time with this compiler and these headers.
# The trade-off's default cache (without XDG_CACHE_HOME) lives in the build tree.
target_compile_definitions(brdf_flow PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BRDF_BUILD_DIR="${PROJECT_BINARY_DIR}"
                                             BRDF_CXX="${CMAKE_CXX_COMPILER}")
target_compile_options(brdf_flow PRIVATE -Wall -Wextra -Wno-unused-parameter)
