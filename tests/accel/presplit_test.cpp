#include "accel/presplit.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>

#include "random_soup.h"

namespace glint {
namespace {

bool contains(const Aabb& box, const glm::vec3& p) {
    for (int a = 0; a < 3; ++a)
        if (!(box.lo[a] <= p[a] && p[a] <= box.hi[a])) return false;
    return true;
}

TEST(Presplit, WithoutABudgetEachFiniteTriangleIsOnePieceWithItsOwnBox) {
    std::vector<Triangle> tris = sliver_soup(100, 1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    tris[17].p1.y = nan;
    tris[60].p2.z = std::numeric_limits<float>::infinity();
    const std::vector<TrianglePiece> pieces = presplit_triangles(tris, 0.0f, 2);
    ASSERT_EQ(pieces.size(), 98u);
    std::size_t k = 0;
    for (uint32_t i = 0; i < tris.size(); ++i) {
        if (i == 17 || i == 60) continue;
        EXPECT_EQ(pieces[k].prim, i);
        EXPECT_EQ(pieces[k].bounds.lo, bounds_of(tris[i]).lo);
        EXPECT_EQ(pieces[k].bounds.hi, bounds_of(tris[i]).hi);
        ++k;
    }
}

// Traversal enters only the boxes of pieces, so a point of a triangle outside all its pieces'
// boxes would be a hit lost. Corners, points along the edges (where the cuts' crossings are
// computed) and inside are all checked.
void expect_pieces_hold_their_triangles(const std::vector<Triangle>& tris, float budget) {
    const std::vector<TrianglePiece> pieces = presplit_triangles(tris, budget, 2);
    std::mt19937 gen(4);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::size_t k = 0, split = 0;
    for (uint32_t i = 0; i < tris.size(); ++i) {
        const std::size_t first = k;
        while (k < pieces.size() && pieces[k].prim == i) ++k;
        ASSERT_GT(k, first) << "triangle " << i << " has no piece";
        split += k - first > 1;
        const Triangle& t = tris[i];
        const Aabb whole = bounds_of(t);
        for (std::size_t j = first; j < k; ++j) {
            EXPECT_FALSE(pieces[j].bounds.empty());
            EXPECT_TRUE(contains(whole, pieces[j].bounds.lo) &&
                        contains(whole, pieces[j].bounds.hi))
                << "a piece of triangle " << i << " reaches outside its box";
        }
        auto held = [&](const glm::vec3& p) {
            for (std::size_t j = first; j < k; ++j)
                if (contains(pieces[j].bounds, p)) return true;
            return false;
        };
        const glm::vec3 corners[3] = {t.p0, t.p1, t.p2};
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(held(corners[c])) << "triangle " << i << " corner " << c;
            const glm::vec3 &p = corners[c], &q = corners[(c + 1) % 3];
            for (int s = 1; s < 200; ++s) {
                const float f = s < 100 ? s / 100.0f : u(gen);
                ASSERT_TRUE(held(p + (q - p) * f)) << "triangle " << i << " edge " << c;
            }
        }
        for (int s = 0; s < 200; ++s) {
            float b1 = u(gen), b2 = u(gen);
            if (b1 + b2 > 1.0f) b1 = 1.0f - b1, b2 = 1.0f - b2;
            ASSERT_TRUE(held(t.p0 + b1 * (t.p1 - t.p0) + b2 * (t.p2 - t.p0))) << "triangle " << i;
        }
    }
    EXPECT_EQ(k, pieces.size());
    EXPECT_GT(split, tris.size() / 2);  // The budget really cut most of them.
}

TEST(Presplit, ThePiecesOfATriangleHoldEveryPointOfIt) {
    std::vector<Triangle> tris = sliver_soup(400, 2);
    const std::vector<Triangle> round = random_soup(400, 3, 0.3f);
    tris.insert(tris.end(), round.begin(), round.end());
    expect_pieces_hold_their_triangles(tris, 4.0f);
    // Far from the origin, where a float's spacing is coarse.
    for (Triangle& t : tris)
        for (glm::vec3* p : {&t.p0, &t.p1, &t.p2}) *p = 1000.0f * *p + glm::vec3(5000, -3000, 7);
    expect_pieces_hold_their_triangles(tris, 4.0f);
}

TEST(Presplit, SpendsMostOfTheBudgetAndNoMore) {
    const std::vector<Triangle> tris = sliver_soup(5000, 5);
    for (float budget : {0.1f, 1.0f, 3.0f}) {
        const std::size_t extra = presplit_triangles(tris, budget, 2).size() - tris.size();
        EXPECT_LE(extra, std::size_t(budget * 5000)) << budget;
        EXPECT_GE(extra, std::size_t(0.8f * budget * 5000)) << budget;
    }
}

TEST(Presplit, TheSamePiecesForAnyThreadCount) {
    // More triangles than one chunk of work, so that threads really share it.
    std::vector<Triangle> tris = random_soup(90000, 6, 0.02f);
    const std::vector<Triangle> slivers = sliver_soup(10000, 7);
    tris.insert(tris.end(), slivers.begin(), slivers.end());
    const std::vector<TrianglePiece> one = presplit_triangles(tris, 0.5f, 1);
    EXPECT_GT(one.size(), tris.size() + 40000);
    for (int threads : {2, 3}) {
        const std::vector<TrianglePiece> many = presplit_triangles(tris, 0.5f, threads);
        ASSERT_EQ(one.size(), many.size());
        EXPECT_EQ(std::memcmp(one.data(), many.data(), one.size() * sizeof(TrianglePiece)), 0);
    }
}

}  // namespace
}  // namespace glint
