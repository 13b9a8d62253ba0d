cmake_minimum_required(VERSION 3.22)
project(glint VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The watertight intersector relies on exact IEEE symmetry (a x b == -(b x a)); fused
# multiply-adds would break it, so contraction is off everywhere.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)

find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake config references a missing opencv4 folder; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
# Embree is optional: with it, `glint bench` measures glint's BVH side by side with Embree's.
find_package(embree 3 QUIET)
set(GLINT_HAS_EMBREE ${embree_FOUND})
message(STATUS "Embree 3 for glint bench: ${GLINT_HAS_EMBREE}")
find_package(Threads REQUIRED)

add_subdirectory(src)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
