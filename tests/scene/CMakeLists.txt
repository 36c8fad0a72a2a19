# ---- scene renderer tests: parser errors, culling, dedup, RTL image == golden image ----------
# Debian's assimp-testmodels (scripts/install-deps.sh): OBJ/MTL files nobody here wrote.
set(BRDF_ASSIMP_OBJ_DIR /usr/share/assimp/models/OBJ)
if(NOT EXISTS ${BRDF_ASSIMP_OBJ_DIR}/spider.obj)
  message(FATAL_ERROR "${BRDF_ASSIMP_OBJ_DIR} missing: run scripts/install-deps.sh (assimp-testmodels)")
endif()
set(BRDF_ASSIMP_GLTF2_DIR /usr/share/assimp/models/glTF2)
add_executable(test_scene
  test_gltf.cpp
  test_obj.cpp
  test_scene_parse.cpp
  test_render.cpp
)
target_link_libraries(test_scene PRIVATE brdf_scene brdf_catch_main)
target_compile_definitions(test_scene PRIVATE BRDF_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
                           BRDF_ASSIMP_OBJ_DIR="${BRDF_ASSIMP_OBJ_DIR}"
                           BRDF_ASSIMP_GLTF2_DIR="${BRDF_ASSIMP_GLTF2_DIR}")
catch_discover_tests(test_scene PROPERTIES LABELS "scene")

add_test(NAME scene_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene_cli_test.sh $<TARGET_FILE:brdfsim> ${PROJECT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(scene_cli PROPERTIES LABELS "scene;cli")

# The bundled OBJ/MTL and glTF scenes are generated: regenerate them and require the committed files.
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_cmp "")
foreach(f obj/showcase.obj obj/showcase.mtl obj/cornell.obj obj/cornell.mtl gltf/clearcoat.gltf)
  string(APPEND _cmp " && cmp '${_gen}/${f}' '${PROJECT_SOURCE_DIR}/scenes/${f}'")
endforeach()
add_test(NAME scene_showcase_generated
  COMMAND sh -c "rm -rf '${_gen}' && python3 '${PROJECT_SOURCE_DIR}/scenes/obj/gen_obj_scenes.py' --out '${_gen}/obj' && python3 '${PROJECT_SOURCE_DIR}/scenes/gltf/gen_gltf_scenes.py' --out '${_gen}/gltf'${_cmp}")
set_tests_properties(scene_showcase_generated PROPERTIES LABELS "scene;gen")
