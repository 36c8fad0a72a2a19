# The scene renderer (issues 6, 13): scene, OBJ and MTL parsing, ray casting through Embree,
# culling, dedup, shading through the unit, images and reports. The parsers do no rendering, so a
# fuzzer can link them alone.
find_package(tinyobjloader REQUIRED)  # Debian libtinyobjloader-dev
find_package(embree 3 REQUIRED)       # Debian libembree-dev
find_package(assimp REQUIRED)         # Debian libassimp-dev (glTF 2.0)

add_library(brdf_scene_parse STATIC
  emitters.cpp
  gltf_load.cpp
  obj_check.cpp
  obj_load.cpp
  scene_args.cpp
  scene_parse.cpp
)
target_include_directories(brdf_scene_parse PUBLIC ${PROJECT_SOURCE_DIR})
# The double-precision build of tinyobjloader: vertices reach the renderer as written.
target_link_libraries(brdf_scene_parse PUBLIC nlohmann_json::nlohmann_json
                      tinyobjloader::tinyobjloader_double PRIVATE assimp::assimp)
target_compile_options(brdf_scene_parse PRIVATE -Wall -Wextra -Wpedantic)
# JSON and scene-file reading (the OBJ and glTF parsers are Debian's libraries): -O1, as for
# brdfsim's commands.
target_compile_options(brdf_scene_parse PRIVATE -O1)

add_library(brdf_scene STATIC
  geometry.cpp
  image.cpp
  render.cpp
  scene_report.cpp
  scene_setup.cpp
  sequence.cpp
  unit_lookup.cpp
)
target_link_libraries(brdf_scene PUBLIC brdf_scene_parse brdf_sim PRIVATE embree Threads::Threads)
# verilated_types.h (through sim/harness.hpp) trips -Wunused-parameter.
target_compile_options(brdf_scene PRIVATE -Wall -Wextra -Wno-unused-parameter)
