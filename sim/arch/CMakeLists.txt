# The trade-off of the architectures (`brdfsim tradeoff`: sweeps, Yosys, nextpnr, plots) and
# the commands of the architectures. Their Verilated models come from sim/verilate.cmake.
add_library(brdf_arch STATIC
  cmd_arch.cpp
  knob_report.cpp
  pnr_wrapper.cpp
  tradeoff.cpp
  tradeoff_plots.cpp
  tool_run.cpp
)
target_link_libraries(brdf_arch PUBLIC brdf_sim)
target_compile_options(brdf_arch PRIVATE -Wall -Wextra -Wno-unused-parameter)
