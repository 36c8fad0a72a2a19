# An outside project that uses the installed golden model (tests/package/package_test.sh builds
# it against a temporary prefix): find_package(brdfsim) and brdfsim::model, nothing else.
cmake_minimum_required(VERSION 3.16)
project(brdf_consumer LANGUAGES CXX)
find_package(brdfsim 0.17 REQUIRED)
add_executable(brdf_consumer main.cpp)
target_link_libraries(brdf_consumer PRIVATE brdfsim::model)
