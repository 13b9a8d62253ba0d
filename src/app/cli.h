#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "accel/sequence_bvh.h"
#include "frame/frame_region.h"
#include "image/pixel_window.h"

namespace glint {

/// What --env and its companions asked for.
struct EnvironmentArgs {
    enum class Kind { scene_default, none, constant, sky, map };
    Kind kind = Kind::scene_default;
    glm::vec3 radiance{0.0f};     ///< Kind::constant.
    std::filesystem::path file;   ///< Kind::map: an equirectangular image.
    float intensity = 1.0f;       ///< --env-intensity: multiplies whichever environment is used.
    float rotate_degrees = 0.0f;  ///< --env-rotate: about +Y, right-handed.
    float sun_elevation_degrees = 35.0f;  ///< --sun-elevation, for Kind::sky.
};

/// What --background asked for (its "transparent" sets RenderArgs::transparent instead).
struct BackgroundArgs {
    enum class Kind { automatic, env, color };
    /// automatic: a neutral grey behind the default studio lighting, else the environment.
    Kind kind = Kind::automatic;
    glm::vec3 color{0.0f};  ///< Kind::color: linear radiance.
};

/// --frames F0-F1: the frames of an animation to render, both ends included.
struct FrameRange {
    int first = 0, last = 0;
    bool operator==(const FrameRange&) const = default;
};

/// `glint render` arguments.
struct RenderArgs {
    /// The inputs: one scene, or a batch rendered each to `output`/NAME.FORMAT.
    std::vector<std::filesystem::path> scenes;
    std::filesystem::path scene;   ///< The scene being rendered (one of `scenes`).
    std::filesystem::path output;  ///< An image, a name with a run of # (--turntable), a folder.
    bool batch = false;            ///< `output` is a folder (several scenes, or it ends in /).
    std::string format = "png";    ///< --format of a batch's images: png or exr.
    int width = 0, height = 0;     ///< 0 = the camera's default resolution.
    int spp = 16;
    int threads = 0;
    std::string camera = "0";
    int scene_index = -1;
    uint64_t seed = 0;
    float exposure = 0.0f;
    std::string tonemap = "neutral";
    bool quiet = false;
    bool timings = false;               ///< --timings: print each stage's wall-clock time.
    bool save_partial = false;          ///< On SIGINT/SIGTERM, write what was rendered so far.
    std::string integrator = "path";    ///< path, direct, ao, normals, albedo or depth.
    int max_depth = 64;                 ///< Path tracer bounces after the first hit.
    EnvironmentArgs environment;        ///< --env and its companions.
    std::optional<PixelWindow> region;  ///< --region X0,Y0,X1,Y1; unset = the whole frame.
    std::optional<TileChoice> tile;     ///< --tile I/N, the alternative to --region.
    float clamp = 0.0f;                 ///< --clamp: largest sample component; 0 = off.
    bool transparent = false;           ///< --transparent: escaped camera rays are alpha 0.
    std::string filter = "box";         ///< --filter: box, gaussian or mitchell.
    float filter_radius = 0.0f;         ///< --filter-radius in pixels; 0 = the default.
    float noise = 0.0f;                 ///< --noise: adaptive sampling threshold; 0 = off.
    double time = 0.0;                  ///< --time: render budget in seconds; 0 = off.
    float split_budget = 0.0f;          ///< --split-budget: BVH pre-splitting; 0 = off.
    BackgroundArgs background;          ///< --background: what escaped camera rays show.
    bool fit = false;                   ///< --fit: move the scene's camera to frame the model.
    int turntable = 0;                  ///< --turntable N: N views orbiting the model; 0 = off.
    std::optional<double> anim_time;    ///< --anim-time: seconds into the animation; unset = off.
    std::optional<FrameRange> frames;   ///< --frames F0-F1: an animation sequence; unset = off.
    double fps = 24.0;                  ///< --fps: frames per second of --frames (time = F / fps).
    BvhUpdate bvh_update = BvhUpdate::automatic;  ///< --bvh-update: refit or rebuild per frame.
    std::string animation;                        ///< --animation: index, name or "all"; empty = 0.
    std::string variant;  ///< --variant: KHR_materials_variants name or index.
};

/// The --spp cap when --noise or --time is given without --spp.
constexpr int uncapped_spp = 65536;

/// `glint info` arguments.
struct InfoArgs {
    std::filesystem::path scene;
    int scene_index = -1;
};

/// `glint bench` arguments.
struct BenchArgs {
    std::filesystem::path scene;
    int width = 512, height = 512;
    int threads = 0;
    std::string camera = "0";
    int repeat = 5;
    bool json = false;
    float split_budget = 0.0f;   ///< --split-budget: glint's BVH pre-splitting; 0 = off.
    bool embree_robust = false;  ///< --embree-robust: also race Embree's robust mode.
};

/// `glint merge` arguments.
struct MergeArgs {
    std::vector<std::filesystem::path> parts;
    std::filesystem::path output;
    bool quiet = false;
};

/// `glint check` arguments.
struct CheckArgs {
    std::filesystem::path input;    ///< A JSON manifest or a folder of X.gltf + X.golden.*.
    std::filesystem::path out_dir;  ///< New renders and diffs; empty = a fresh temporary folder.
    std::filesystem::path report;   ///< HTML report; empty = none.
    std::filesystem::path junit;    ///< JUnit XML; empty = none.
    bool update = false;            ///< Bless new renders as goldens (failing cases, or all).
    bool all = false;               ///< With update: every case, not only failing ones.
    int jobs = 1;                   ///< Cases rendered at once.
    std::vector<std::string> only;  ///< --case: run only these cases.
    std::string shard;              ///< --shard I/N: run only that share of the cases.
    std::vector<std::filesystem::path> collect;  ///< --collect: report these shards' results.
};

/// The parsed command line: exactly one of the commands, or an exit code when parsing already
/// finished the job (--help, --version: 0; a usage error: 2, with the message printed).
struct CommandLine {
    std::optional<RenderArgs> render;
    std::optional<InfoArgs> info;
    std::optional<BenchArgs> bench;
    std::optional<MergeArgs> merge;
    std::optional<CheckArgs> check;
    std::optional<int> exit_code;
};

CommandLine parse_command_line(int argc, const char* const* argv);

}  // namespace glint
