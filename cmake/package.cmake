# The installable package: `cmake --install BUILD --prefix P` puts the golden model
# library (every architecture of the registry, the formats) in P/lib/libbrdf_model.a, its headers
# in P/include/brdf/ (#include <brdf/golden.hpp>), a CMake package (find_package(brdfsim),
# target brdfsim::model) and P/lib/pkgconfig/brdfsim.pc. Plain C++17 and threads: nothing
# Verilated, no SystemC, no other library of this tree (brdf_model links none).
include(CMakePackageConfigHelpers)

set(BRDF_PKG_CMAKE_DIR lib/cmake/brdfsim)
set_target_properties(brdf_model PROPERTIES EXPORT_NAME model)
target_compile_features(brdf_model PUBLIC cxx_std_17)
install(TARGETS brdf_model EXPORT brdfsimTargets ARCHIVE DESTINATION lib
        INCLUDES DESTINATION include)
# The model's own headers, flat, as they include one another ("formats.hpp"); analysis/ and gen/
# are the tree's tools, not the library's interface.
file(GLOB brdf_model_headers ${PROJECT_SOURCE_DIR}/model/*.hpp)
install(FILES ${brdf_model_headers} ${PROJECT_SOURCE_DIR}/model/arch_manifest.def
        DESTINATION include/brdf)
install(EXPORT brdfsimTargets NAMESPACE brdfsim:: DESTINATION ${BRDF_PKG_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/brdfsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/brdfsimConfig.cmake INSTALL_DESTINATION ${BRDF_PKG_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/brdfsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
configure_file(${CMAKE_CURRENT_LIST_DIR}/brdfsim.pc.in ${PROJECT_BINARY_DIR}/package/brdfsim.pc
               @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/brdfsimConfig.cmake
              ${PROJECT_BINARY_DIR}/package/brdfsimConfigVersion.cmake
        DESTINATION ${BRDF_PKG_CMAKE_DIR})
install(FILES ${PROJECT_BINARY_DIR}/package/brdfsim.pc DESTINATION lib/pkgconfig)
