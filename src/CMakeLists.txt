# One library per module, linked in the allowed direction of docs/architecture.md's module graph.
# A wrong-way call into a module's .cpp fails to link; a wrong-way #include (also of a header
# without a .cpp) fails the `layering` test, which reads every include line in src/.

add_library(glint_base base/huge_pages.cpp base/memory.cpp base/parallel_for.cpp)
target_include_directories(glint_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_base PUBLIC glm::glm Threads::Threads)

add_library(glint_geometry geometry/triangle.cpp)
target_link_libraries(glint_geometry PUBLIC glint_base)

add_library(glint_accel accel/bvh.cpp accel/presplit.cpp accel/sequence_bvh.cpp accel/wide_bvh.cpp
  accel/instanced_bvh.cpp)
target_link_libraries(glint_accel PUBLIC glint_geometry)
# 8-wide node tests in one AVX2 register instead of two SSE halves (same results). PUBLIC, so
# that every part of the program is compiled for the same instruction set.
if(GLINT_AVX2)
  target_compile_options(glint_accel PUBLIC -mavx2 -mfma)
endif()

add_library(glint_image image/film.cpp image/image_io.cpp image/image_compare.cpp image/tonemap.cpp
  image/atomic_write.cpp image/exr_parts.cpp image/mipmap.cpp image/channel_image.cpp
  image/temp_file.cpp)
target_link_libraries(glint_image PUBLIC glint_base PRIVATE PkgConfig::OIIO)

# A frame in parts: --region/--tile, the tile grid, checking that parts fit, merging them.
add_library(glint_frame frame/frame_region.cpp frame/frame_tiling.cpp frame/part_check.cpp
  frame/frame_merge.cpp)
target_link_libraries(glint_frame PUBLIC glint_image)

add_library(glint_scene
  scene/scene.cpp scene/texture.cpp scene/gltf_loader.cpp scene/gltf_file.cpp
  scene/gltf_accessors.cpp scene/gltf_meshes.cpp scene/gltf_materials.cpp scene/gltf_textures.cpp
  scene/gltf_draco.cpp scene/gltf_meshopt.cpp scene/gltf_extensions.cpp
  scene/gltf_attribute_types.cpp scene/gltf_instancing.cpp scene/gltf_nodes.cpp
  scene/gltf_morph_targets.cpp scene/gltf_skins.cpp scene/keyframes.cpp scene/gltf_animation.cpp
  scene/gltf_animation_pointer.cpp
  scene/tangents.cpp scene/gltf_variants.cpp)
target_link_libraries(glint_scene PUBLIC glint_geometry glint_image
                      PRIVATE TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer
                              nlohmann_json::nlohmann_json)

add_library(glint_render
  render/camera.cpp render/surface.cpp render/material_eval.cpp render/tracer.cpp
  render/punctual_light.cpp render/area_lights.cpp render/path_integrator.cpp
  render/debug_integrator.cpp render/bsdf.cpp render/metal_rough_bsdf.cpp render/dielectric.cpp render/shadow_rays.cpp render/dispersion.cpp render/coat_layer.cpp
  render/sheen_layer.cpp render/sheen.cpp render/microfacet.cpp render/anisotropic_albedo.cpp render/parallel.cpp
  render/renderer.cpp render/sampler.cpp render/distribution.cpp render/environment.cpp render/environment_map.cpp
  render/sky.cpp render/studio.cpp render/framing.cpp render/pixel_filter.cpp
  render/pixel_accumulator.cpp render/anisotropy.cpp render/specular_glossiness.cpp
  render/thin_film.cpp render/scene_bvh.cpp render/baked_table.cpp)
target_link_libraries(glint_render PUBLIC glint_scene glint_accel glint_image Threads::Threads)

add_library(glint_bench bench/alternating_medians.cpp bench/ray_sets.cpp bench/bench_runner.cpp)
target_link_libraries(glint_bench PUBLIC glint_render)
if(GLINT_HAS_EMBREE)
  target_sources(glint_accel PRIVATE accel/embree_accelerator.cpp)
  target_link_libraries(glint_accel PRIVATE embree)
  target_compile_definitions(glint_bench PRIVATE GLINT_HAS_EMBREE)
endif()

# glint check: golden-image regression testing (manifests, comparison, reports).
add_library(glint_check
  check/manifest.cpp check/manifest_settings.cpp check/case_compare.cpp check/render_jobs.cpp
  check/case_report.cpp check/html_report.cpp check/junit_report.cpp check/bless.cpp
  check/shards.cpp)
target_link_libraries(glint_check PUBLIC glint_image PRIVATE nlohmann_json::nlohmann_json)

# The git commit, for glint --version: regenerated at every build, rewritten only on change.
add_custom_target(glint_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_library(glint_app
  app/build_info.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp
  app/cli.cpp app/cli_checks.cpp app/render_flags.cpp app/render_outputs.cpp
  app/render_command.cpp app/info_command.cpp app/progress_display.cpp
  app/interrupt_watcher.cpp app/bench_command.cpp app/environment_setup.cpp
  app/render_settings.cpp app/merge_command.cpp app/check_command.cpp app/stage_times.cpp)
target_link_libraries(glint_app PUBLIC glint_render glint_frame glint_bench glint_check
                      PRIVATE CLI11::CLI11
                      nlohmann_json::nlohmann_json)
add_dependencies(glint_app glint_build_info)

add_executable(glint app/main.cpp)
target_link_libraries(glint PRIVATE glint_app)
set_target_properties(glint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Rewrites src/render/baked/ from the code that derives its tables (render/baked_table.h).
add_executable(glint-bake-tables app/bake_tables_main.cpp)
target_link_libraries(glint-bake-tables PRIVATE glint_render)
set_target_properties(glint-bake-tables PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Micro-benchmarks of the kernels (Google Benchmark), when the library is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(glint-microbench bench/microbench_main.cpp)
  target_link_libraries(glint-microbench PRIVATE glint_accel benchmark::benchmark)
  set_target_properties(glint-microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
