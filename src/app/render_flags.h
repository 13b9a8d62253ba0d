#pragma once

#include <glm/vec2.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli.h"
#include "check/manifest_settings.h"

namespace CLI {
class App;
}

namespace glint {

/// One `glint render` flag, described once. The command line (`add`), glint check's manifests
/// (`manifest`) and the glint:* EXR attributes (`attribute`, `record`) read this description;
/// tests/app/render_flags_test.cpp walks the table to show they agree, and that docs/cli.md
/// documents every flag. A new flag is one entry in render_flags.cpp, its member of RenderArgs
/// and its use.
struct RenderFlag {
    std::string_view name;       ///< "spp": `--spp` on the command line, "spp" in a manifest.
    SettingType manifest;        ///< Its JSON type in a manifest's settings; none: not settable.
    std::string_view attribute;  ///< The glint:* attribute it changes; empty: never the pixels.
    /// The attribute's value; null when another flag's entry records it (e.g. --env-intensity
    /// is part of glint:env). `size` is the frame's resolved resolution.
    std::string (*record)(const RenderArgs& args, glm::ivec2 size);
    std::string_view example;  ///< A valid value that is not the default ("" for a bare flag).
    std::string_view context;  ///< Other flags the example needs to matter ("--env sky").
    /// Registers the flag on `render` (help, default, validation, where RenderArgs keeps it).
    void (*add)(CLI::App& render, RenderArgs& args);
};

/// Every `glint render` flag but the scene and -o (the command's operands), in --help order.
std::span<const RenderFlag> render_flags();

/// The render flags as glint check's manifests may set them.
std::vector<SettingSpec> manifest_settings();

/// Registers every render flag on the `render` subcommand, stored in `args`.
void add_render_flags(CLI::App& render, RenderArgs& args);

}  // namespace glint
