// glint check manifests and the directory convention: strict validation with messages that name
// the manifest, the case and the key.

#include "check/manifest.h"

#include <gtest/gtest.h>

#include <fstream>

namespace glint {
namespace {

namespace fs = std::filesystem;

/// The render flags these manifests use (the real table belongs to glint render, above check;
/// tests/app/render_flags_test.cpp checks it against manifests). "output" is a render flag that
/// manifests may not set.
constexpr SettingSpec settable[] = {
    {"spp", SettingType::integer},
    {"res", SettingType::string},
    {"camera", SettingType::string_or_integer},
    {"exposure", SettingType::number},
    {"integrator", SettingType::string},
    {"output", SettingType::none},
};

class Manifest : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::path(GLINT_BINARY_DIR) / "test_output" / "check_manifest" /
               testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        fs::copy_file(fs::path(GLINT_SOURCE_DIR) / "scenes" / "default.gltf", dir_ / "a.gltf");
        std::ofstream(dir_ / "a.golden.png") << "not read while loading";
        std::ofstream(dir_ / "a.golden.exr") << "not read while loading";
    }
    fs::path write(const std::string& json) {
        const fs::path p = dir_ / "manifest.json";
        std::ofstream(p) << json;
        return p;
    }
    /// The ManifestError message for `json`, or "" when it loads.
    std::string error_of(const std::string& json) {
        try {
            load_manifest(write(json), false, settable);
        } catch (const ManifestError& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir_;
};

TEST_F(Manifest, LoadsCasesWithDefaultsAndRelativePaths) {
    const auto cases = load_manifest(write(R"({
        "defaults": {"settings": {"spp": 4, "res": "32x16"}, "thresholds": {"fail": 0.05}},
        "cases": [
          {"name": "one", "scene": "a.gltf", "golden": "a.golden.png",
           "settings": {"spp": 8, "camera": 0, "exposure": 0.5},
           "thresholds": {"failpercent": 2}},
          {"name": "two", "scene": "a.gltf", "golden": "a.golden.exr",
           "thresholds": {"mode": "noise", "k": 5}}]})"),
                                     false, settable);
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(cases[0].scene, dir_ / "a.gltf");
    EXPECT_EQ(cases[0].golden, dir_ / "a.golden.png");
    // Settings merge key by key; nlohmann sorts the keys.
    const std::vector<std::string> flags = {"--camera", "0",     "--exposure", "0.5",
                                            "--res",    "32x16", "--spp",      "8"};
    EXPECT_EQ(cases[0].flags, flags);
    EXPECT_EQ(cases[0].thresholds.fail, 0.05);
    EXPECT_EQ(cases[0].thresholds.fail_percent, 2.0);
    EXPECT_EQ(cases[0].thresholds.mode, CompareMode::absolute);
    EXPECT_EQ(cases[1].thresholds.mode, CompareMode::noise);
    EXPECT_EQ(cases[1].thresholds.k, 5.0);
    EXPECT_EQ(cases[1].thresholds.fail_percent, 1.0);  // Noise mode's default.
    EXPECT_EQ(cases[1].thresholds.warn_percent, 0.5);
}

TEST_F(Manifest, RejectsWhatItDoesNotKnowNamingManifestCaseAndKey) {
    const std::string m = (dir_ / "manifest.json").string();
    const std::string head =
        R"({"cases": [{"name": "c", "scene": "a.gltf", "golden": "a.golden.png", )";
    EXPECT_EQ(error_of(head + R"("colour": 1}]})"), m + ": case 'c': colour: unknown key");
    EXPECT_EQ(error_of(head + R"("settings": {"sppp": 1}}]})"),
              m + ": case 'c': settings.sppp: not a glint render setting");
    EXPECT_EQ(error_of(head + R"("settings": {"spp": "16"}}]})"),
              m + ": case 'c': settings.spp: expected an integer, got \"16\"");
    EXPECT_EQ(error_of(head + R"("settings": {"output": "x.png"}}]})"),
              m + ": case 'c': settings.output: not a glint render setting");
    EXPECT_EQ(error_of(head + R"("thresholds": {"fail": -1}}]})"),
              m + ": case 'c': thresholds.fail: expected a non-negative number, got -1");
    EXPECT_EQ(error_of(head + R"("thresholds": {"mode": "fuzzy"}}]})"),
              m + ": case 'c': thresholds.mode: expected \"absolute\" or \"noise\", got \"fuzzy\"");
    EXPECT_EQ(error_of(head + R"("thresholds": {"failpct": 1}}]})"),
              m + ": case 'c': thresholds.failpct: unknown key");
    EXPECT_EQ(
        error_of(R"({"cases": [{"name": "c", "scene": "b.gltf", "golden": "a.golden.png"}]})"),
        m + ": case 'c': scene: file not found: " + (dir_ / "b.gltf").string());
    EXPECT_EQ(error_of(R"({"cases": [{"name": "c", "scene": "a.gltf", "golden": "b.png"}]})"),
              m + ": case 'c': golden: file not found: " + (dir_ / "b.png").string());
    EXPECT_EQ(
        error_of(R"({"cases": [{"name": "c", "scene": "a.gltf", "golden": "a.jpg"}]})"),
        m + ": case 'c': golden: expected a .png or .exr file, got " + (dir_ / "a.jpg").string());
    EXPECT_EQ(error_of(R"({"cases": [{"name": "c", "golden": "a.golden.png"}]})"),
              m + ": case 'c': scene: expected a path (string)");
    EXPECT_EQ(error_of(R"({"cases": [{"scene": "a.gltf"}]})"),
              m + ": case 0: name: expected a string");
    EXPECT_EQ(
        error_of(R"({"cases": [{"name": "../x", "scene": "a.gltf", "golden": "a.golden.png"}]})"),
        m + ": case '../x': name: '../x' must be letters, digits, '_', '-' or '.' (it names "
            "files)");
    EXPECT_EQ(error_of(R"({"cases": [{"name": "c", "scene": "a.gltf", "golden": "a.golden.png"},
                                     {"name": "c", "scene": "a.gltf", "golden": "a.golden.png"}]})"),
              m + ": case 'c': name: used twice");
    EXPECT_EQ(error_of(R"({"defaults": {"settings": {"spp": 1.5}}, "cases": []})"),
              m + ": defaults.settings.spp: expected an integer, got 1.5");
    EXPECT_EQ(error_of(head + R"("thresholds": {"mode": "noise"}}]})"),
              m +
                  ": case 'c': thresholds.mode: \"noise\" needs an .exr golden (PNG has no "
                  "variance channels), got " +
                  (dir_ / "a.golden.png").string());
    EXPECT_EQ(error_of(R"({"cases": []})"), m + ": cases: expected a non-empty array of cases");
    EXPECT_EQ(error_of(R"({"case": []})"), m + ": case: unknown key");
    EXPECT_EQ(error_of(R"([1, 2])"), m + ": expected an object, got [1,2]");
    EXPECT_NE(error_of(R"({"cases": [)").find(m + ": invalid JSON: "), std::string::npos);
}

TEST_F(Manifest, MissingGoldenIsAllowedWhenBlessing) {
    const fs::path m =
        write(R"({"cases": [{"name": "c", "scene": "a.gltf", "golden": "new.png"}]})");
    EXPECT_THROW(load_manifest(m, false, settable), ManifestError);
    EXPECT_EQ(load_manifest(m, true, settable).at(0).golden, dir_ / "new.png");
}

TEST_F(Manifest, DirectoryConventionFindsScenesBesideGoldens) {
    try {
        discover_cases(dir_, settable);
        FAIL() << "expected an error";
    } catch (const ManifestError& e) {
        EXPECT_EQ(std::string(e.what()),
                  dir_.string() + ": case 'a': two goldens: a.golden.exr and a.golden.png");
    }
    fs::remove(dir_ / "a.golden.exr");
    fs::copy_file(dir_ / "a.gltf", dir_ / "b.gltf");  // Has an EXR golden and settings.
    std::ofstream(dir_ / "b.golden.exr") << "";
    std::ofstream(dir_ / "b.check.json")
        << R"({"settings": {"integrator": "path"}, "thresholds": {"mode": "noise"}})";
    fs::copy_file(dir_ / "a.gltf", dir_ / "no_golden.gltf");  // Not a case.
    const auto cases = discover_cases(dir_, settable);
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(cases[0].name, "a");
    EXPECT_EQ(cases[0].golden, dir_ / "a.golden.png");
    EXPECT_TRUE(cases[0].flags.empty());
    EXPECT_EQ(cases[1].name, "b");
    EXPECT_EQ(cases[1].golden, dir_ / "b.golden.exr");
    EXPECT_EQ(cases[1].flags, (std::vector<std::string>{"--integrator", "path"}));
    EXPECT_EQ(cases[1].thresholds.mode, CompareMode::noise);

    std::ofstream(dir_ / "b.check.json") << R"({"setting": {}})";
    try {
        discover_cases(dir_, settable);
        FAIL() << "expected an error";
    } catch (const ManifestError& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir_ / "b.check.json").string() + ": setting: unknown key");
    }
}

}  // namespace
}  // namespace glint
