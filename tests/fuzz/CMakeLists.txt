# libFuzzer targets, built with GLINT_FUZZ=ON (clang). scripts/fuzz builds and runs them.

add_executable(gltf_loader_fuzz gltf_loader_fuzz.cpp)
target_link_libraries(gltf_loader_fuzz PRIVATE glint_scene glint_accel)
target_compile_options(gltf_loader_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(gltf_loader_fuzz PRIVATE -fsanitize=fuzzer)
