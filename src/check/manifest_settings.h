#pragma once

#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

/// The JSON type a manifest setting takes; `none` for a render flag manifests may not set.
enum class SettingType { none, string, integer, number, boolean, string_or_integer };

/// A `glint render` flag as a manifest's "settings" may set it: "spp" for --spp.
struct SettingSpec {
    std::string_view key;
    SettingType type = SettingType::none;
};

/// Turns a manifest "settings" object into `glint render` arguments ({"spp": 16} becomes
/// {"--spp", "16"}; true booleans become bare flags). Keys must be among `known` (those of type
/// none are refused) and values of their JSON type; otherwise throws Error with
/// "settings.<key>: <problem>".
std::vector<std::string> settings_to_args(const nlohmann::json& settings,
                                          std::span<const SettingSpec> known);

}  // namespace glint
