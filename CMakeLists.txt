cmake_minimum_required(VERSION 3.22)
project(glint VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Rebuilds (several worktrees, sanitizer builds) are much faster through ccache when present.
find_program(GLINT_CCACHE ccache)
if(GLINT_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GLINT_CCACHE})
endif()

# The watertight intersector relies on exact IEEE symmetry (a x b == -(b x a)); fused
# multiply-adds would break it, so contraction is off everywhere.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# scripts/test builds with warnings as errors, so that the tree stays warning-free; a plain build
# does not, so that a newer compiler's new warnings do not stop a user's build.
option(GLINT_WERROR "Treat compiler warnings as errors" OFF)
if(GLINT_WERROR)
  add_compile_options(-Werror)
endif()

option(GLINT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLINT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies GLINT_SANITIZE)"
       OFF)
if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(GLINT_SANITIZE ON)
  # Coverage feedback for every library; only the fuzz executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(GLINT_SANITIZE)
  # No recovery: a UBSan finding aborts, so the test (or fuzz input) that triggered it fails.
  set(glint_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${glint_sanitizers} -fno-omit-frame-pointer)
  add_link_options(${glint_sanitizers})
endif()

# AVX2 and FMA for the BVH's node tests: on by default when the building machine has them (the
# binary then needs them too); -DGLINT_AVX2=OFF gives a portable SSE2 build, whose slab tests
# round differently (docs/performance.md, "Build options").
include(CheckCXXSourceRuns)
check_cxx_source_runs(
  "int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  GLINT_HOST_HAS_AVX2)
option(GLINT_AVX2 "Test BVH nodes with AVX2 and FMA (the binary needs such a CPU)" ${GLINT_HOST_HAS_AVX2})
message(STATUS "AVX2 node tests: ${GLINT_AVX2}")

find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake config references a missing opencv4 folder; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
if(GLINT_SANITIZE)
  # Debian's libtinygltf.so is not instrumented, so ASan could not see its memory accesses nor
  # libFuzzer its coverage: compile the same header into the build instead.
  add_library(glint_tinygltf STATIC cmake/tinygltf.cpp)
  target_compile_definitions(glint_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE
                                                   TINYGLTF_NO_STB_IMAGE_WRITE)
  target_compile_options(glint_tinygltf PRIVATE -w)  # Third-party code: not our warnings.
  add_library(TinyGLTF::TinyGLTF ALIAS glint_tinygltf)
else()
  find_package(TinyGLTF REQUIRED)
endif()
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
# Google's Draco decodes KHR_draco_mesh_compression (Debian's libdraco-dev, 1.5).
find_package(draco REQUIRED)
# meshoptimizer decodes EXT_meshopt_compression (Debian's libmeshoptimizer-dev, 0.18).
find_package(meshoptimizer REQUIRED)
# Embree is optional: with it, `glint bench` measures glint's BVH side by side with Embree's.
find_package(embree 3 QUIET)
set(GLINT_HAS_EMBREE ${embree_FOUND})
message(STATUS "Embree 3 for glint bench: ${GLINT_HAS_EMBREE}")
find_package(Threads REQUIRED)

add_subdirectory(src)

# cmake --install build --prefix P: the program, its manual page, the bundled scenes and the
# documentation. glint needs nothing from the source or build tree at run time.
include(GNUInstallDirs)
install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
option(GLINT_INSTALL_MICROBENCH "Install glint-microbench too (when Google Benchmark was found)" OFF)
if(GLINT_INSTALL_MICROBENCH AND TARGET glint-microbench)
  install(TARGETS glint-microbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES docs/glint.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/glint/scenes)
install(FILES README.md CONTRIBUTING.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

# cpack -G DEB in the build folder: a .deb whose dependencies dpkg-shlibdeps reads from the
# libraries the binary links (OpenImageIO, tinygltf, Draco, meshoptimizer, ...).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glint)
set(CPACK_PACKAGE_VENDOR "glint")
set(CPACK_PACKAGE_CONTACT "glint maintainers <maintainers@glint.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CPU ray tracer for glTF 2.0 scenes, for terminals and CI")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(GLINT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
