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
  synthesis.cpp
  template.cpp
  tradeoff.cpp
  tradeoff_cache.cpp
  tradeoff_plots.cpp
  tradeoff_progress.cpp
  tradeoff_tools.cpp
)
target_link_libraries(brdf_flow PUBLIC brdf_sim)

# The committed flow scripts (templates/) compiled in as strings: a build product, regenerated
# whenever a template changes, so an installed brdfsim carries the very bytes of the tree.
file(GLOB flow_templates CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/templates/*)
set(flow_templates_hpp ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/flow/templates.hpp)
add_custom_command(
  OUTPUT ${flow_templates_hpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${flow_templates_hpp} "-DTEMPLATES=${flow_templates}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${flow_templates} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  COMMENT "Embedding sim/flow/templates"
  VERBATIM)
target_sources(brdf_flow PRIVATE ${flow_templates_hpp})
target_include_directories(brdf_flow PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(brdf_flow PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(brdf_flow PRIVATE -Wall -Wextra -Wno-unused-parameter)
# The flows drive tools and write JSON, text and scripts; their loops over vectors call the
# libraries (-O3). At -O1 their 18 files compile in about half the time (see the brdfsim note in
# the top CMakeLists.txt).
target_compile_options(brdf_flow PRIVATE -O1)
