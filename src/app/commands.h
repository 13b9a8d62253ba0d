#pragma once

#include "app/cli.h"

namespace CLI {
class App;
}

// Each command pairs add_X_options (its subcommand's options, stored in its arguments, checked
// as far as a parser can) with run_X (what it does once parsed), as yocto-gl's apps do.

namespace glint {

void add_render_options(CLI::App& render, RenderArgs& args);
void add_info_options(CLI::App& info, InfoArgs& args);
void add_bench_options(CLI::App& bench, BenchArgs& args);
void add_merge_options(CLI::App& merge, MergeArgs& args);
void add_check_options(CLI::App& check, CheckArgs& args);

/// `glint render`: load, build, render, write, report. Returns the exit code; throws Error.
int run_render(const RenderArgs& args);

/// `glint info`: load and describe the scene. Returns the exit code; throws Error.
int run_info(const InfoArgs& args);

/// `glint bench`: trace fixed ray sets with glint's BVH (and Embree, when built with it) and
/// report medians and ratios. Returns the exit code; throws Error.
int run_bench(const BenchArgs& args);

/// `glint merge`: check that EXR parts of one frame fit together, assemble and write it. Returns
/// the exit code; throws Error naming the offending part.
int run_merge(const MergeArgs& args);

/// `glint check`: render each case of a manifest or folder, compare with its golden, report;
/// exit 0 when all pass, 1 when any fails, 2 for a bad manifest. Throws Error.
int run_check(const CheckArgs& args);

}  // namespace glint
