#include "app/render_outputs.h"

#include <gtest/gtest.h>

#include <vector>

#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

TEST(RenderOutputs, FrameFilesNumberTheLastRunOfHashes) {
    EXPECT_EQ(frame_file("spin_###.png", 7, 36), fs::path("spin_007.png"));
    EXPECT_EQ(frame_file("out/a#b_##.exr", 3, 4), fs::path("out/a#b_03.exr"));
    EXPECT_EQ(frame_file("x_#.png", 12, 20), fs::path("x_12.png"));         // Wider than the run.
    EXPECT_EQ(frame_file("dir#/f.png", 1, 2), fs::path("dir#/f_001.png"));  // Only the name.
}

TEST(RenderOutputs, FrameFilesWithoutHashesGetOneRunBeforeTheExtension) {
    EXPECT_EQ(frame_file("spin.png", 0, 36), fs::path("spin_000.png"));
    EXPECT_EQ(frame_file("a/spin.exr", 42, 10000), fs::path("a/spin_0042.exr"));
}

TEST(RenderOutputs, BatchFilesAreNamedByTheScenesStem) {
    EXPECT_EQ(batch_file("out/", "models/Duck.glb", "png"), fs::path("out/Duck.png"));
    EXPECT_EQ(batch_file("out", "a.b.gltf", "exr"), fs::path("out/a.b.exr"));
}

TEST(RenderOutputs, BatchProblemsNameTheClashOrTheMissingFolder) {
    const fs::path dir = test_scratch_dir("render_outputs");
    const std::vector<fs::path> fine{"a/x.gltf", "a/y.glb"}, clash{"a/x.gltf", "b/x.glb"};
    EXPECT_EQ(batch_problem(dir, fine), "");
    EXPECT_EQ(batch_problem(dir, clash),
              "b/x.glb and a/x.gltf would both write " + (dir / "x").string() + ".*");
    EXPECT_EQ(batch_problem(dir / "missing", fine),
              "folder does not exist: " + (dir / "missing").string());
}

}  // namespace
}  // namespace glint
