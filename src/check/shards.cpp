#include "check/shards.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>

#include "base/error.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* results_file = "glint-shard.json";
constexpr const char* format = "glint check shard 1";

Status status_from(const std::string& s) {
    return s == "PASS" ? Status::pass : s == "WARN" ? Status::warn : Status::fail;
}

/// A path inside `dir` relative to it; other paths (goldens, scenes) as they were given.
std::string portable(const fs::path& p, const fs::path& dir) {
    if (p.empty()) return "";
    const fs::path rel = p.lexically_relative(dir);
    const bool inside = !rel.empty() && *rel.begin() != "..";
    return inside ? "@/" + rel.generic_string() : p.generic_string();
}

fs::path resolved(const std::string& s, const fs::path& dir) {
    if (s.rfind("@/", 0) == 0) return dir / s.substr(2);
    return s;
}

/// JSON has no infinity; an identical image's PSNR is one, so it is written as null.
json finite_or_null(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}
double from_finite_or_null(const json& j) {
    return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

json to_json(const CaseReport& r, const fs::path& dir) {
    const Comparison& c = r.comparison;
    const CompareResult& m = c.metrics;
    return {{"name", r.name},
            {"scene", r.scene.generic_string()},
            {"status", status_name(r.status)},
            {"reason", r.reason},
            {"rendered", r.rendered},
            {"compared", r.compared},
            {"actual", portable(r.actual, dir)},
            {"golden", r.golden.generic_string()},
            {"diff", portable(r.diff, dir)},
            {"log", portable(r.log, dir)},
            {"seconds", r.seconds},
            {"comparison",
             {{"status", status_name(c.status)},
              {"reason", c.reason},
              {"failed", c.failed},
              {"failed_percent", c.failed_percent},
              {"noise", c.noise},
              {"bias", c.bias},
              {"metrics",
               {{"passed", m.passed},
                {"mean_error", m.mean_error},
                {"rms_error", m.rms_error},
                {"psnr", finite_or_null(m.psnr)},
                {"max_error", m.max_error},
                {"max_x", m.max_x},
                {"max_y", m.max_y},
                {"pixels_failed", m.pixels_failed},
                {"pixels_warned", m.pixels_warned},
                {"pixels", m.pixels}}}}}};
}

CaseReport from_json(const json& j, const fs::path& dir) {
    CaseReport r;
    r.name = j.at("name").get<std::string>();
    r.scene = j.at("scene").get<std::string>();
    r.status = status_from(j.at("status").get<std::string>());
    r.reason = j.at("reason").get<std::string>();
    r.rendered = j.at("rendered").get<bool>();
    r.compared = j.at("compared").get<bool>();
    r.actual = resolved(j.at("actual").get<std::string>(), dir);
    r.golden = j.at("golden").get<std::string>();
    r.diff = resolved(j.at("diff").get<std::string>(), dir);
    r.log = resolved(j.at("log").get<std::string>(), dir);
    r.seconds = j.at("seconds").get<double>();
    const json& c = j.at("comparison");
    r.comparison.status = status_from(c.at("status").get<std::string>());
    r.comparison.reason = c.at("reason").get<std::string>();
    r.comparison.failed = c.at("failed").get<std::size_t>();
    r.comparison.failed_percent = c.at("failed_percent").get<double>();
    r.comparison.noise = c.at("noise").get<bool>();
    r.comparison.bias = c.at("bias").get<std::array<double, 3>>();
    const json& m = c.at("metrics");
    CompareResult& out = r.comparison.metrics;
    out.passed = m.at("passed").get<bool>();
    out.mean_error = m.at("mean_error").get<double>();
    out.rms_error = m.at("rms_error").get<double>();
    out.psnr = from_finite_or_null(m.at("psnr"));
    out.max_error = m.at("max_error").get<double>();
    out.max_x = m.at("max_x").get<int>();
    out.max_y = m.at("max_y").get<int>();
    out.pixels_failed = m.at("pixels_failed").get<std::size_t>();
    out.pixels_warned = m.at("pixels_warned").get<std::size_t>();
    out.pixels = m.at("pixels").get<std::size_t>();
    return r;
}

ShardResults read_shard_results(const fs::path& dir) {
    const fs::path file = dir / results_file;
    std::ifstream in(file);
    if (!in) throw CollectError(dir.string() + ": not a shard's results (no " + results_file + ")");
    const json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.value("format", "") != format)
        throw CollectError(file.string() + ": not glint check shard results");
    try {
        ShardResults s;
        s.manifest = j.at("manifest").get<std::string>();
        s.identity = j.at("identity").get<std::vector<std::string>>();
        s.index = j.at("shard").at(0).get<int>();
        s.count = j.at("shard").at(1).get<int>();
        for (const json& r : j.at("reports")) s.reports.push_back(from_json(r, dir));
        return s;
    } catch (const json::exception& e) {
        throw CollectError(file.string() + ": malformed shard results: " + e.what());
    }
}

}  // namespace

std::vector<std::size_t> shard_cases(const std::vector<CheckCase>& cases,
                                     const std::vector<double>& costs, int index, int count) {
    std::vector<std::size_t> order(cases.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (costs[a] != costs[b]) return costs[a] > costs[b];
        return cases[a].name < cases[b].name;
    });
    std::vector<double> load(std::size_t(count), 0.0);
    std::vector<std::size_t> mine;
    for (std::size_t c : order) {
        const auto least = std::min_element(load.begin(), load.end()) - load.begin();
        load[std::size_t(least)] += costs[c];
        if (least == index) mine.push_back(c);
    }
    std::sort(mine.begin(), mine.end());
    return mine;
}

std::vector<std::string> manifest_identity(const std::vector<CheckCase>& cases) {
    std::vector<std::string> out;
    for (const CheckCase& c : cases) {
        std::string line =
            c.name + "\t" + c.scene.generic_string() + "\t" + c.golden.generic_string() + "\t";
        for (const std::string& f : c.flags) line += f + " ";
        out.push_back(line);
    }
    return out;
}

void write_shard_results(const fs::path& dir, const ShardResults& results) {
    json reports = json::array();
    for (const CaseReport& r : results.reports) reports.push_back(to_json(r, dir));
    const json j = {{"format", format},
                    {"manifest", results.manifest},
                    {"identity", results.identity},
                    {"shard", {results.index, results.count}},
                    {"reports", reports}};
    // Written beside and renamed: a shard killed while writing leaves no half a file to collect.
    const fs::path file = dir / results_file,
                   temporary = dir / (std::string(results_file) + ".tmp");
    {
        std::ofstream out(temporary);
        out << j.dump(1) << '\n';
        if (!out) throw Error(temporary.string() + ": cannot write");
    }
    std::error_code ec;
    fs::rename(temporary, file, ec);
    if (ec) throw Error(file.string() + ": cannot write: " + ec.message());
}

std::vector<CaseReport> collect_shards(const std::vector<fs::path>& dirs, std::string& manifest) {
    if (dirs.empty()) throw CollectError("--collect: no shard folders given");
    std::vector<ShardResults> shards;
    for (const fs::path& d : dirs) shards.push_back(read_shard_results(d));
    const ShardResults& first = shards.front();
    std::vector<const fs::path*> by_index(std::size_t(first.count), nullptr);
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const ShardResults& s = shards[i];
        if (s.manifest != first.manifest || s.identity != first.identity || s.count != first.count)
            throw CollectError(dirs[i].string() + ": shard " + std::to_string(s.index) + "/" +
                               std::to_string(s.count) + " of " + s.manifest +
                               " does not belong with " + dirs[0].string() + "'s shard " +
                               std::to_string(first.index) + "/" + std::to_string(first.count) +
                               " of " + first.manifest + " (a different manifest or split)");
        if (s.index < 0 || s.index >= s.count)
            throw CollectError(dirs[i].string() + ": shard index " + std::to_string(s.index) +
                               " outside 0.." + std::to_string(s.count - 1));
        if (by_index[std::size_t(s.index)])
            throw CollectError(dirs[i].string() + ": shard " + std::to_string(s.index) + "/" +
                               std::to_string(s.count) + " was given twice (also " +
                               by_index[std::size_t(s.index)]->string() + ")");
        by_index[std::size_t(s.index)] = &dirs[i];
    }
    std::string missing;
    for (int i = 0; i < first.count; ++i)
        if (!by_index[std::size_t(i)])
            missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" +
                       std::to_string(first.count);
    if (!missing.empty())
        throw CollectError("--collect: shard" +
                           std::string(missing.find(',') == std::string::npos ? " " : "s ") +
                           missing + " of " + first.manifest + " missing");

    // Back in manifest order, every case exactly once.
    std::vector<CaseReport> out;
    for (const std::string& line : first.identity) {
        const std::string name = line.substr(0, line.find('\t'));
        std::vector<const CaseReport*> found;
        for (const ShardResults& s : shards)
            for (const CaseReport& r : s.reports)
                if (r.name == name) found.push_back(&r);
        if (found.size() != 1)
            throw CollectError("--collect: case '" + name + "' is in " +
                               std::to_string(found.size()) + " shards, not 1");
        out.push_back(*found.front());
    }
    manifest = first.manifest;
    return out;
}

}  // namespace glint
