#include "app/render_flags.h"

#include <CLI/CLI.hpp>
#include <charconv>

#include "app/cli_checks.h"
#include "app/render_settings.h"
#include "frame/frame_region.h"

namespace glint {
namespace {

using Type = SettingType;

/// The shortest text that reads back as the same float.
std::string float_text(float v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return std::string(text, ec == std::errc() ? end : text);
}

/// The shortest text that reads back as the same double: a sequence frame's time F / fps,
/// given back to --anim-time, renders the same frame.
std::string double_text(double v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return std::string(text, ec == std::errc() ? end : text);
}

/// Everything --env and its companions chose; a map by its file's identity, so that parts lit
/// by different copies of the same map still match.
std::string environment_text(const EnvironmentArgs& env) {
    using Kind = EnvironmentArgs::Kind;
    std::string kind;
    switch (env.kind) {
        case Kind::scene_default:
            kind = "default";
            break;
        case Kind::none:
            kind = "none";
            break;
        case Kind::constant:
            kind = float_text(env.radiance.x) + "," + float_text(env.radiance.y) + "," +
                   float_text(env.radiance.z);
            break;
        case Kind::sky:
            kind = "sky, sun elevation " + float_text(env.sun_elevation_degrees);
            break;
        case Kind::map:
            kind = "map " + file_identity(env.file);
            break;
    }
    return kind + ", intensity " + float_text(env.intensity) + ", rotate " +
           float_text(env.rotate_degrees);
}

std::string background_text(const RenderArgs& r) {
    using Kind = BackgroundArgs::Kind;
    switch (r.background.kind) {
        case Kind::automatic:
            return "auto";
        case Kind::env:
            return "env";
        case Kind::color:
            break;
    }
    const glm::vec3 c = r.background.color;
    return float_text(c.x) + "," + float_text(c.y) + "," + float_text(c.z);
}

// The table. Each entry's `add` is the whole of the flag's command-line behaviour; its order is
// --help's. Flags whose attribute is empty do not change pixel values: threads, the BVH's
// pre-splitting, what is printed, and which part of the frame is rendered (merge checks that
// itself). --time is not recorded either: a clock cannot promise which samples a render took,
// so it is refused with --region and --tile, and its image says its spp in glint:spp.
constexpr RenderFlag table[] = {
    {"res", Type::string, "glint:resolution",
     [](const RenderArgs&, glm::ivec2 size) {
         return std::to_string(size.x) + "x" + std::to_string(size.y);
     },
     "64x32", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option_function<std::string>(
                "--res", [&r](const std::string& s) { parse_resolution(s, r.width, r.height); },
                "Output size WxH (default: 1280x720 or the camera's aspect)")
             ->check(resolution_validator());
     }},
    {"spp", Type::integer, "glint:spp",
     [](const RenderArgs& r, glm::ivec2) { return std::to_string(r.spp); }, "7", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--spp", r.spp, "Samples per pixel")->check(CLI::Range(1, 1 << 20));
     }},
    {"threads", Type::integer, "", nullptr, "3", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--threads", r.threads, "Worker threads (default: all cores)")
             ->check(CLI::Range(1, 4096));
     }},
    {"camera", Type::string_or_integer, "glint:camera",
     [](const RenderArgs& r, glm::ivec2) { return r.camera; }, "1", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--camera", r.camera,
                        "Camera: index in depth-first node order, or node name");
     }},
    {"split-budget", Type::number, "", nullptr, "1", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--split-budget", r.split_budget,
                        "Extra BVH pieces per triangle for cutting long, slanted triangles (0-16, "
                        "default 0: off); the image does not change")
             ->check(CLI::Range(0.0f, 16.0f));
     }},
    {"scene", Type::integer, "glint:scene_index",
     [](const RenderArgs& r, glm::ivec2) { return std::to_string(r.scene_index); }, "0", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--scene", r.scene_index, "glTF scene index (default: the file's default)")
             ->check(CLI::NonNegativeNumber);
     }},
    {"seed", Type::integer, "glint:seed",
     [](const RenderArgs& r, glm::ivec2) { return std::to_string(r.seed); }, "3", "",
     [](CLI::App& cli, RenderArgs& r) { cli.add_option("--seed", r.seed, "Random seed"); }},
    {"exposure", Type::number, "glint:exposure",
     [](const RenderArgs& r, glm::ivec2) { return float_text(r.exposure); }, "1.5", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--exposure", r.exposure, "Exposure in stops, for PNG output")
             ->check(CLI::Range(-64.0f, 64.0f));
     }},
    {"tonemap", Type::string, "glint:tonemap",
     [](const RenderArgs& r, glm::ivec2) { return r.tonemap; }, "agx", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--tonemap", r.tonemap,
                        "PNG tone curve: neutral (Khronos PBR Neutral, default), aces, agx or none")
             ->check(CLI::IsMember({"neutral", "aces", "agx", "none"}));
     }},
    {"quiet", Type::none, "", nullptr, "", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_flag("-q,--quiet", r.quiet, "No progress or stats output");
     }},
    {"timings", Type::none, "", nullptr, "", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_flag("--timings", r.timings,
                      "Print each stage's wall-clock time: load, environment, bvh, render, write");
     }},
    {"integrator", Type::string, "glint:integrator",
     [](const RenderArgs& r, glm::ivec2) { return r.integrator; }, "ao", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--integrator", r.integrator,
                        "path (default), direct, or a debugging view: ao, normals, albedo, depth")
             ->check(CLI::IsMember({"path", "direct", "ao", "normals", "albedo", "depth"}));
     }},
    {"max-depth", Type::integer, "glint:max_depth",
     [](const RenderArgs& r, glm::ivec2) { return std::to_string(r.max_depth); }, "3", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--max-depth", r.max_depth, "Path tracer bounces after the first hit")
             ->check(CLI::Range(0, 100000));
     }},
    {"env", Type::string, "glint:env",
     [](const RenderArgs& r, glm::ivec2) { return environment_text(r.environment); }, "none", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option_function<std::string>(
                "--env", [&r](const std::string& s) { parse_environment(s, r.environment); },
                "Environment: none, R,G,B (constant radiance), sky, or an equirectangular "
                "image file")
             ->check(CLI::Validator(
                 [](std::string& s) {
                     EnvironmentArgs e;
                     return parse_environment(s, e) ? std::string()
                                                    : "expected none, sky, R,G,B (finite, >= 0) "
                                                      "or an image file, got '" +
                                                          s + "'";
                 },
                 "none|R,G,B|sky|FILE"));
     }},
    {"env-intensity", Type::number, "glint:env", nullptr, "2", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--env-intensity", r.environment.intensity,
                        "Environment radiance multiplier (default 1)")
             ->check(finite_in(0.0f, 1e30f));
     }},
    {"env-rotate", Type::number, "glint:env", nullptr, "90", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--env-rotate", r.environment.rotate_degrees,
                        "Turn the environment about +Y, in degrees (right-handed)")
             ->check(finite_in(-1e6f, 1e6f));
     }},
    {"sun-elevation", Type::number, "glint:env", nullptr, "10", "--env sky",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--sun-elevation", r.environment.sun_elevation_degrees,
                        "Sun height above the horizon in degrees, for --env sky (default 35)")
             ->check(finite_in(0.0f, 90.0f));
     }},
    {"save-partial", Type::none, "", nullptr, "", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_flag("--save-partial", r.save_partial,
                      "When interrupted, write the rows rendered so far (others black)");
     }},
    {"region", Type::string, "", nullptr, "0,0,8,8", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option_function<std::string>(
                "--region", [&r](const std::string& s) { r.region = parse_region(s); },
                "Render only pixels x0 <= x < x1, y0 <= y < y1 of the frame")
             ->check(parser_validator(parse_region, "X0,Y0,X1,Y1 with x0 < x1, y0 < y1"));
     }},
    {"tile", Type::string, "", nullptr, "1/4", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option_function<std::string>(
                "--tile", [&r](const std::string& s) { r.tile = parse_tile(s); },
                "Render only tile I (0-based) of N balanced tiles (a grid)")
             ->check(parser_validator(parse_tile, "I/N with 0 <= I < N <= 65536"))
             ->excludes(cli.get_option("--region"));
     }},
    {"clamp", Type::number, "glint:clamp",
     [](const RenderArgs& r, glm::ivec2) { return float_text(r.clamp); }, "4", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--clamp", r.clamp,
                        "Scale each sample down to a largest component of at most X (biased)")
             ->check(positive_up_to(1e30));
     }},
    {"transparent", Type::boolean, "glint:transparent",
     [](const RenderArgs& r, glm::ivec2) { return std::string(r.transparent ? "true" : "false"); },
     "", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_flag("--transparent", r.transparent,
                      "Transparent background: alpha = coverage (PNG straight, EXR premultiplied)");
     }},
    {"filter", Type::string, "glint:filter",
     [](const RenderArgs& r, glm::ivec2) {
         return r.filter + ", radius " + float_text(r.filter_radius);
     },
     "mitchell", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--filter", r.filter, "Pixel filter: box (default), gaussian or mitchell")
             ->check(CLI::IsMember({"box", "gaussian", "mitchell"}));
     }},
    {"filter-radius", Type::number, "glint:filter", nullptr, "1", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--filter-radius", r.filter_radius,
                        "Filter radius in pixels (default box 0.5, gaussian 1.5, mitchell 2)")
             ->check(positive_up_to(16.0));
     }},
    {"noise", Type::number, "glint:noise",
     [](const RenderArgs& r, glm::ivec2) { return float_text(r.noise); }, "0.05", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--noise", r.noise,
                        "Adaptive sampling: stop a pixel at this relative error (e.g. 0.01)")
             ->check(positive_up_to(1.0));
     }},
    {"time", Type::number, "", nullptr, "5", "--spp 16",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--time", r.time,
                        "Time budget in seconds: render passes until it runs out (--spp caps)")
             ->check(positive_up_to(1e7))
             // Parts of one frame must take the same samples; a clock cannot promise that.
             ->excludes(cli.get_option("--region"))
             ->excludes(cli.get_option("--tile"));
     }},
    {"background", Type::string, "glint:background",
     [](const RenderArgs& r, glm::ivec2) { return background_text(r); }, "0.5,0.5,0.5", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option_function<std::string>(
                "--background",
                [&r](const std::string& s) {
                    if (s == "transparent") r.transparent = true;
                    parse_background(s, r.background);
                },
                "What escaped camera rays show: env, R,G,B (linear radiance) or transparent "
                "(default: grey behind the default studio lighting, else env)")
             ->check(parser_validator(
                 [](const std::string& s) {
                     BackgroundArgs b;
                     return parse_background(s, b);
                 },
                 "env, transparent or R,G,B (finite, >= 0)"));
     }},
    {"fit", Type::boolean, "glint:fit",
     [](const RenderArgs& r, glm::ivec2) { return std::string(r.fit ? "true" : "false"); }, "", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_flag("--fit", r.fit,
                      "Move the scene's camera, keeping its direction, so that the model fills 90% "
                      "of the frame (as the automatic camera does)");
     }},
    {"turntable", Type::integer, "glint:turntable",
     [](const RenderArgs& r, glm::ivec2) { return std::to_string(r.turntable); }, "4", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--turntable", r.turntable,
                        "Render N views orbiting the model about +Y; -o's run of # (added when "
                        "missing) takes the frame number")
             ->check(CLI::Range(1, 100000));
     }},
    {"anim-time", Type::number, "glint:anim_time",
     [](const RenderArgs& r, glm::ivec2) {
         return r.anim_time ? double_text(*r.anim_time) : std::string("none");
     },
     "0.5", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--anim-time", r.anim_time,
                        "Pose the scene at this many seconds into its animation (default: the "
                        "file's own transforms, no animation)")
             ->check(finite_in(0.0f, 1e9f));
     }},
    {"animation", Type::string_or_integer, "glint:animation",
     [](const RenderArgs& r, glm::ivec2) {
         // The choice alone: glint:anim_time says whether anything played.
         return r.animation.empty() ? std::string("0") : r.animation;
     },
     "all", "--anim-time 0.5",
     [](CLI::App& cli, RenderArgs& r) {
         // Needs --anim-time or --frames: checked with the other flags (render_command.cpp).
         cli.add_option("--animation", r.animation,
                        "Which animation --anim-time or --frames plays: index, name, or all "
                        "(default 0)");
     }},
    // A sequence's frame is the image --anim-time F / fps renders, attributes and all: what
    // changes the pixels is the time, which glint:anim_time records per frame.
    {"frames", Type::none, "", nullptr, "0-3", "-o seq_##.exr",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option_function<std::string>(
                "--frames",
                [&r](const std::string& s) {
                    FrameRange f;
                    parse_frames(s, f);
                    r.frames = f;
                },
                "Render animation frames F0 to F1 (or one frame F) at time F / --fps, each to "
                "-o's run of # as the zero-padded frame number (walk_####.png)")
             ->check(parser_validator(
                 [](const std::string& s) {
                     FrameRange f;
                     return parse_frames(s, f);
                 },
                 "F0-F1 or F: frame numbers from 0 to 10000000, F0 <= F1, at most 100000 frames"))
             ->excludes(cli.get_option("--anim-time"))
             ->excludes(cli.get_option("--turntable"));
     }},
    {"fps", Type::none, "", nullptr, "30", "-o seq_##.exr --frames 0-3",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--fps", r.fps, "Frames per second of --frames (default 24)")
             ->check(positive_up_to(1e6))
             ->needs(cli.get_option("--frames"));
     }},
    {"bvh-update", Type::none, "", nullptr, "rebuild", "-o seq_##.exr --frames 0-3",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--bvh-update", r.bvh_update,
                        "How --frames updates the BVH for each pose: auto (default: refit, "
                        "rebuild when the fit has worsened), refit or rebuild; the images do not "
                        "change")
             ->transform(CLI::CheckedTransformer(
                 std::map<std::string, BvhUpdate>{{"auto", BvhUpdate::automatic},
                                                  {"refit", BvhUpdate::refit},
                                                  {"rebuild", BvhUpdate::rebuild}}))
             ->needs(cli.get_option("--frames"));
     }},
    {"variant", Type::string_or_integer, "glint:variant",
     [](const RenderArgs& r, glm::ivec2) { return r.variant.empty() ? "none" : r.variant; },
     "beach", "",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--variant", r.variant,
                        "Which KHR_materials_variants variant to render: name or index (default: "
                        "none, each primitive's own material)");
     }},
    {"format", Type::none, "", nullptr, "exr", "-o batch/",
     [](CLI::App& cli, RenderArgs& r) {
         cli.add_option("--format", r.format,
                        "Image type of a batch's outputs (-o FOLDER/): png (default) or exr")
             ->check(CLI::IsMember({"png", "exr"}));
     }},
};

}  // namespace

std::span<const RenderFlag> render_flags() {
    return table;
}

std::vector<SettingSpec> manifest_settings() {
    std::vector<SettingSpec> out;
    for (const RenderFlag& f : table) out.push_back({f.name, f.manifest});
    return out;
}

void add_render_flags(CLI::App& render, RenderArgs& args) {
    for (const RenderFlag& f : table) f.add(render, args);
}

}  // namespace glint
