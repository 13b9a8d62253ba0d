// glint check's shards (src/check/shards.cpp): how cases are dealt, and shard results written
// and collected without losing a field.

#include "check/shards.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::vector<CheckCase> named_cases(int n) {
    std::vector<CheckCase> cases(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) cases[std::size_t(i)].name = "case" + std::to_string(100 + i);
    return cases;
}

std::vector<std::string> names_of(const std::vector<CheckCase>& cases,
                                  const std::vector<std::size_t>& chosen) {
    std::vector<std::string> out;
    for (std::size_t i : chosen) out.push_back(cases[i].name);
    std::sort(out.begin(), out.end());
    return out;
}

TEST(Shards, EveryCaseIsInExactlyOneShard) {
    const std::vector<CheckCase> cases = named_cases(23);
    std::vector<double> costs;
    for (int i = 0; i < 23; ++i) costs.push_back(double((i * 7) % 5 + 1));
    for (int count : {1, 2, 3, 7, 23, 30}) {
        std::multiset<std::size_t> seen;
        for (int s = 0; s < count; ++s)
            for (std::size_t c : shard_cases(cases, costs, s, count)) seen.insert(c);
        EXPECT_EQ(seen.size(), cases.size()) << count;
        for (std::size_t c = 0; c < cases.size(); ++c) EXPECT_EQ(seen.count(c), 1u) << count;
    }
}

TEST(Shards, TheSplitDoesNotDependOnTheManifestOrder) {
    std::vector<CheckCase> cases = named_cases(12);
    std::vector<double> costs = {5, 1, 1, 3, 2, 2, 8, 1, 4, 4, 2, 6};
    std::vector<std::size_t> perm(12);
    std::iota(perm.begin(), perm.end(), std::size_t(0));
    std::reverse(perm.begin(), perm.end());
    std::rotate(perm.begin(), perm.begin() + 5, perm.end());
    std::vector<CheckCase> shuffled;
    std::vector<double> shuffled_costs;
    for (std::size_t i : perm) {
        shuffled.push_back(cases[i]);
        shuffled_costs.push_back(costs[i]);
    }
    for (int s = 0; s < 4; ++s)
        EXPECT_EQ(names_of(cases, shard_cases(cases, costs, s, 4)),
                  names_of(shuffled, shard_cases(shuffled, shuffled_costs, s, 4)))
            << s;
}

TEST(Shards, CostsAreBalanced) {
    // Longest first to the least loaded: 8 | 6 | 5 | 4+4... with 3 shards of total 38.
    const std::vector<CheckCase> cases = named_cases(12);
    const std::vector<double> costs = {5, 1, 1, 3, 2, 2, 8, 1, 4, 4, 2, 6};
    double worst = 0.0;
    for (int s = 0; s < 3; ++s) {
        double load = 0.0;
        for (std::size_t c : shard_cases(cases, costs, s, 3)) load += costs[c];
        worst = std::max(worst, load);
    }
    EXPECT_LE(worst, 13.0);  // The best split has 13 (38 / 3 rounded up); LPT reaches it here.
    // Equal costs: shard sizes differ by at most one.
    const std::vector<double> equal(12, 1.0);
    for (int s = 0; s < 5; ++s) {
        const std::size_t n = shard_cases(cases, equal, s, 5).size();
        EXPECT_TRUE(n == 2 || n == 3) << s << ": " << n;
    }
}

CaseReport sample_report(const fs::path& dir, const std::string& name) {
    CaseReport r;
    r.name = name;
    r.scene = "scenes/default.gltf";
    r.status = Status::warn;
    r.reason = "3 pixels \"differ\"";
    r.rendered = r.compared = true;
    r.actual = dir / (name + ".png");
    r.golden = "goldens/" + name + ".png";
    r.diff = dir / (name + ".diff.png");
    r.log = dir / (name + ".log");
    r.seconds = 1.25;
    r.comparison.status = Status::warn;
    r.comparison.reason = r.reason;
    r.comparison.failed = 3;
    r.comparison.failed_percent = 0.015;
    r.comparison.noise = true;
    r.comparison.bias = {0.5, -1.25, 2.0};
    r.comparison.metrics = {false, 1e-4, 2e-4, std::numeric_limits<double>::infinity(), 0.04, 7, 9,
                            3,     5,    20736};
    return r;
}

TEST(Shards, ResultsSurviveTheRoundTripAndAMove) {
    const fs::path base = test_scratch_dir("shards_round_trip");
    fs::remove_all(base);
    const std::vector<CheckCase> cases = named_cases(2);
    const std::vector<std::string> identity = manifest_identity(cases);
    for (int s = 0; s < 2; ++s) {
        const fs::path dir = base / ("s" + std::to_string(s));
        fs::create_directories(dir);
        write_shard_results(
            dir, {"m.json", identity, s, 2, {sample_report(dir, cases[std::size_t(s)].name)}});
    }
    fs::rename(base / "s1", base / "moved");
    std::string manifest;
    const std::vector<CaseReport> got = collect_shards({base / "moved", base / "s0"}, manifest);
    EXPECT_EQ(manifest, "m.json");
    ASSERT_EQ(got.size(), 2u);
    const CaseReport want = sample_report(base / "moved", "case101");
    const CaseReport& r = got[1];  // Manifest order, whatever the folders' order.
    EXPECT_EQ(got[0].name, "case100");
    EXPECT_EQ(r.name, want.name);
    EXPECT_EQ(r.scene, want.scene);
    EXPECT_EQ(r.status, want.status);
    EXPECT_EQ(r.reason, want.reason);
    EXPECT_EQ(r.actual, want.actual);  // Inside the folder: found where it was moved.
    EXPECT_EQ(r.diff, want.diff);
    EXPECT_EQ(r.log, want.log);
    EXPECT_EQ(r.golden, want.golden);
    EXPECT_EQ(r.seconds, want.seconds);
    EXPECT_EQ(r.comparison.failed, 3u);
    EXPECT_EQ(r.comparison.failed_percent, 0.015);
    EXPECT_TRUE(r.comparison.noise);
    EXPECT_EQ(r.comparison.bias, want.comparison.bias);
    const CompareResult& m = r.comparison.metrics;
    EXPECT_TRUE(std::isinf(m.psnr));
    EXPECT_EQ(m.mean_error, 1e-4);
    EXPECT_EQ(m.rms_error, 2e-4);
    EXPECT_EQ(m.max_error, 0.04);
    EXPECT_EQ(m.max_x, 7);
    EXPECT_EQ(m.max_y, 9);
    EXPECT_EQ(m.pixels_failed, 3u);
    EXPECT_EQ(m.pixels_warned, 5u);
    EXPECT_EQ(m.pixels, 20736u);
}

TEST(Shards, IncompleteOrForeignCollectionsAreRefusedByName) {
    const fs::path base = test_scratch_dir("shards_refused");
    fs::remove_all(base);
    const std::vector<CheckCase> cases = named_cases(3);
    auto write = [&](const std::string& dir, int s, int n, const std::vector<CheckCase>& from) {
        fs::create_directories(base / dir);
        write_shard_results(base / dir, {"m.json", manifest_identity(from), s, n, {}});
        return base / dir;
    };
    const fs::path a = write("a", 0, 3, cases), b = write("b", 1, 3, cases);
    const fs::path other = write("other", 2, 3, named_cases(4));
    std::string manifest;
    auto message = [&](const std::vector<fs::path>& dirs) {
        try {
            collect_shards(dirs, manifest);
        } catch (const CollectError& e) {
            return std::string(e.what());
        }
        return std::string("(collected)");
    };
    EXPECT_EQ(message({a, b}), "--collect: shard 2/3 of m.json missing");
    EXPECT_NE(message({a, b, other}).find("does not belong with"), std::string::npos);
    EXPECT_NE(message({a, a, b}).find("shard 0/3 was given twice"), std::string::npos);
    EXPECT_EQ(message({base}), base.string() + ": not a shard's results (no glint-shard.json)");
}

}  // namespace
}  // namespace glint
