// Golden-image tests: every scene in scenes/ (every camera of the multi-camera scene) is rendered
// small through the same path as `glint render` and compared with its blessed PNG in
// tests/golden/ the way OpenImageIO's idiff compares. On failure the new render and a diff image
// are left in <build>/test_output/golden/. To bless intended changes, run
//     GLINT_BLESS=1 ctest --test-dir build -R Golden
// and review the changed PNGs in the commit.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/commands.h"
#include "image/image_compare.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

struct GoldenCase {
    const char* name;
    const char* scene;
    const char* camera;
    int scene_index;
    int width, height;
};

const GoldenCase cases[] = {
    {"cornell_box", "scenes/cornell_box.gltf", "0", -1, 128, 128},
    {"cornell_box_emissive_only", "scenes/cornell_box.gltf", "0", 1, 128, 128},
    {"default", "scenes/default.gltf", "0", -1, 192, 108},
    {"textured", "scenes/textured.gltf", "0", -1, 192, 108},
    {"multi_camera_main", "scenes/multi_camera.gltf", "main", -1, 192, 108},
    {"multi_camera_side", "scenes/multi_camera.gltf", "side", -1, 192, 108},
    {"multi_camera_top", "scenes/multi_camera.gltf", "top", -1, 160, 120},
};

void PrintTo(const GoldenCase& c, std::ostream* os) {
    *os << c.name;
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesBlessedImage) {
    const GoldenCase& c = GetParam();
    const fs::path source(GLINT_SOURCE_DIR);
    const fs::path out_dir = fs::path(GLINT_BINARY_DIR) / "test_output" / "golden";
    fs::create_directories(out_dir);
    const fs::path actual = out_dir / (std::string(c.name) + ".png");
    const fs::path golden = source / "tests" / "golden" / (std::string(c.name) + ".png");

    RenderArgs args;
    args.scene = source / c.scene;
    args.output = actual;
    args.camera = c.camera;
    args.scene_index = c.scene_index;
    args.width = c.width;
    args.height = c.height;
    args.spp = 8;
    args.seed = 1;
    args.quiet = true;
    ASSERT_EQ(run_render(args), 0);

    if (std::getenv("GLINT_BLESS")) {
        fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
        GTEST_SKIP() << "blessed " << golden;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; bless it with GLINT_BLESS=1";
    // A pixel fails when a channel is off by more than 2% (5 of 255 levels); at most 0.1% of
    // pixels may fail. Renders are deterministic, so on this machine any difference is a change.
    CompareSettings settings;
    settings.fail_threshold = 0.02f;
    settings.warn_threshold = 0.004f;
    settings.fail_percent = 0.1f;
    const fs::path diff = out_dir / (std::string(c.name) + ".diff.png");
    const CompareResult r = compare_images(actual, golden, settings, diff);
    EXPECT_TRUE(r.passed) << c.name << ": " << r.pixels_failed << " of " << r.pixels
                          << " pixels differ by more than " << settings.fail_threshold
                          << " (max error " << r.max_error << " at " << r.max_x << "," << r.max_y
                          << ", mean " << r.mean_error << "); see " << actual << " and " << diff;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, testing::ValuesIn(cases),
                         [](const testing::TestParamInfo<GoldenCase>& info) {
                             return std::string(info.param.name);
                         });

}  // namespace
}  // namespace glint
