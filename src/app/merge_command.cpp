#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "frame/frame_merge.h"

namespace glint {

void add_merge_options(CLI::App& merge, MergeArgs& m) {
    merge.add_option("parts", m.parts, "The EXR parts")->required();
    merge.add_option("-o,--output", m.output, "The frame: .exr (all channels) or .png")->required();
    merge.add_flag("-q,--quiet", m.quiet, "No summary line");
    merge.callback([&m] { check_output(m.output, m.parts, "part"); });
}

int run_merge(const MergeArgs& args) {
    const MergedFrame frame = merge_parts(args.parts, args.output);
    if (!args.quiet)
        std::printf("%s: %dx%d from %zu parts\n", args.output.string().c_str(), frame.width,
                    frame.height, args.parts.size());
    return 0;
}

}  // namespace glint
