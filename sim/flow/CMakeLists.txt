# The tool flow of the trade-off (`brdfsim tradeoff`): every architecture's sweep, Yosys,
# nextpnr on generated harnesses, the tables and plots. The Verilated models come from
# sim/verilate.cmake.
add_library(brdf_flow STATIC
  knob_report.cpp
  pnr_wrapper.cpp
  tradeoff.cpp
  tradeoff_plots.cpp
  tool_run.cpp
)
target_link_libraries(brdf_flow PUBLIC brdf_sim)
target_compile_options(brdf_flow PRIVATE -Wall -Wextra -Wno-unused-parameter)
