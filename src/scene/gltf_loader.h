#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace glint {

/// What to take from a glTF file.
struct LoadOptions {
    int scene = -1;  ///< Index of the glTF scene; -1 = the file's default scene.
    /// Seconds into the animation at which to pose the nodes; unset: the file's own transforms.
    std::optional<double> anim_time;
    /// With anim_time, which animation plays: an index, a name, or "all"; empty = 0.
    std::string animation;
    /// KHR_materials_variants: the variant to render, by name or index; empty = none (each
    /// primitive's own material).
    std::string variant;
    /// Bytes the flattened scene may take; 0 = the memory the system has available.
    std::size_t memory_budget = 0;
    /// Threads that decode the textures' images (0 = all); the scene is the same for any number.
    int threads = 0;
};

/// Loads a .gltf or .glb file (told apart by content, not extension) and flattens the chosen
/// scene into world space. Throws Error naming the file and the problem (UsageError for a
/// variant the file does not have); recoverable oddities
/// (skipped primitives, unreadable optional textures) are recorded in Scene::warnings.
Scene load_gltf(const std::filesystem::path& file, const LoadOptions& options = {});

namespace gltf {
struct Context;
}

/// A glTF file read once and posed at any time of its animation, for a sequence of frames: the
/// parsed file, its materials and textures and its decoded meshes are kept, and each pose
/// walks the node graph again, moves cameras and lights, and re-places the mesh instances whose
/// transform, morph weights or joints changed (the others keep their vertices, which the same
/// inputs would give again). Every pose is, bit for bit, the scene load_gltf gives with that
/// anim_time: each pose writes every property the played channels animate, then places alike.
class AnimatedGltf {
  public:
    /// Loads as load_gltf does, posed at options.anim_time.
    AnimatedGltf(const std::filesystem::path& file, const LoadOptions& options);
    ~AnimatedGltf();
    AnimatedGltf(const AnimatedGltf&) = delete;
    AnimatedGltf& operator=(const AnimatedGltf&) = delete;

    const Scene& scene() const { return scene_; }
    /// Poses the scene at `time` seconds of options.animation. Its materials, textures and
    /// triangle count stay; positions, normals, tangents, bounds, cameras and lights change.
    /// A warning an earlier pose gave is not added again.
    void pose(double time);
    /// The played animation's length in seconds (its last key; with "all", the longest).
    double animation_duration() const;
    /// How many mesh instances the last pose placed (all of them at the first).
    std::size_t instances_placed() const;
    /// The scene, moved out; the object is then spent.
    Scene release() && { return std::move(scene_); }
    /// Frees what only later poses use (the parsed file with its buffers, the decoded meshes,
    /// the placements), keeping the scene: a render of one pose calls it before it builds the
    /// BVH. pose(), animation_duration() and instances_placed() must not be called after.
    void forget_poses();

  private:
    struct State;
    gltf::Context context();
    /// Walks the node graph as the model is posed now and places what it holds.
    void place();

    std::unique_ptr<State> state_;
    Scene scene_;
};

/// The extensions the file declares (extensionsUsed, then any only in extensionsRequired), read
/// from its JSON alone: this works for files that load_gltf refuses for an extension too.
/// Throws Error for a file whose container or JSON cannot be read.
std::vector<ExtensionUse> gltf_extensions(const std::filesystem::path& file);

}  // namespace glint
