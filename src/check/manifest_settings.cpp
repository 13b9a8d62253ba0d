#include "check/manifest_settings.h"

#include <nlohmann/json.hpp>

#include "base/error.h"

namespace glint {
namespace {

const char* type_name(SettingType t) {
    switch (t) {
        case SettingType::none:
            return "nothing";
        case SettingType::string:
            return "a string";
        case SettingType::integer:
            return "an integer";
        case SettingType::number:
            return "a number";
        case SettingType::boolean:
            return "true or false";
        case SettingType::string_or_integer:
            return "a string or an integer";
    }
    return "";
}

bool matches(SettingType t, const nlohmann::json& v) {
    switch (t) {
        case SettingType::none:
            return false;
        case SettingType::string:
            return v.is_string();
        case SettingType::integer:
            return v.is_number_integer();
        case SettingType::number:
            return v.is_number();
        case SettingType::boolean:
            return v.is_boolean();
        case SettingType::string_or_integer:
            return v.is_string() || v.is_number_integer();
    }
    return false;
}

}  // namespace

std::vector<std::string> settings_to_args(const nlohmann::json& settings,
                                          std::span<const SettingSpec> known) {
    std::vector<std::string> args;
    for (const auto& [key, value] : settings.items()) {
        const SettingSpec* spec = nullptr;
        for (const SettingSpec& s : known)
            if (key == s.key && s.type != SettingType::none) spec = &s;
        if (!spec) throw Error("settings." + key + ": not a glint render setting");
        if (!matches(spec->type, value))
            throw Error("settings." + key + ": expected " + type_name(spec->type) + ", got " +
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
