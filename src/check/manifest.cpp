#include "check/manifest.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "check/manifest_settings.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Reads and parses a JSON file; `where` prefixes every message.
json read_json(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw ManifestError(path.string() + ": cannot open");
    try {
        return json::parse(in);
    } catch (const json::parse_error& e) {
        std::string msg = e.what();
        throw ManifestError(path.string() + ": invalid JSON: " + msg.substr(msg.find(' ') + 1));
    }
}

/// Throws for the first key of `object` not in `allowed`.
void check_keys(const json& object, std::initializer_list<const char*> allowed,
                const std::string& where) {
    for (const auto& [key, value] : object.items()) {
        (void)value;
        if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
            throw ManifestError(where + key + ": unknown key");
    }
}

void require_object(const json& v, const std::string& where) {
    if (!v.is_object()) throw ManifestError(where + ": expected an object, got " + v.dump());
}

double non_negative(const json& v, const std::string& where) {
    if (!v.is_number() || !(v.get<double>() >= 0.0))
        throw ManifestError(where + ": expected a non-negative number, got " + v.dump());
    return v.get<double>();
}

/// Applies a "thresholds" object on top of `t`.
void apply_thresholds(const json& j, Thresholds& t, const std::string& where) {
    require_object(j, where + "thresholds");
    check_keys(j, {"mode", "fail", "warn", "failpercent", "warnpercent", "hardfail", "k", "floor"},
               where + "thresholds.");
    const std::string at = where + "thresholds.";
    for (const auto& [key, v] : j.items()) {
        if (key == "mode") {
            if (v == "absolute")
                t.mode = CompareMode::absolute;
            else if (v == "noise")
                t.mode = CompareMode::noise;
            else
                throw ManifestError(at + "mode: expected \"absolute\" or \"noise\", got " +
                                    v.dump());
        } else if (key == "fail") {
            t.fail = non_negative(v, at + key);
        } else if (key == "warn") {
            t.warn = non_negative(v, at + key);
        } else if (key == "failpercent") {
            t.fail_percent = non_negative(v, at + key);
            t.fail_percent_set = true;
        } else if (key == "warnpercent") {
            t.warn_percent = non_negative(v, at + key);
            t.warn_percent_set = true;
        } else if (key == "hardfail") {
            t.hard_fail = non_negative(v, at + key);
        } else if (key == "k") {
            t.k = non_negative(v, at + key);
            if (t.k == 0.0) throw ManifestError(at + "k: must be positive");
        } else if (key == "floor") {
            t.floor = non_negative(v, at + key);
        }
    }
}

/// Merges "settings" objects key by key: later ones override earlier ones.
void merge_settings(const json& j, json& settings, const std::string& where) {
    require_object(j, where + "settings");
    for (const auto& [key, v] : j.items()) settings[key] = v;
}

std::vector<std::string> flags_of(const json& settings, std::span<const SettingSpec> settable,
                                  const std::string& where) {
    try {
        return settings_to_args(settings, settable);
    } catch (const ManifestError&) {
        throw;
    } catch (const Error& e) {
        throw ManifestError(where + e.what());
    }
}

/// Noise mode needs the variance channels only EXR carries.
void check_mode(const CheckCase& c, const std::string& where) {
    if (c.thresholds.mode == CompareMode::noise && c.golden.extension() != ".exr")
        throw ManifestError(where +
                            "thresholds.mode: \"noise\" needs an .exr golden (PNG has no "
                            "variance channels), got " +
                            c.golden.string());
}

/// Noise mode allows more pixels over k sigma by default: with a variance estimated from a few
/// samples the tails are heavier than Gaussian (Student's t).
void finish_thresholds(Thresholds& t) {
    if (t.mode != CompareMode::noise) return;
    if (!t.fail_percent_set) t.fail_percent = 1.0;
    if (!t.warn_percent_set) t.warn_percent = t.fail_percent / 2.0;
}

void check_name(const std::string& name, const std::string& where) {
    const bool safe =
        !name.empty() && name[0] != '.' && std::all_of(name.begin(), name.end(), [](char c) {
            return std::isalnum((unsigned char)c) || c == '_' || c == '-' || c == '.';
        });
    if (!safe)
        throw ManifestError(where + "name: '" + name +
                            "' must be letters, digits, '_', '-' or '.' (it names files)");
}

void check_file(const fs::path& path, const std::string& where) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw ManifestError(where + ": file not found: " + path.string());
}

/// The golden must be something both glint render writes and check can read back.
void check_golden_type(const fs::path& golden, const std::string& where) {
    const std::string ext = golden.extension().string();
    if (ext != ".png" && ext != ".exr")
        throw ManifestError(where + ": expected a .png or .exr file, got " + golden.string());
}

}  // namespace

std::vector<CheckCase> load_manifest(const fs::path& manifest, bool allow_missing_golden,
                                     std::span<const SettingSpec> settable) {
    const json root = read_json(manifest);
    const std::string file = manifest.string() + ": ";
    require_object(root, manifest.string());
    check_keys(root, {"defaults", "cases"}, file);
    const fs::path base = manifest.parent_path();

    Thresholds default_thresholds;
    json default_settings = json::object();
    if (root.contains("defaults")) {
        const json& d = root["defaults"];
        require_object(d, file + "defaults");
        check_keys(d, {"settings", "thresholds"}, file + "defaults.");
        if (d.contains("settings"))
            merge_settings(d["settings"], default_settings, file + "defaults.");
        if (d.contains("thresholds"))
            apply_thresholds(d["thresholds"], default_thresholds, file + "defaults.");
        flags_of(default_settings, settable, file + "defaults.");
    }
    if (!root.contains("cases") || !root["cases"].is_array() || root["cases"].empty())
        throw ManifestError(file + "cases: expected a non-empty array of cases");

    std::vector<CheckCase> cases;
    std::set<std::string> names;
    for (std::size_t i = 0; i < root["cases"].size(); ++i) {
        const json& c = root["cases"][i];
        std::string where = file + "case " + std::to_string(i) + ": ";
        require_object(c, where.substr(0, where.size() - 2));
        if (!c.contains("name") || !c["name"].is_string())
            throw ManifestError(where + "name: expected a string");
        CheckCase out;
        out.name = c["name"].get<std::string>();
        where = file + "case '" + out.name + "': ";
        check_keys(c, {"name", "scene", "golden", "settings", "thresholds"}, where);
        check_name(out.name, where);
        if (!names.insert(out.name).second) throw ManifestError(where + "name: used twice");
        for (const char* key : {"scene", "golden"})
            if (!c.contains(key) || !c[key].is_string())
                throw ManifestError(where + key + ": expected a path (string)");
        out.scene = base / c["scene"].get<std::string>();
        out.golden = base / c["golden"].get<std::string>();
        check_file(out.scene, where + "scene");
        check_golden_type(out.golden, where + "golden");
        if (!allow_missing_golden) check_file(out.golden, where + "golden");

        json settings = default_settings;
        if (c.contains("settings")) merge_settings(c["settings"], settings, where);
        out.flags = flags_of(settings, settable, where);
        out.thresholds = default_thresholds;
        if (c.contains("thresholds")) apply_thresholds(c["thresholds"], out.thresholds, where);
        finish_thresholds(out.thresholds);
        check_mode(out, where);
        cases.push_back(std::move(out));
    }
    return cases;
}

std::vector<CheckCase> discover_cases(const fs::path& dir, std::span<const SettingSpec> settable) {
    std::vector<CheckCase> cases;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        const fs::path& scene = e.path();
        const std::string ext = scene.extension().string();
        if (!e.is_regular_file() || (ext != ".gltf" && ext != ".glb")) continue;
        const std::string stem = scene.stem().string();
        CheckCase c;
        c.name = stem;
        c.scene = scene;
        const std::string where = dir.string() + ": case '" + stem + "': ";
        for (const char* golden_ext : {".golden.exr", ".golden.png"}) {
            const fs::path g = dir / (stem + golden_ext);
            if (!fs::is_regular_file(g)) continue;
            if (!c.golden.empty())
                throw ManifestError(where + "two goldens: " + c.golden.filename().string() +
                                    " and " + g.filename().string());
            c.golden = g;
        }
        if (c.golden.empty()) continue;  // A scene without a golden is not a case.
        check_name(stem, where);
        const fs::path extra = dir / (stem + ".check.json");
        json settings = json::object();
        if (fs::exists(extra)) {
            const json j = read_json(extra);
            const std::string at = extra.string() + ": ";
            require_object(j, extra.string());
            check_keys(j, {"settings", "thresholds"}, at);
            if (j.contains("settings")) merge_settings(j["settings"], settings, at);
            if (j.contains("thresholds")) apply_thresholds(j["thresholds"], c.thresholds, at);
            c.flags = flags_of(settings, settable, at);
        }
        finish_thresholds(c.thresholds);
        check_mode(c, where);
        cases.push_back(std::move(c));
    }
    if (cases.empty())
        throw ManifestError(dir.string() +
                            ": no cases (X.gltf or X.glb beside X.golden.exr or X.golden.png)");
    std::sort(cases.begin(), cases.end(),
              [](const CheckCase& a, const CheckCase& b) { return a.name < b.name; });
    return cases;
}

}  // namespace glint
