#pragma once

// glint check --shard I/N and --collect: one check split across CI runners, then reported as one.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "check/case_report.h"
#include "check/check_case.h"

namespace glint {

/// The cases of shard `index` of `count`, as indices into `cases`, in manifest order. Cases are
/// dealt longest first (by `costs`, ties by name) to the shard with the least cost so far
/// (ties: the lowest index), so the split depends on the cases, not on their order in the
/// manifest, and every case is in exactly one shard.
std::vector<std::size_t> shard_cases(const std::vector<CheckCase>& cases,
                                     const std::vector<double>& costs, int index, int count);

/// A collection that cannot be reported: shards missing or repeated, from different manifests,
/// or a folder that holds no shard results. The message names them.
struct CollectError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// What a shard's folder records beside its renders, in `glint-shard.json`.
struct ShardResults {
    std::string manifest;               ///< The manifest as given to glint check.
    std::vector<std::string> identity;  ///< Every case of the manifest: name, scene, golden, flags.
    int index = 0, count = 1;
    std::vector<CaseReport> reports;  ///< This shard's cases.
};

/// One line per case of the whole manifest, for telling manifests apart.
std::vector<std::string> manifest_identity(const std::vector<CheckCase>& cases);

/// Writes `dir`/glint-shard.json; the reports' renders, diffs and logs, which lie in `dir`, are
/// recorded relative to it, so the folder can be moved (a CI artifact) before --collect.
void write_shard_results(const std::filesystem::path& dir, const ShardResults& results);

/// Reads every folder's shard results and checks that they are the `count` shards of one
/// manifest, each once. Returns the reports in the manifest's case order (paths resolved
/// against their folders), and the manifest through `manifest`. Throws CollectError.
std::vector<CaseReport> collect_shards(const std::vector<std::filesystem::path>& dirs,
                                       std::string& manifest);

}  // namespace glint
