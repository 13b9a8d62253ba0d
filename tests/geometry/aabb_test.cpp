#include "geometry/aabb.h"

#include <gtest/gtest.h>

#include <limits>

namespace glint {
namespace {

constexpr float inf = std::numeric_limits<float>::infinity();

TEST(Aabb, StartsEmptyAndGrows) {
    Aabb b;
    EXPECT_TRUE(b.empty());
    EXPECT_EQ(b.half_area(), 0.0f);
    b.extend(glm::vec3(1, 2, 3));
    b.extend(glm::vec3(-1, 0, 4));
    EXPECT_FALSE(b.empty());
    EXPECT_EQ(b.lo, glm::vec3(-1, 0, 3));
    EXPECT_EQ(b.hi, glm::vec3(1, 2, 4));
    EXPECT_EQ(b.half_area(), 2 * 2 + 2 * 1 + 1 * 2);
    EXPECT_EQ(b.largest_axis(), 0);
}

TEST(Aabb, SlabTestHitsMissesAndRespectsTheSegment) {
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    const glm::vec3 o{0, 0, 5};
    const glm::vec3 inv = inverse_direction({0, 0, -1});
    EXPECT_FLOAT_EQ(slab_entry(box, o, inv, 0, inf), 4.0f);
    EXPECT_EQ(slab_entry(box, o, inv, 0, 3.9f), inf);
    EXPECT_EQ(slab_entry(box, {2, 0, 5}, inv, 0, inf), inf);
    // Origin inside: entry is t_min.
    EXPECT_FLOAT_EQ(slab_entry(box, {0, 0, 0}, inv, 0, inf), 0.0f);
}

TEST(Aabb, RayInAFacePlaneStillHitsAFlatBox) {
    // A flat box (a quad's bounds) and a ray travelling inside its plane: 0 * 1e30 = 0, not NaN.
    const Aabb flat{{-1, 0, -1}, {1, 0, 1}};
    const glm::vec3 inv = inverse_direction({1, 0, 0});
    EXPECT_FLOAT_EQ(slab_entry(flat, {-5, 0, 0}, inv, 0, inf), 4.0f);
}

TEST(Aabb, RayAlongABoxFaceIsInside) {
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    // Origin on the y = -1 and y = +1 planes, travelling in them, with +0 and -0 components.
    for (float y : {-1.0f, 1.0f})
        for (float zero : {0.0f, -0.0f}) {
            const glm::vec3 inv = inverse_direction({1, zero, 0});
            EXPECT_FLOAT_EQ(slab_entry(box, {-5, y, 0}, inv, 0, inf), 4.0f) << y << " " << zero;
        }
    // Just outside the face: a miss.
    EXPECT_EQ(slab_entry(box, {-5, 1.0001f, 0}, inverse_direction({1, 0, 0}), 0, inf), inf);
}

}  // namespace
}  // namespace glint
