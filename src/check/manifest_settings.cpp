#include "check/render_flags.h"

#include <nlohmann/json.hpp>

#include "base/error.h"

namespace glint {
namespace {

/// The JSON types a setting accepts.
enum class Kind { string, integer, number, boolean, string_or_integer };

struct Flag {
    const char* name;
    Kind kind;
};

// `glint render` flags a manifest may set. Not here on purpose: the scene and -o (check owns
// them), --quiet (always on), --save-partial (meaningless without a signal) and --timings
// (check records each case's time itself). A new render flag must be added here to be usable from
// manifests.
constexpr Flag flags[] = {
    {"res", Kind::string},           {"spp", Kind::integer},
    {"threads", Kind::integer},      {"camera", Kind::string_or_integer},
    {"scene", Kind::integer},        {"seed", Kind::integer},
    {"exposure", Kind::number},      {"tonemap", Kind::string},
    {"integrator", Kind::string},    {"max-depth", Kind::integer},
    {"env", Kind::string},           {"clamp", Kind::number},
    {"transparent", Kind::boolean},  {"filter", Kind::string},
    {"noise", Kind::number},         {"time", Kind::number},
    {"filter-radius", Kind::number}, {"env-intensity", Kind::number},
    {"env-rotate", Kind::number},    {"sun-elevation", Kind::number},
    {"region", Kind::string},        {"tile", Kind::string},
    {"split-budget", Kind::number},
};

const char* kind_name(Kind k) {
    switch (k) {
        case Kind::string:
            return "a string";
        case Kind::integer:
            return "an integer";
        case Kind::number:
            return "a number";
        case Kind::boolean:
            return "true or false";
        case Kind::string_or_integer:
            return "a string or an integer";
    }
    return "";
}

bool matches(Kind k, const nlohmann::json& v) {
    switch (k) {
        case Kind::string:
            return v.is_string();
        case Kind::integer:
            return v.is_number_integer();
        case Kind::number:
            return v.is_number();
        case Kind::boolean:
            return v.is_boolean();
        case Kind::string_or_integer:
            return v.is_string() || v.is_number_integer();
    }
    return false;
}

}  // namespace

std::vector<std::string> render_flags(const nlohmann::json& settings) {
    std::vector<std::string> args;
    for (const auto& [key, value] : settings.items()) {
        const Flag* flag = nullptr;
        for (const Flag& f : flags)
            if (key == f.name) flag = &f;
        if (!flag) throw Error("settings." + key + ": not a glint render setting");
        if (!matches(flag->kind, value))
            throw Error("settings." + key + ": expected " + kind_name(flag->kind) + ", got " +
                        value.dump());
        if (value.is_boolean()) {
            if (value.get<bool>()) args.push_back("--" + key);
            continue;
        }
        args.push_back("--" + key);
        args.push_back(value.is_string() ? value.get<std::string>() : value.dump());
    }
    return args;
}

}  // namespace glint
