#include "geometry/finite.h"

#include <gtest/gtest.h>

#include <limits>

namespace glint {
namespace {

TEST(Finite, AVectorIsFiniteOnlyWhenEveryComponentIs) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_TRUE(is_finite(glm::vec3{1, -2, 3e38f}));
    EXPECT_TRUE(is_finite(glm::vec3{0, -0.0f, 1e-45f}));
    for (int a = 0; a < 3; ++a)
        for (float bad : {nan, inf, -inf}) {
            glm::vec3 v{1, 2, 3};
            v[a] = bad;
            EXPECT_FALSE(is_finite(v)) << "component " << a << " = " << bad;
        }
}

}  // namespace
}  // namespace glint
