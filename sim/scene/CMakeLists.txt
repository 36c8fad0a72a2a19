# The scene renderer (issue 6): scene/OBJ parsing, ray casting, culling, dedup, shading through the
# unit, images and reports. The parser is pure (text in, Scene out) so a fuzzer can link it alone.
add_library(brdf_scene_parse STATIC
  scene_parse.cpp
)
target_include_directories(brdf_scene_parse PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(brdf_scene_parse PUBLIC nlohmann_json::nlohmann_json)
target_compile_options(brdf_scene_parse PRIVATE -Wall -Wextra -Wpedantic)

add_library(brdf_scene STATIC
  geometry.cpp
  image.cpp
  render.cpp
  scene_report.cpp
  unit_lookup.cpp
)
target_link_libraries(brdf_scene PUBLIC brdf_scene_parse brdf_sim)
# verilated_types.h (through sim/harness.hpp) trips -Wunused-parameter.
target_compile_options(brdf_scene PRIVATE -Wall -Wextra -Wno-unused-parameter)
