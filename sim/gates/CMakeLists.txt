# The gate engine (`--engine gates`): Yosys netlists evaluated bit-sliced by C++ generated,
# compiled and loaded at run time, and what the energy estimate reads of a Liberty library.
add_library(brdf_gates STATIC
  codegen.cpp
  energy.cpp
  gate_engine.cpp
  liberty.cpp
  load_gate_unit.cpp
  netlist.cpp
)
target_link_libraries(brdf_gates PUBLIC brdf_flow ${CMAKE_DL_LIBS})
# The plug-in is compiled with this compiler against the checkout's headers.
target_compile_definitions(brdf_gates PRIVATE BRDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              BRDF_CXX="${CMAKE_CXX_COMPILER}")
target_compile_options(brdf_gates PRIVATE -Wall -Wextra -Wno-unused-parameter)
