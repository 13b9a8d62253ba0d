#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace glint {

/// Turns a manifest "settings" object into `glint render` arguments ({"spp": 16} becomes
/// {"--spp", "16"}; true booleans become bare flags). Keys must be render flags glint knows and
/// values of their JSON type; otherwise throws Error with "settings.<key>: <problem>".
std::vector<std::string> render_flags(const nlohmann::json& settings);

}  // namespace glint
