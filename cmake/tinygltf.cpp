// tinygltf's implementation, compiled from Debian's header for the sanitizer and fuzz builds
// (see the top-level CMakeLists.txt). Images reach glint as encoded bytes and are decoded by
// OpenImageIO, so stb_image is left out.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
