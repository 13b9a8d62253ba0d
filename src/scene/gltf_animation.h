#pragma once

// Internal to the glTF loader: animations read, checked and sampled at a time (glTF 3.11).

#include <optional>
#include <string>
#include <vector>

#include "scene/gltf_animation_pointer.h"
#include "scene/gltf_context.h"
#include "scene/keyframes.h"
#include "scene/scene.h"

namespace glint::gltf {

/// One animated property: of a node ("translation", "rotation", "scale" or "weights"), or,
/// through KHR_animation_pointer, of anything `pointer` resolves to (`path` is then the
/// pointer's text and `node` -1; pointers to a node's transform or weights become node
/// channels).
struct Channel {
    int node = -1;
    std::string path;
    Keyframes keys;
    std::optional<PointerTarget> pointer;
};

/// A glTF animation, checked. One that is not valid glTF keeps no channels and says why.
struct Animation {
    std::string name;
    std::vector<Channel> channels;
    std::size_t channels_ignored = 0;  ///< Paths and pointers glint does not animate.
    std::string problem;               ///< Empty when it can be played.
};

/// Reads every animation of the file. One that is not valid glTF is warned about, not refused:
/// it matters only when it is played.
std::vector<Animation> read_animations(const Context& ctx);

/// What `glint info` says of each animation.
std::vector<AnimationInfo> describe_animations(const std::vector<Animation>& animations);

/// The last key time of the animations `choice` names (as pose_nodes plays them), in seconds.
double played_duration(const Context& ctx, const std::vector<Animation>& animations,
                       const std::string& choice);

/// Whether any channel of the animations changes a material (through KHR_animation_pointer):
/// then the materials are read again at each pose.
bool animates_materials(const std::vector<Animation>& animations);

/// Samples the animations `choice` names ("" or an index: that one; a name; "all": every one at
/// once) at `time` seconds and writes the results into `model`: its nodes (translation,
/// rotation, scale, weights) and whatever pointer channels target; ctx.model must be `model`.
/// Throws, naming the file, for a choice that does not exist (listing those that do) and for an
/// animation it plays that is not valid glTF.
void pose_nodes(const Context& ctx, const std::vector<Animation>& animations,
                const std::string& choice, double time, tinygltf::Model& model);

}  // namespace glint::gltf
