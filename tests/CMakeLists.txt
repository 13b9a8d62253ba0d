find_package(GTest REQUIRED)
include(GoogleTest)

# glint_test(NAME SOURCES... ) builds one GoogleTest executable and registers its tests; each is
# then linked to the one module it tests (and through it what that module needs), so a test
# cannot lean on a module above the one it tests.
# Tests run with the repository's root as working directory, so paths like scenes/ resolve.
function(glint_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLINT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300)
endfunction()

glint_test(geometry_test geometry/triangle_test.cpp geometry/aabb_test.cpp
           geometry/ray_offset_test.cpp geometry/finite_test.cpp)
target_link_libraries(geometry_test PRIVATE glint_geometry)
glint_test(base_test base/huge_pages_test.cpp)
target_link_libraries(base_test PRIVATE glint_base)
glint_test(accel_test accel/bvh_test.cpp accel/presplit_test.cpp accel/wide_bvh_test.cpp
           accel/wide_bvh_kernels_test.cpp accel/watertight_test.cpp accel/instanced_bvh_test.cpp)
target_link_libraries(accel_test PRIVATE glint_accel)
if(GLINT_HAS_EMBREE)
  glint_test(embree_test accel/embree_accelerator_test.cpp)
  target_link_libraries(embree_test PRIVATE glint_accel)
endif()
# GCC silently drops a prefetch-only helper that it deems free of effects (it did, for a whole
# session of measurements): check that the traversal's prefetches reach the machine code.
find_program(OBJDUMP_EXECUTABLE objdump)
if(OBJDUMP_EXECUTABLE AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME WideBvh.TraversalPrefetchesInTheBinary
           COMMAND sh -c "${OBJDUMP_EXECUTABLE} -d '$<TARGET_FILE:glint_accel>' | grep -q prefetcht0")
endif()
glint_test(render_test render/camera_test.cpp render/renderer_test.cpp render/parallel_test.cpp
           render/surface_test.cpp render/cbox_test.cpp render/bsdf_test.cpp render/layered_bsdf_test.cpp
           render/anisotropic_bsdf_test.cpp render/iridescent_bsdf_test.cpp
           render/furnace_test.cpp
           render/scale_test.cpp render/nan_test.cpp render/region_test.cpp
           render/material_eval_test.cpp render/debug_integrator_test.cpp render/pixel_filter_test.cpp
           render/film_render_test.cpp render/pixel_accumulator_test.cpp render/sampler_test.cpp
           render/loaded_scene_test.cpp render/framing_test.cpp render/studio_test.cpp
           render/anisotropic_ggx_test.cpp render/anisotropy_test.cpp
           render/specular_glossiness_test.cpp render/thin_film_test.cpp render/dielectric_test.cpp
           render/diffuse_transmission_test.cpp render/dispersion_test.cpp
           render/shadow_rays_test.cpp render/instancing_test.cpp render/baked_table_test.cpp
           render/scene_bvh_test.cpp)
target_link_libraries(render_test PRIVATE glint_render)
glint_test(image_test image/image_io_test.cpp image/tonemap_test.cpp image/exr_parts_test.cpp)
target_link_libraries(image_test PRIVATE glint_image)
glint_test(frame_test frame/frame_tiling_test.cpp frame/frame_region_test.cpp
           frame/part_check_test.cpp)
target_link_libraries(frame_test PRIVATE glint_frame)
glint_test(app_test app/render_settings_test.cpp app/render_flags_test.cpp app/render_outputs_test.cpp
           app/stage_times_test.cpp app/environment_setup_test.cpp)
target_link_libraries(app_test PRIVATE glint_app CLI11::CLI11 nlohmann_json::nlohmann_json
                      PkgConfig::OIIO)
glint_test(scene_test scene/gltf_file_test.cpp scene/gltf_accessors_test.cpp
           scene/gltf_meshes_test.cpp scene/gltf_materials_test.cpp scene/gltf_loader_test.cpp
           scene/gltf_draco_test.cpp scene/gltf_meshopt_test.cpp scene/gltf_textures_test.cpp
           scene/gltf_quantization_test.cpp scene/gltf_skin_test.cpp scene/gltf_morph_test.cpp
           scene/gltf_animation_test.cpp scene/keyframes_test.cpp
           scene/texture_test.cpp scene/tangents_test.cpp scene/gltf_variants_test.cpp)
target_link_libraries(scene_test PRIVATE glint_scene meshoptimizer::meshoptimizer
                      nlohmann_json::nlohmann_json)
# Golden images: one CTest per case of tests/golden/manifest.json, each `glint check --case`;
# new renders, diffs and an HTML report per case land in <build>/test_output/golden/.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/golden/manifest.json golden_manifest)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS golden/manifest.json)
string(JSON golden_count LENGTH "${golden_manifest}" cases)
math(EXPR golden_last "${golden_count} - 1")
set(golden_out ${PROJECT_BINARY_DIR}/test_output/golden)
foreach(i RANGE ${golden_last})
  string(JSON golden_name GET "${golden_manifest}" cases ${i} name)
  add_test(NAME Golden.${golden_name}
           COMMAND glint check ${CMAKE_CURRENT_SOURCE_DIR}/golden/manifest.json --case ${golden_name}
                   --out ${golden_out} --report ${golden_out}/${golden_name}.html)
  set_tests_properties(Golden.${golden_name} PROPERTIES TIMEOUT 300)
endforeach()

# The command line as a user meets it: exit codes, messages, untouched outputs.
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/cli_test.sh $<TARGET_FILE:glint>
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/cli)
set_tests_properties(cli PROPERTIES TIMEOUT 300)
add_test(NAME faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/faults_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/faults)
set_tests_properties(faults PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
glint_test(bench_test bench/bench_test.cpp)
target_link_libraries(bench_test PRIVATE glint_bench)

# Environment lighting: distributions, maps, the sky, and --env files written with OIIO.
glint_test(environment_test render/distribution_test.cpp render/environment_test.cpp
           render/sky_test.cpp)
target_link_libraries(environment_test PRIVATE glint_render PkgConfig::OIIO)
add_test(NAME cli_env COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/env_cli_test.sh $<TARGET_FILE:glint>
         ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/cli_env)
set_tests_properties(cli_env PROPERTIES TIMEOUT 300)
add_test(NAME batch_turntable COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/batch_turntable_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/batch_turntable)
set_tests_properties(batch_turntable PROPERTIES TIMEOUT 300)
# A one-node Slurm cluster started for the test renders a frame through scripts/cluster/:
# label "cluster" (ctest -L cluster, or -LE cluster to leave it out); skipped (exit 77) without
# slurm-wlm and munge, or without root.
add_test(NAME slurm_cluster COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/slurm_cluster)
set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS cluster
                     RUN_SERIAL TRUE)
# scripts/cluster/'s Kubernetes files against the API schema (kubernetes-validate, strict); label
# "cluster"; skipped (exit 77) when the validator could not be installed.
add_test(NAME k8s_validate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/k8s_validate_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/k8s_validate)
set_tests_properties(k8s_validate PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS cluster)
# The install and the .deb render from outside both trees like the build; the manual page is
# complete. Skipped (exit 77) for the package part when dpkg-dev is missing.
add_test(NAME install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/install_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/install
         ${PROJECT_BINARY_DIR})
set_tests_properties(install PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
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
# glint check: the comparison on synthetic images, manifests, and the command end to end.
glint_test(check_test check/case_compare_test.cpp check/manifest_test.cpp
           check/render_jobs_test.cpp check/shards_test.cpp)
target_link_libraries(check_test PRIVATE glint_check nlohmann_json::nlohmann_json PkgConfig::OIIO)
add_test(NAME check_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check/check_cli_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/check_cli)
set_tests_properties(check_cli PROPERTIES TIMEOUT 300)
# The HTML report in headless Chromium; skipped (77) only where Chromium is not installed.
add_test(NAME check_shard COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check/check_shard_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/check_shard)
set_tests_properties(check_shard PROPERTIES TIMEOUT 300)
add_test(NAME check_report_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check/check_report_browser_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/check_browser)
set_tests_properties(check_report_browser PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
add_test(NAME check_noise COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check/check_noise_test.sh
         $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/check_noise)
set_tests_properties(check_noise PROPERTIES TIMEOUT 300)

# The house's rules: every #include in src/ and tests/ follows docs/architecture.md's module
# graph, and every relative link in the Markdown docs resolves.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering COMMAND ${Python3_EXECUTABLE}
         ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME doc_links COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-doc-links
         ${PROJECT_SOURCE_DIR})
