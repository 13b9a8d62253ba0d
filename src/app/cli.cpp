#include "app/cli.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/vec3.hpp>
#include <iostream>

#include "app/frame_region.h"
#include "app/version.h"
#include "image/image_io.h"
#include "image/tonemap.h"

namespace glint {
namespace {

constexpr int max_dimension = 32768;

/// Parses "WxH" into positive sizes no larger than max_dimension.
bool parse_resolution(const std::string& s, int& w, int& h) {
    const auto x = s.find_first_of("xX");
    if (x == std::string::npos) return false;
    auto parse = [](const char* b, const char* e, int& v) {
        auto [p, ec] = std::from_chars(b, e, v);
        return ec == std::errc() && p == e && v > 0 && v <= max_dimension;
    };
    return parse(s.data(), s.data() + x, w) && parse(s.data() + x + 1, s.data() + s.size(), h);
}

/// Parses "R,G,B" with finite, non-negative components.
bool parse_rgb(const std::string& s, glm::vec3& out) {
    float c[3];
    const char* p = s.data();
    const char* end = s.data() + s.size();
    for (int i = 0; i < 3; ++i) {
        auto [next, ec] = std::from_chars(p, end, c[i]);
        if (ec != std::errc() || !(c[i] >= 0.0f) || !std::isfinite(c[i])) return false;
        p = next;
        if (i < 2) {
            if (p == end || *p != ',') return false;
            ++p;
        }
    }
    if (p != end) return false;
    out = {c[0], c[1], c[2]};
    return true;
}

/// Parses --env: "none", "sky", "R,G,B" or an image file. A value with a comma that is neither a
/// colour nor an existing file is taken for a mistyped colour (a usage error), so that
/// "-1,0,0" or "1,1" is refused here rather than reported as a missing file.
bool parse_environment(const std::string& s, EnvironmentArgs& out) {
    using Kind = EnvironmentArgs::Kind;
    std::error_code ec;
    if (s == "none") {
        out.kind = Kind::none;
    } else if (s == "sky") {
        out.kind = Kind::sky;
    } else if (parse_rgb(s, out.radiance)) {
        out.kind = Kind::constant;
    } else if (s.empty() || (s.find(',') != std::string::npos && !std::filesystem::exists(s, ec))) {
        return false;
    } else {
        out.kind = Kind::map;
        out.file = s;
    }
    return true;
}

/// Accepts a finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finite_in(float lo, float hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) {
            float v;
            auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec == std::errc() && p == s.data() + s.size() && std::isfinite(v) && v >= lo &&
                v <= hi)
                return std::string();
            char range[64];
            std::snprintf(range, sizeof range, "from %g to %g", double(lo), double(hi));
            return "expected a finite number " + std::string(range) + ", got '" + s + "'";
        },
        "NUMBER");
}

CLI::Validator resolution_validator() {
    return CLI::Validator(
        [](std::string& s) {
            int w, h;
            return parse_resolution(s, w, h)
                       ? std::string()
                       : "expected WxH with sizes 1 to 32768, got '" + s + "'";
        },
        "WxH");
}

/// A number in (0, max].
CLI::Validator positive_up_to(double max) {
    return CLI::Validator(
        [max](std::string& s) {
            double v = 0.0;
            auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec == std::errc() && end == s.data() + s.size() && v > 0.0 && v <= max)
                return std::string();
            char text[96];
            std::snprintf(text, sizeof text, "expected a number above 0 and at most %g, got '",
                          max);
            return text + s + "'";
        },
        "X");
}

/// Usage checks of an output image that need the file system: a writable type, an existing
/// folder, not one of the inputs.
void check_output(const std::filesystem::path& output,
                  const std::vector<std::filesystem::path>& inputs, const char* what) {
    namespace fs = std::filesystem;
    if (!can_write_image(output))
        throw CLI::ValidationError("-o", "cannot write images of type '" +
                                             output.extension().string() + "': " + output.string());
    const fs::path folder = output.parent_path();
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec))
        throw CLI::ValidationError("-o", "folder does not exist: " + folder.string());
    for (const fs::path& input : inputs)
        if (fs::exists(output, ec) && fs::exists(input, ec) && fs::equivalent(output, input, ec))
            throw CLI::ValidationError("-o", std::string("output would overwrite the input ") +
                                                 what + ": " + output.string());
}

/// A CLI11 check by one of glint's parsers.
template <class Parse>
CLI::Validator parser_validator(Parse parse, const std::string& syntax) {
    return CLI::Validator(
        [parse, syntax](std::string& s) {
            return parse(s) ? std::string() : "expected " + syntax + ", got '" + s + "'";
        },
        syntax);
}

void add_check_options(CLI::App& check, CheckArgs& k) {
    check.add_option("manifest", k.input, "A JSON manifest, or a folder of X.gltf + X.golden.*")
        ->required()
        ->check(CLI::ExistingPath);
    check.add_option("--out", k.out_dir, "Folder for new renders and diffs (default: temporary)");
    check.add_option("--report", k.report, "Write an HTML report (images beside it)");
    check.add_option("--junit", k.junit, "Write a JUnit XML file");
    CLI::Option* update =
        check.add_flag("--update", k.update, "Bless the new renders of failing cases as goldens");
    check.add_flag("--all", k.all, "With --update: bless every case")->needs(update);
    check.add_option("--jobs", k.jobs, "Cases rendered at once (default 1: each uses all cores)")
        ->check(CLI::Range(1, 256));
    check.add_option("--case", k.only, "Run only this case (repeatable)");
}

}  // namespace

CommandLine parse_command_line(int argc, const char* const* argv) {
    CLI::App app{"glint: a CPU ray tracer for glTF 2.0 scenes", "glint"};
    app.set_version_flag("--version", glint_version);
    app.require_subcommand(1);

    RenderArgs r;
    std::string resolution;
    CLI::App* render = app.add_subcommand("render", "Render a glTF scene to PNG or EXR");
    render->add_option("scene", r.scene, "The .gltf or .glb file")->required();
    render->add_option("-o,--output", r.output, "Output image; .png (sRGB) or .exr (linear + AOVs)")
        ->required();
    render
        ->add_option("--res", resolution,
                     "Output size WxH (default: 1280x720 or the camera's aspect)")
        ->check(resolution_validator());
    render->add_option("--spp", r.spp, "Samples per pixel")->check(CLI::Range(1, 1 << 20));
    render->add_option("--threads", r.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 4096));
    render->add_option("--camera", r.camera,
                       "Camera: index in depth-first node order, or node name");
    render
        ->add_option("--split-budget", r.split_budget,
                     "Extra BVH pieces per triangle for cutting long, slanted triangles (0-16, "
                     "default 0: off); the image does not change")
        ->check(CLI::Range(0.0f, 16.0f));
    render->add_option("--scene", r.scene_index, "glTF scene index (default: the file's default)")
        ->check(CLI::NonNegativeNumber);
    render->add_option("--seed", r.seed, "Random seed");
    render->add_option("--exposure", r.exposure, "Exposure in stops, for PNG output")
        ->check(CLI::Range(-64.0f, 64.0f));
    render
        ->add_option("--tonemap", r.tonemap,
                     "PNG tone curve: neutral (Khronos PBR Neutral, default), aces, agx or none")
        ->check(CLI::IsMember({"neutral", "aces", "agx", "none"}));
    render->add_flag("-q,--quiet", r.quiet, "No progress or stats output");
    render->add_flag("--timings", r.timings,
                     "Print each stage's wall-clock time: load, environment, bvh, render, write");
    render
        ->add_option("--integrator", r.integrator,
                     "path (default), direct, or a debugging view: ao, normals, albedo, depth")
        ->check(CLI::IsMember({"path", "direct", "ao", "normals", "albedo", "depth"}));
    render->add_option("--max-depth", r.max_depth, "Path tracer bounces after the first hit")
        ->check(CLI::Range(0, 100000));
    std::string environment;
    render
        ->add_option("--env", environment,
                     "Environment: none, R,G,B (constant radiance), sky, or an equirectangular "
                     "image file")
        ->check(CLI::Validator(
            [](std::string& s) {
                EnvironmentArgs e;
                return parse_environment(s, e)
                           ? std::string()
                           : "expected none, sky, R,G,B (finite, >= 0) or an image file, got '" +
                                 s + "'";
            },
            "none|R,G,B|sky|FILE"));
    render
        ->add_option("--env-intensity", r.environment.intensity,
                     "Environment radiance multiplier (default 1)")
        ->check(finite_in(0.0f, 1e30f));
    render
        ->add_option("--env-rotate", r.environment.rotate_degrees,
                     "Turn the environment about +Y, in degrees (right-handed)")
        ->check(finite_in(-1e6f, 1e6f));
    render
        ->add_option("--sun-elevation", r.environment.sun_elevation_degrees,
                     "Sun height above the horizon in degrees, for --env sky (default 35)")
        ->check(finite_in(0.0f, 90.0f));
    render->add_flag("--save-partial", r.save_partial,
                     "When interrupted, write the rows rendered so far (others black)");
    std::string region, tile;
    CLI::Option* region_option =
        render
            ->add_option("--region", region,
                         "Render only pixels x0 <= x < x1, y0 <= y < y1 of the frame")
            ->check(parser_validator(parse_region, "X0,Y0,X1,Y1 with x0 < x1, y0 < y1"));
    CLI::Option* tile_option =
        render
            ->add_option("--tile", tile,
                         "Render only tile I (0-based) of N balanced tiles (a grid)")
            ->check(parser_validator(parse_tile, "I/N with 0 <= I < N <= 65536"))
            ->excludes(region_option);

    MergeArgs m;
    CLI::App* merge =
        app.add_subcommand("merge", "Assemble EXR parts from render --region/--tile into a frame");
    merge->add_option("parts", m.parts, "The EXR parts")->required();
    merge->add_option("-o,--output", m.output, "The frame: .exr (all channels) or .png")
        ->required();
    merge->add_flag("-q,--quiet", m.quiet, "No summary line");
    render
        ->add_option("--clamp", r.clamp,
                     "Scale each sample down to a largest component of at most X (biased)")
        ->check(positive_up_to(1e30));
    render->add_flag("--transparent", r.transparent,
                     "Transparent background: alpha = coverage (PNG straight, EXR premultiplied)");
    render->add_option("--filter", r.filter, "Pixel filter: box (default), gaussian or mitchell")
        ->check(CLI::IsMember({"box", "gaussian", "mitchell"}));
    render
        ->add_option("--filter-radius", r.filter_radius,
                     "Filter radius in pixels (default box 0.5, gaussian 1.5, mitchell 2)")
        ->check(positive_up_to(16.0));
    render
        ->add_option("--noise", r.noise,
                     "Adaptive sampling: stop a pixel at this relative error (e.g. 0.01)")
        ->check(positive_up_to(1.0));
    render
        ->add_option("--time", r.time,
                     "Time budget in seconds: render passes until it runs out (--spp caps)")
        ->check(positive_up_to(1e7))
        // Parts of one frame must take the same samples; a clock cannot promise that.
        ->excludes(region_option)
        ->excludes(tile_option);

    InfoArgs i;
    CLI::App* info = app.add_subcommand("info", "Print what a glTF scene contains");
    info->add_option("scene", i.scene, "The .gltf or .glb file")->required();
    info->add_option("--scene", i.scene_index, "glTF scene index")->check(CLI::NonNegativeNumber);

    BenchArgs b;
    std::string bench_resolution;
    CLI::App* bench =
        app.add_subcommand("bench", "Measure ray throughput (side by side with Embree)");
    bench->add_option("scene", b.scene, "The .gltf or .glb file")->required();
    bench->add_option("--res", bench_resolution, "Ray sets for a WxH view (default 512x512)")
        ->check(resolution_validator());
    bench->add_option("--threads", b.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 4096));
    bench->add_option("--camera", b.camera, "Camera: index or node name");
    bench->add_option("--repeat", b.repeat, "Timed repeats after a warm-up; medians are reported")
        ->check(CLI::Range(1, 1000));
    bench->add_flag("--json", b.json, "One JSON object on stdout instead of the table");
    bench
        ->add_option("--split-budget", b.split_budget,
                     "Extra pieces per triangle for glint's BVH pre-splitting (0-16, default 0)")
        ->check(CLI::Range(0.0f, 16.0f));

    CheckArgs k;
    CLI::App* check = app.add_subcommand("check", "Render golden-image test cases and compare");
    add_check_options(*check, k);

    CommandLine out;
    try {
        app.parse(argc, argv);
        if (*render) {
            if (!resolution.empty()) parse_resolution(resolution, r.width, r.height);
            if (!environment.empty()) parse_environment(environment, r.environment);
            if (!region.empty()) r.region = parse_region(region);
            if (!tile.empty()) r.tile = parse_tile(tile);
            check_output(r.output, {r.scene}, "scene");
            // --spp is the cap of an adaptive or budgeted render; unset, it is not the limit.
            if (render->count("--spp") == 0 && (r.noise > 0.0f || r.time > 0.0))
                r.spp = uncapped_spp;
            out.render = r;
        } else if (*info) {
            out.info = i;
        } else if (*bench) {
            if (!bench_resolution.empty()) parse_resolution(bench_resolution, b.width, b.height);
            out.bench = b;
        } else if (*merge) {
            check_output(m.output, m.parts, "part");
            out.merge = m;
        } else if (*check) {
            out.check = k;
        }
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        out.exit_code = code == 0 ? 0 : 2;
    }
    return out;
}

}  // namespace glint
