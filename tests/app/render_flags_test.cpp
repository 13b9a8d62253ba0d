// The render flag table against everything that reads it: the command line, glint check's
// manifests, the glint:* EXR attributes and docs/cli.md. A flag added to one of them and not to
// the table, or described in the table but not honoured, fails here.

#include "app/render_flags.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/render_settings.h"
#include "base/error.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

const fs::path scene = fs::path(GLINT_SOURCE_DIR) / "scenes" / "default.gltf";

/// Splits "--env sky" into words (the table's examples and contexts hold no quoted spaces).
std::vector<std::string> words(std::string_view text) {
    std::istringstream in{std::string(text)};
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

/// `glint render scene -o out.exr ARGS...` as the command line parses it; fails the test on a
/// usage error.
/// An example's context may start with "-o NAME" for another output (in the scratch folder; a
/// NAME ending in / is a batch's folder).
RenderArgs parse_render(std::vector<std::string> args) {
    const fs::path dir = test_scratch_dir("render_flags");
    fs::path out = dir / "out.exr";
    if (args.size() >= 2 && args[0] == "-o") {
        out = dir / args[1];
        if (args[1].back() == '/') fs::create_directories(out);
        args.erase(args.begin(), args.begin() + 2);
    }
    std::vector<std::string> argv{"glint", "render", scene.string(), "-o", out.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<const char*> c_argv;
    for (const std::string& a : argv) c_argv.push_back(a.c_str());
    const CommandLine cmd = parse_command_line(int(c_argv.size()), c_argv.data());
    EXPECT_FALSE(cmd.exit_code) << "refused: " << testing::PrintToString(args);
    return cmd.render.value_or(RenderArgs{});
}

/// The glint:* attributes of a render with these arguments, as a map.
std::map<std::string, std::string> attributes(const std::vector<std::string>& args) {
    RenderArgs r = parse_render(args);
    r.scene = r.scenes.empty() ? fs::path() : r.scenes.front();  // A batch's first file.
    const glm::ivec2 size = r.width > 0 ? glm::ivec2(r.width, r.height) : glm::ivec2(1280, 720);
    std::map<std::string, std::string> out;
    for (const auto& [k, v] : render_settings(r, size.x, size.y)) {
        EXPECT_TRUE(out.emplace(k, v).second) << "attribute recorded twice: " << k;
    }
    return out;
}

std::vector<std::string> with(std::vector<std::string> args, const RenderFlag& f) {
    args.push_back("--" + std::string(f.name));
    if (!f.example.empty()) args.push_back(std::string(f.example));
    return args;
}

TEST(RenderFlags, EveryRenderOptionOnTheCommandLineIsInTheTable) {
    CLI::App app;
    RenderArgs r;
    CLI::App* render = app.add_subcommand("render");
    add_render_flags(*render, r);
    std::set<std::string> registered;
    for (const CLI::Option* o : render->get_options())
        if (!o->get_lnames().empty()) registered.insert(o->get_lnames().front());
    registered.erase("help");
    std::set<std::string> described;
    for (const RenderFlag& f : render_flags())
        EXPECT_TRUE(described.insert(std::string(f.name)).second) << "twice: " << f.name;
    EXPECT_EQ(registered, described);
}

TEST(RenderFlags, EachExampleParsesAndChangesExactlyWhatItsAttributeSays) {
    for (const RenderFlag& f : render_flags()) {
        SCOPED_TRACE("--" + std::string(f.name) + " " + std::string(f.example));
        const std::vector<std::string> context = words(f.context);
        const auto before = attributes(context);
        const auto after = attributes(with(context, f));
        if (f.attribute.empty()) {
            EXPECT_EQ(after, before) << "a flag without an attribute changed one";
            EXPECT_EQ(f.record, nullptr);
            continue;
        }
        ASSERT_TRUE(before.count(std::string(f.attribute))) << "nothing records " << f.attribute;
        EXPECT_NE(after.at(std::string(f.attribute)), before.at(std::string(f.attribute)));
        for (const auto& [k, v] : before) {
            if (k != f.attribute && k != "glint:spp") {  // --noise also lifts the spp cap.
                EXPECT_EQ(after.at(k), v) << k << " changed too";
            }
        }
    }
}

TEST(RenderFlags, AttributesAreRecordedByExactlyTheirFlags) {
    std::set<std::string> recorded, named;
    for (const RenderFlag& f : render_flags()) {
        if (f.record) {
            EXPECT_TRUE(recorded.insert(std::string(f.attribute)).second) << f.name;
        }
        if (!f.attribute.empty()) named.insert(std::string(f.attribute));
    }
    EXPECT_EQ(recorded, named) << "an attribute is named but no flag's entry records it";
    std::set<std::string> written;
    for (const auto& [k, v] : attributes({})) written.insert(k);
    named.insert({"glint:version", "glint:scene"});  // Not flags: the build and the -o input.
    EXPECT_EQ(written, named);
}

/// The example as a manifest would write it, in the flag's JSON type.
nlohmann::json manifest_value(const RenderFlag& f) {
    switch (f.manifest) {
        case SettingType::integer:
            return std::stoll(std::string(f.example));
        case SettingType::number:
            return std::stod(std::string(f.example));
        case SettingType::boolean:
            return true;
        default:
            return std::string(f.example);
    }
}

TEST(RenderFlags, ManifestsSetExactlyTheSettableFlagsAsTheCommandLineWould) {
    const std::vector<SettingSpec> settable = manifest_settings();
    ASSERT_EQ(settable.size(), render_flags().size());
    for (const RenderFlag& f : render_flags()) {
        SCOPED_TRACE(std::string(f.name));
        const nlohmann::json settings = {{std::string(f.name), manifest_value(f)}};
        if (f.manifest == SettingType::none) {
            EXPECT_THROW(settings_to_args(settings, settable), Error);
            continue;
        }
        std::vector<std::string> args = words(f.context);
        const std::vector<std::string> from_manifest = settings_to_args(settings, settable);
        args.insert(args.end(), from_manifest.begin(), from_manifest.end());
        EXPECT_EQ(attributes(args), attributes(with(words(f.context), f)));
        const RenderArgs a = parse_render(args), b = parse_render(with(words(f.context), f));
        EXPECT_EQ(a.threads, b.threads);
        EXPECT_EQ(a.region, b.region);
        EXPECT_EQ(a.tile, b.tile);
        EXPECT_EQ(a.split_budget, b.split_budget);
        EXPECT_EQ(a.time, b.time);
    }
    // What check itself owns or would make meaningless is not a setting.
    for (const char* key : {"output", "scene-file", "help"})
        EXPECT_THROW(settings_to_args({{key, "x"}}, settable), Error) << key;
}

TEST(RenderFlags, DocsDescribeEveryFlag) {
    std::ifstream in(fs::path(GLINT_SOURCE_DIR) / "docs" / "cli.md");
    ASSERT_TRUE(in) << "docs/cli.md is missing";
    const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const RenderFlag& f : render_flags())
        EXPECT_NE(doc.find("`--" + std::string(f.name)), std::string::npos)
            << "docs/cli.md does not mention `--" << f.name << "`";
}

}  // namespace
}  // namespace glint
