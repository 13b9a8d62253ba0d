find_package(GTest REQUIRED)
include(GoogleTest)

# glint_test(NAME SOURCES... ) builds one GoogleTest executable and registers its tests.
# Tests run with the repository's root as working directory, so paths like scenes/ resolve.
function(glint_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE glint_app GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300)
endfunction()

glint_test(geometry_test geometry/triangle_test.cpp geometry/aabb_test.cpp
           geometry/watertight_test.cpp)
glint_test(accel_test accel/bvh_test.cpp accel/wide_bvh_test.cpp)
glint_test(render_test render/camera_test.cpp render/renderer_test.cpp render/parallel_test.cpp
           render/surface_test.cpp render/cbox_test.cpp render/bsdf_test.cpp render/furnace_test.cpp
           render/scale_test.cpp render/nan_test.cpp render/region_test.cpp
           render/material_eval_test.cpp render/debug_integrator_test.cpp render/pixel_filter_test.cpp render/film_render_test.cpp)
glint_test(image_test image/image_io_test.cpp image/tonemap_test.cpp image/frame_tiling_test.cpp
           image/exr_parts_test.cpp image/pixel_accumulator_test.cpp)
glint_test(app_test app/frame_region_test.cpp app/part_check_test.cpp app/render_settings_test.cpp)
glint_test(scene_test scene/gltf_loader_test.cpp scene/texture_test.cpp scene/tangents_test.cpp)
glint_test(golden_test golden/golden_test.cpp)

# The command line as a user meets it: exit codes, messages, untouched outputs.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh $<TARGET_FILE:glint>
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/cli)
set_tests_properties(cli PROPERTIES TIMEOUT 300)
add_test(NAME faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/faults_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/faults)
set_tests_properties(faults PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
glint_test(bench_test bench/bench_test.cpp)

# Environment lighting: distributions, maps, the sky, and --env files written with OIIO.
glint_test(environment_test render/distribution_test.cpp render/environment_test.cpp
           render/sky_test.cpp app/environment_setup_test.cpp)
target_link_libraries(environment_test PRIVATE PkgConfig::OIIO)
add_test(NAME cli_env COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/env_cli_test.sh $<TARGET_FILE:glint>
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/cli_env)
set_tests_properties(cli_env PROPERTIES TIMEOUT 300)
# One frame rendered in parts (--tile, --region) and merged: bit-identical to a full render;
# merge refuses gaps, overlaps and mismatched settings. The second runs the parts under GNU
# parallel and is skipped (exit 77) when parallel is not installed.
add_test(NAME distributed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/distributed_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/distributed)
add_test(NAME distributed_parallel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/distributed_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR}
         ${PROJECT_BINARY_DIR}/test_output/distributed_parallel parallel)
set_tests_properties(distributed distributed_parallel PROPERTIES TIMEOUT 120)
set_tests_properties(distributed_parallel PROPERTIES SKIP_RETURN_CODE 77)
