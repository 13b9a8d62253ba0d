#include "app/cli.h"

#include <CLI/CLI.hpp>

#include "app/build_info.h"
#include "app/commands.h"

namespace glint {

CommandLine parse_command_line(int argc, const char* const* argv) {
    CLI::App app{"glint: a CPU ray tracer for glTF 2.0 scenes", "glint"};
    app.set_version_flag("--version", version_text());
    app.require_subcommand(1);

    // Each command registers its own options beside the code that runs it.
    RenderArgs r;
    add_render_options(*app.add_subcommand("render", "Render a glTF scene to PNG or EXR"), r);
    MergeArgs m;
    add_merge_options(
        *app.add_subcommand("merge", "Assemble EXR parts from render --region/--tile into a frame"),
        m);
    InfoArgs i;
    add_info_options(*app.add_subcommand("info", "Print what a glTF scene contains"), i);
    BenchArgs b;
    add_bench_options(
        *app.add_subcommand("bench", "Measure ray throughput (side by side with Embree)"), b);
    CheckArgs k;
    add_check_options(*app.add_subcommand("check", "Render golden-image test cases and compare"),
                      k);

    CommandLine out;
    try {
        app.parse(argc, argv);
        if (app.got_subcommand("render")) out.render = r;
        if (app.got_subcommand("merge")) out.merge = m;
        if (app.got_subcommand("info")) out.info = i;
        if (app.got_subcommand("bench")) out.bench = b;
        if (app.got_subcommand("check")) out.check = k;
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        out.exit_code = code == 0 ? 0 : 2;
    }
    return out;
}

}  // namespace glint
