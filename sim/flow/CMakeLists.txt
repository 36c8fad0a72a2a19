# The tool flows: `brdfsim emit` (a configuration as IP), the trade-off (`brdfsim tradeoff`: every architecture's sweep, Yosys, nextpnr
# on generated harnesses, the tables and plots), formal and mutate. The Verilated models come
# from the model cache (sim/models/).
add_library(brdf_flow STATIC
  asic.cpp
  emit.cpp
  emit_text.cpp
  emit_vectors.cpp
  formal.cpp
  mutate.cpp
  design.cpp
  design_report.cpp
  design_search.cpp
  knob_report.cpp
  pnr_wrapper.cpp
  tradeoff.cpp
  tradeoff_cache.cpp
  tradeoff_plots.cpp
  tradeoff_progress.cpp
  tradeoff_tools.cpp
)
target_link_libraries(brdf_flow PUBLIC brdf_sim)
target_compile_definitions(brdf_flow PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(brdf_flow PRIVATE -Wall -Wextra -Wno-unused-parameter)
