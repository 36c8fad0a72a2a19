# ---- scene renderer tests: parser errors, culling, dedup, RTL image == golden image ----------
# Debian's assimp-testmodels (scripts/install-deps.sh): OBJ/MTL files nobody here wrote.
set(BRDF_ASSIMP_OBJ_DIR /usr/share/assimp/models/OBJ)
if(NOT EXISTS ${BRDF_ASSIMP_OBJ_DIR}/spider.obj)
  message(FATAL_ERROR "${BRDF_ASSIMP_OBJ_DIR} missing: run scripts/install-deps.sh (assimp-testmodels)")
endif()
add_executable(test_scene
  test_obj.cpp
  test_scene_parse.cpp
  test_render.cpp
)
target_link_libraries(test_scene PRIVATE brdf_scene brdf_catch_main)
target_compile_definitions(test_scene PRIVATE BRDF_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           BRDF_ASSIMP_OBJ_DIR="${BRDF_ASSIMP_OBJ_DIR}")
catch_discover_tests(test_scene PROPERTIES LABELS "scene")

add_test(NAME scene_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_cli_test.sh $<TARGET_FILE:brdfsim> ${PROJECT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(scene_cli PROPERTIES LABELS "scene;cli")

# The bundled OBJ/MTL showcase is generated: regenerate it and require the committed files.
add_test(NAME scene_showcase_generated
  COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/showcase' && python3 '${PROJECT_SOURCE_DIR}/scenes/obj/gen_obj_scenes.py' --out '${CMAKE_CURRENT_BINARY_DIR}/showcase' && cmp '${CMAKE_CURRENT_BINARY_DIR}/showcase/showcase.obj' '${PROJECT_SOURCE_DIR}/scenes/obj/showcase.obj' && cmp '${CMAKE_CURRENT_BINARY_DIR}/showcase/showcase.mtl' '${PROJECT_SOURCE_DIR}/scenes/obj/showcase.mtl'")
set_tests_properties(scene_showcase_generated PROPERTIES LABELS "scene;gen")
