#include "scene/gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "scene/gltf_accessors.h"
#include "scene/gltf_choice.h"
#include "scene/gltf_json.h"

namespace glint::gltf {
namespace {

/// A problem that makes an animation unplayable (not the whole file unreadable).
struct Invalid {
    std::string what;
};

/// "animation 2 'Walk'", as messages name an animation.
std::string animation_name(const tinygltf::Model& model, int a) {
    return item_name("animation", std::size_t(a), model.animations[std::size_t(a)].name);
}

/// Values per key of each path (weights: the target mesh's morph target count).
std::size_t path_width(const Context& ctx, const std::string& path, int node,
                       const std::string& who) {
    if (path == "translation" || path == "scale") return 3;
    if (path == "rotation") return 4;
    const tinygltf::Node& n = ctx.model.nodes[std::size_t(node)];
    const bool has_mesh = n.mesh >= 0 && std::size_t(n.mesh) < ctx.model.meshes.size();
    const std::size_t targets =
        has_mesh && !ctx.model.meshes[std::size_t(n.mesh)].primitives.empty()
            ? ctx.model.meshes[std::size_t(n.mesh)].primitives[0].targets.size()
            : 0;
    if (targets == 0)
        throw Invalid{who + ": animates the weights of node " + std::to_string(node) +
                      ", whose mesh has no morph targets"};
    return targets;
}

/// Reads an accessor, turning the accessor reader's error into this animation's problem.
std::vector<float> read_keys(const Context& ctx, int accessor, int components,
                             const std::string& who) {
    try {
        return read_floats(ctx, accessor, components);
    } catch (const Error& e) {
        std::string what = e.what();
        if (what.rfind(ctx.file + ": ", 0) == 0) what.erase(0, ctx.file.size() + 2);
        throw Invalid{who + ": " + what};
    }
}

Interpolation interpolation(const std::string& name, const std::string& who) {
    if (name == "LINEAR" || name.empty()) return Interpolation::linear;
    if (name == "STEP") return Interpolation::step;
    if (name == "CUBICSPLINE") return Interpolation::cubic_spline;
    throw Invalid{who + ": unknown interpolation '" + name + "'"};
}

/// Sampler `s`'s keys for a channel on `path`, checked: finite, strictly increasing times and
/// finite values, as many as the interpolation needs.
Keyframes read_sampler(const Context& ctx, const tinygltf::Animation& anim, int s,
                       const std::string& path, std::size_t width, const std::string& who) {
    const tinygltf::AnimationSampler& sampler = anim.samplers[std::size_t(s)];
    Keyframes keys;
    keys.width = width;
    keys.quaternion = path == "rotation";
    keys.interpolation = interpolation(sampler.interpolation, who);
    keys.times = read_keys(ctx, sampler.input, 1, who + " input");
    if (keys.times.empty()) throw Invalid{who + ": input has no keys"};
    for (std::size_t k = 0; k < keys.times.size(); ++k) {
        if (!std::isfinite(keys.times[k]))
            throw Invalid{who + ": input time " + std::to_string(k) + " is " +
                          number(keys.times[k]) + ", not a finite number"};
        if (k > 0 && !(keys.times[k] > keys.times[k - 1]))
            throw Invalid{who + ": input times are not strictly increasing (key " +
                          std::to_string(k) + " at " + number(keys.times[k]) + " s after " +
                          number(keys.times[k - 1]) + " s)"};
    }
    // Weights are scalars, one per morph target and key; the others one element per key.
    keys.values =
        read_keys(ctx, sampler.output, path == "weights" ? 1 : int(width), who + " output");
    for (std::size_t i = 0; i < keys.values.size(); ++i)
        if (!std::isfinite(keys.values[i]))
            throw Invalid{who + ": output value " + std::to_string(i) + " is " +
                          number(keys.values[i]) + ", not a finite number"};
    const std::size_t per_key = keys.interpolation == Interpolation::cubic_spline ? 3 : 1;
    if (path == "weights" && keys.values.size() % width != 0)
        throw Invalid{who + ": output has " + std::to_string(keys.values.size()) +
                      " weights, not a multiple of the target's " + std::to_string(width) +
                      " morph targets"};
    const std::size_t elements = keys.values.size() / width;
    if (elements != keys.times.size() * per_key)
        throw Invalid{who + ": output has " + std::to_string(elements) + " values for " +
                      std::to_string(keys.times.size()) + " keys; " +
                      (per_key == 3 ? "CUBICSPLINE needs 3 per key (in-tangent, value, "
                                      "out-tangent)"
                                    : "it needs 1 per key")};
    return keys;
}

/// The KHR_animation_pointer pointer of a channel's target, or "" when it has none.
std::string pointer_text(const tinygltf::AnimationChannel& ch) {
    const auto ext = ch.target_extensions.find("KHR_animation_pointer");
    if (ext == ch.target_extensions.end()) return "";
    const tinygltf::Value& pointer = member(ext->second, "pointer");
    return pointer.IsString() ? pointer.Get<std::string>() : "";
}

/// How many components the sampler's output accessor has (0 when it has none).
std::size_t output_components(const tinygltf::Model& model, const tinygltf::AnimationSampler& s) {
    if (s.output < 0 || std::size_t(s.output) >= model.accessors.size()) return 0;
    const int n = tinygltf::GetNumComponentsInType(uint32_t(model.accessors[s.output].type));
    return n > 0 ? std::size_t(n) : 0;
}

/// The morph target count of mesh `m`'s first primitive (0 for none).
std::size_t morph_targets(const tinygltf::Model& model, int m) {
    if (m < 0 || std::size_t(m) >= model.meshes.size()) return 0;
    const auto& prims = model.meshes[std::size_t(m)].primitives;
    return prims.empty() ? 0 : prims[0].targets.size();
}

/// Reads animation `a`'s channels, throwing Invalid for anything that is not valid glTF. A
/// pointer glint does not animate is warned about once and its channel ignored.
void read_channels(const Context& ctx, int a, Animation& out, std::set<std::string>& warned) {
    const tinygltf::Animation& anim = ctx.model.animations[std::size_t(a)];
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
        const tinygltf::AnimationChannel& ch = anim.channels[c];
        const std::string who = animation_name(ctx.model, a) + " channel " + std::to_string(c);
        static const std::set<std::string> paths = {"translation", "rotation", "scale", "weights"};
        if (ch.target_path != "pointer" && !paths.count(ch.target_path)) {
            ctx.warn(who + ": unknown target path '" + ch.target_path + "'; ignored");
            ++out.channels_ignored;
            continue;
        }
        if (ch.sampler < 0 || std::size_t(ch.sampler) >= anim.samplers.size())
            throw Invalid{who + ": sampler " + std::to_string(ch.sampler) + " does not exist"};
        const std::string sampler_who = who + " sampler " + std::to_string(ch.sampler);
        int node = ch.target_node;
        std::string path = ch.target_path;
        std::optional<PointerTarget> pointer;
        if (path == "pointer") {
            const std::string text = pointer_text(ch);
            std::string why = "is missing";
            pointer =
                text.empty()
                    ? std::nullopt
                    : resolve_pointer(ctx.model, text,
                                      output_components(ctx.model, anim.samplers[ch.sampler]), why);
            if (!pointer) {
                const std::string what =
                    "KHR_animation_pointer " + (text.empty() ? "pointer" : "'" + text + "'");
                if (warned.insert(what).second)
                    ctx.warn(who + ": " + what + " " + why + "; ignored");
                ++out.channels_ignored;
                continue;
            }
            // A node's transform or weights: the node channel it is.
            if (pointer->kind == PointerTarget::Kind::node) {
                node = int(pointer->index);
                path = pointer->path[0];
                pointer.reset();
            } else if (pointer->kind == PointerTarget::Kind::mesh) {
                const std::size_t targets = morph_targets(ctx.model, int(pointer->index));
                if (targets == 0)
                    throw Invalid{who + ": animates the weights of mesh " +
                                  std::to_string(pointer->index) + ", which has no morph targets"};
                pointer->width = targets;
                out.channels.push_back(
                    {-1, text, read_sampler(ctx, anim, ch.sampler, "weights", targets, sampler_who),
                     pointer});
                continue;
            } else {
                out.channels.push_back(
                    {-1, text,
                     read_sampler(ctx, anim, ch.sampler, "pointer", pointer->width, sampler_who),
                     pointer});
                continue;
            }
        }
        if (node < 0 || std::size_t(node) >= ctx.model.nodes.size())
            throw Invalid{who + ": target node " + std::to_string(node) + " does not exist"};
        // glTF 3.11: "When a node is targeted for animation, only TRS properties MAY be
        // present"; which transform the author meant cannot be told, so it is not guessed.
        if (path != "weights" && ctx.model.nodes[std::size_t(node)].matrix.size() == 16)
            throw Invalid{who + ": target node " + std::to_string(node) +
                          " has a matrix (glTF: an animated node must use translation, "
                          "rotation and scale)"};
        const std::size_t width = path_width(ctx, path, node, who);
        out.channels.push_back(
            {node, path, read_sampler(ctx, anim, ch.sampler, path, width, sampler_who), {}});
    }
}

/// The animations `choice` names, by index.
std::vector<std::size_t> chosen(const Context& ctx, const std::vector<Animation>& animations,
                                const std::string& choice) {
    std::vector<std::size_t> out;
    if (choice == "all") {
        for (std::size_t a = 0; a < animations.size(); ++a) out.push_back(a);
        return out;
    }
    const std::string wanted = choice.empty() ? "0" : choice;
    std::vector<std::string> names;
    for (const Animation& a : animations) names.push_back(a.name);
    const std::optional<std::size_t> a = pick(names, wanted);
    if (!a) ctx.fail(no_such_item("animation", wanted, names));
    out.push_back(*a);
    return out;
}

}  // namespace

std::vector<Animation> read_animations(const Context& ctx) {
    std::vector<Animation> out(ctx.model.animations.size());
    std::set<std::string> warned;
    for (std::size_t a = 0; a < out.size(); ++a) {
        out[a].name = ctx.model.animations[a].name;
        try {
            read_channels(ctx, int(a), out[a], warned);
        } catch (const Invalid& e) {
            out[a].channels.clear();
            out[a].problem = e.what;
            ctx.warn(e.what + "; the animation cannot be played");
        }
    }
    return out;
}

double played_duration(const Context& ctx, const std::vector<Animation>& animations,
                       const std::string& choice) {
    double end = 0.0;
    for (std::size_t a : chosen(ctx, animations, choice))
        for (const Channel& c : animations[a].channels)
            end = std::max(end, double(c.keys.times.back()));
    return end;
}

bool animates_materials(const std::vector<Animation>& animations) {
    for (const Animation& a : animations)
        for (const Channel& c : a.channels)
            if (c.pointer && c.pointer->animates_materials()) return true;
    return false;
}

std::vector<AnimationInfo> describe_animations(const std::vector<Animation>& animations) {
    static const std::vector<std::string> order = {"translation", "rotation", "scale", "weights"};
    std::vector<AnimationInfo> out;
    for (const Animation& a : animations) {
        AnimationInfo info;
        info.name = a.name;
        info.channels = a.channels.size() + a.channels_ignored;
        info.problem = a.problem;
        std::map<int, std::set<std::string>> paths_of;  // node -> what moves it
        std::vector<int> nodes;
        std::vector<std::string> pointers;
        for (const Channel& c : a.channels) {
            info.duration = std::max(info.duration, double(c.keys.times.back()));
            if (c.pointer) {
                pointers.push_back(c.path);
                continue;
            }
            if (paths_of[c.node].empty()) nodes.push_back(c.node);
            paths_of[c.node].insert(c.path);
        }
        // Nodes grouped by the same set of paths, in the order the groups first appear.
        std::vector<std::pair<std::string, int>> groups;
        for (int n : nodes) {
            std::string what;
            for (const std::string& p : order)
                if (paths_of[n].count(p)) what += (what.empty() ? "" : ", ") + p;
            auto it = std::find_if(groups.begin(), groups.end(),
                                   [&](const auto& g) { return g.first == what; });
            if (it == groups.end())
                groups.push_back({what, 1});
            else
                ++it->second;
        }
        for (const auto& [what, count] : groups)
            info.targets += (info.targets.empty() ? "" : "; ") + std::to_string(count) +
                            (count == 1 ? " node: " : " nodes: ") + what;
        if (!pointers.empty()) {
            info.targets += (info.targets.empty() ? "" : "; ") + std::to_string(pointers.size()) +
                            (pointers.size() == 1 ? " pointer: " : " pointers: ");
            for (std::size_t k = 0; k < pointers.size(); ++k)
                info.targets += (k ? ", " : "") + pointers[k];
        }
        out.push_back(info);
    }
    return out;
}

void pose_nodes(const Context& ctx, const std::vector<Animation>& animations,
                const std::string& choice, double time, tinygltf::Model& model) {
    for (std::size_t a : chosen(ctx, animations, choice)) {
        if (!animations[a].problem.empty()) ctx.fail(animations[a].problem);
        for (const Channel& c : animations[a].channels) {
            const std::vector<double> v = sample(c.keys, time);
            if (c.pointer) {
                write_pointer(model, *c.pointer, v);
                continue;
            }
            tinygltf::Node& node = model.nodes[std::size_t(c.node)];
            if (c.path == "translation")
                node.translation = v;
            else if (c.path == "rotation")
                node.rotation = v;
            else if (c.path == "scale")
                node.scale = v;
            else
                node.weights = v;
        }
    }
}

}  // namespace glint::gltf
