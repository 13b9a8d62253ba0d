// `glint check`: golden-image regression testing. Each case is rendered by running this very
// executable (`glint render ...`) in a child process, so a manifest's settings are exactly render
// flags and a crashing case cannot take the whole check down; the outputs are read back,
// compared with the goldens, and reported.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/render_flags.h"
#include "check/bless.h"
#include "check/case_report.h"
#include "check/html_report.h"
#include "check/junit_report.h"
#include "check/manifest.h"
#include "check/render_jobs.h"
#include "check/shards.h"
#include "frame/frame_region.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::vector<CheckCase> load_cases(const CheckArgs& args) {
    const std::vector<SettingSpec> settable = manifest_settings();
    std::vector<CheckCase> cases = fs::is_directory(args.input)
                                       ? discover_cases(args.input, settable)
                                       : load_manifest(args.input, args.update, settable);
    if (args.only.empty()) return cases;
    std::vector<CheckCase> chosen;
    for (const std::string& name : args.only) {
        if (std::any_of(chosen.begin(), chosen.end(),
                        [&](const CheckCase& c) { return c.name == name; }))
            continue;  // Named twice: run it once (two runs would write the same files).
        auto it = std::find_if(cases.begin(), cases.end(),
                               [&](const CheckCase& c) { return c.name == name; });
        if (it == cases.end())
            throw ManifestError(args.input.string() + ": --case " + name + ": no such case");
        chosen.push_back(*it);
    }
    return chosen;
}

fs::path make_out_dir(const CheckArgs& args) {
    if (!args.out_dir.empty()) {
        std::error_code ec;
        fs::create_directories(args.out_dir, ec);
        if (ec) throw Error(args.out_dir.string() + ": cannot create folder: " + ec.message());
        return args.out_dir;
    }
    std::string pattern = (fs::temp_directory_path() / "glint-check-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw Error(pattern + ": cannot create temporary folder");
    return pattern;
}

/// The render's output: beside the other new renders, in the golden's format.
fs::path render_path(const fs::path& out_dir, const CheckCase& c) {
    return out_dir / (c.name + c.golden.extension().string());
}

std::vector<std::string> render_args(const CheckCase& c, const fs::path& output) {
    std::vector<std::string> args = {"render", c.scene.string(), "-o", output.string(), "--quiet"};
    args.insert(args.end(), c.flags.begin(), c.flags.end());
    return args;
}

/// Rejects settings `glint render` would reject (bad values, not only bad keys) up front, as a
/// manifest error, by parsing the render command line the case will use. The parser's message
/// (printed to std::cerr by CLI11) is captured to become part of the one-line error. Returns
/// the case's cost for --shard: its pixels times its samples per pixel.
double validate_settings(const std::string& manifest, const CheckCase& c, const fs::path& output) {
    std::vector<std::string> args = render_args(c, output);
    args.insert(args.begin(), "glint");
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::ostringstream message;
    std::streambuf* const cerr = std::cerr.rdbuf(message.rdbuf());
    const CommandLine line = parse_command_line(int(argv.size()), argv.data());
    std::cerr.rdbuf(cerr);
    if (line.exit_code || !line.render) {
        const std::string text = message.str();
        throw ManifestError(manifest + ": case '" + c.name +
                            "': settings: " + text.substr(0, text.find('\n')));
    }
    // Without --res, the render's default size (a camera's aspect changes it little).
    const RenderArgs& r = *line.render;
    const double pixels = r.width > 0 ? double(r.width) * r.height : 1280.0 * 720.0;
    return pixels * r.spp;
}

/// Renders share the machine: with several at once, each gets a share of the cores (unless its
/// settings fix --threads). Thread counts never change the image.
void share_threads(std::vector<RenderJob>& jobs, int parallel) {
    if (parallel <= 1) return;
    const int threads = std::max(1, int(std::thread::hardware_concurrency()) / parallel);
    for (RenderJob& j : jobs)
        if (std::find(j.args.begin(), j.args.end(), "--threads") == j.args.end())
            j.args.insert(j.args.end(), {"--threads", std::to_string(threads)});
}

/// Compares a finished render with its golden and writes the heat map for a warning or failure.
CaseReport judge(const CheckCase& c, const fs::path& out_dir, const RenderOutcome& outcome) {
    CaseReport r;
    r.name = c.name;
    r.scene = c.scene;
    r.golden = c.golden;
    r.actual = render_path(out_dir, c);
    r.log = out_dir / (c.name + ".log");
    r.seconds = outcome.seconds;
    r.rendered = outcome.exit_code == 0 && fs::exists(r.actual);
    if (!r.rendered) {
        r.reason = "render failed (exit " + std::to_string(outcome.exit_code) +
                   "): " + outcome.message + " [log: " + r.log.string() + "]";
        return r;
    }
    try {
        Comparison cmp =
            compare_case(read_channels(r.actual), read_channels(c.golden), c.thresholds);
        if (cmp.status != Status::pass) {
            r.diff = out_dir / (c.name + ".diff.png");
            write_display_image(cmp.heat, r.diff, {0.0f, Tonemap::none});
        }
        cmp.heat = {};
        r.status = cmp.status;
        r.reason = cmp.reason;
        r.comparison = std::move(cmp);
        r.compared = true;
    } catch (const Error& e) {
        r.status = Status::fail;
        r.reason = e.what();
    }
    return r;
}

/// A one-line status on a terminal, rewritten in place.
class ProgressLine {
  public:
    explicit ProgressLine(bool enabled) : enabled_(enabled) {}
    void show(std::size_t done, std::size_t total, std::size_t running) {
        if (enabled_) std::fprintf(stderr, "\r\033[K[%zu/%zu] %zu rendering", done, total, running);
    }
    void clear() {
        if (enabled_) std::fprintf(stderr, "\r\033[K");
    }

  private:
    bool enabled_;
};

/// --update: writes the new renders over the goldens, every file named; returns false when a
/// case could not be blessed because its render failed.
bool bless_cases(const std::vector<CaseReport>& reports, bool all) {
    bool ok = true;
    for (const CaseReport& r : reports) {
        if (!all && r.status != Status::fail) continue;
        if (!r.rendered) {
            std::cerr << "glint: not blessing '" << r.name << "': its render failed\n";
            ok = false;
            continue;
        }
        bless(r.actual, r.golden);
        std::printf("blessed %s: wrote %s\n", r.name.c_str(), r.golden.string().c_str());
    }
    return ok;
}

/// The report files a run writes, and its exit code: 1 when a case failed.
int report(const CheckArgs& args, const std::vector<CaseReport>& reports,
           const std::string& manifest, const fs::path& out_dir) {
    int failed = 0, warned = 0;
    for (const CaseReport& r : reports) {
        failed += r.status == Status::fail;
        warned += r.status == Status::warn;
    }
    std::printf("%d failed, %d warned, %zu passed of %zu", failed, warned,
                reports.size() - failed - warned, reports.size());
    if (!out_dir.empty()) std::printf("; renders in %s", out_dir.string().c_str());
    std::printf("\n");
    const std::string title = "glint check: " + manifest;
    if (!args.report.empty()) {
        const auto files = write_html_report(args.report, reports, title);
        std::printf("report: %s (%zu images beside it)\n", args.report.string().c_str(),
                    files.size() - 1);
    }
    if (!args.junit.empty()) {
        write_junit_report(args.junit, reports, title);
        std::printf("junit: %s\n", args.junit.string().c_str());
    }
    return failed ? 1 : 0;
}

/// --collect: one report of several shards' results.
int collect(const CheckArgs& args) {
    std::string manifest;
    std::vector<CaseReport> reports;
    try {
        reports = collect_shards(args.collect, manifest);
    } catch (const CollectError& e) {
        std::cerr << "glint: error: " << e.what() << '\n';
        return 2;
    }
    for (const CaseReport& r : reports) std::printf("%s\n", summary_line(r).c_str());
    return report(args, reports, manifest, {});
}

}  // namespace

void add_check_options(CLI::App& check, CheckArgs& k) {
    CLI::Option* manifest =
        check
            .add_option("manifest", k.input, "A JSON manifest, or a folder of X.gltf + X.golden.*")
            ->check(CLI::ExistingPath);
    check.add_option("--out", k.out_dir, "Folder for new renders and diffs (default: temporary)");
    check.add_option("--report", k.report, "Write an HTML report (images beside it)");
    check.add_option("--junit", k.junit, "Write a JUnit XML file");
    CLI::Option* update =
        check.add_flag("--update", k.update, "Bless the new renders of failing cases as goldens");
    check.add_flag("--all", k.all, "With --update: bless every case")->needs(update);
    check.add_option("--jobs", k.jobs, "Cases rendered at once (default 1: each uses all cores)")
        ->check(CLI::Range(1, 256));
    check.add_option("--case", k.only, "Run only this case (repeatable)");
    CLI::Option* shard =
        check
            .add_option("--shard", k.shard, "Run shard I (0-based) of N of the cases; needs --out")
            ->check(parser_validator(parse_tile, "I/N with 0 <= I < N"));
    CLI::Option* collect =
        check
            .add_option("--collect", k.collect,
                        "Report the results of shard folders (--shard's --out) as one run")
            ->check(CLI::ExistingDirectory)
            ->excludes(manifest)
            ->excludes(shard);
    // Exactly one of a manifest to run and shards to collect.
    check.callback([manifest, collect] {
        if (manifest->count() == 0 && collect->count() == 0)
            throw CLI::RequiredError("manifest (or --collect)");
    });
    shard->needs(manifest);
}

int run_check(const CheckArgs& args) {
    if (!args.collect.empty()) return collect(args);
    std::vector<CheckCase> cases;
    std::vector<std::string> identity;
    fs::path out_dir;
    // The CLI has validated --shard already.
    const bool sharded = !args.shard.empty();
    const TileChoice shard = parse_tile(args.shard).value_or(TileChoice{});
    try {
        cases = load_cases(args);
        if (sharded && args.out_dir.empty())
            throw ManifestError("--shard " + args.shard +
                                ": needs --out, the folder --collect will read");
        out_dir = make_out_dir(args);
        // Every case is checked, also in a shard: a manifest error fails every shard alike.
        std::vector<double> costs;
        for (const CheckCase& c : cases) {
            std::error_code ec;
            if (fs::equivalent(render_path(out_dir, c), c.golden, ec))
                throw ManifestError("--out " + out_dir.string() + ": the new render of '" + c.name +
                                    "' would overwrite its golden " + c.golden.string());
            costs.push_back(validate_settings(args.input.string(), c, render_path(out_dir, c)));
        }
        if (sharded) {
            identity = manifest_identity(cases);
            std::vector<CheckCase> mine;
            for (std::size_t i : shard_cases(cases, costs, shard.index, shard.count))
                mine.push_back(cases[i]);
            cases = std::move(mine);
        }
    } catch (const ManifestError& e) {
        std::cerr << "glint: error: " << e.what() << '\n';
        return 2;
    }

    std::vector<RenderJob> jobs;
    for (const CheckCase& c : cases)
        jobs.push_back({render_args(c, render_path(out_dir, c)), out_dir / (c.name + ".log")});
    share_threads(jobs, args.jobs);

    std::vector<CaseReport> reports(cases.size());
    std::size_t done = 0;
    ProgressLine progress(isatty(STDERR_FILENO));
    progress.show(0, cases.size(), std::min<std::size_t>(args.jobs, cases.size()));
    run_jobs(fs::read_symlink("/proc/self/exe"), jobs, args.jobs,
             [&](std::size_t i, const RenderOutcome& outcome) {
                 reports[i] = judge(cases[i], out_dir, outcome);
                 ++done;
                 progress.clear();
                 std::printf("%s\n", summary_line(reports[i]).c_str());
                 std::fflush(stdout);
                 const std::size_t left = cases.size() - done;
                 if (left)
                     progress.show(done, cases.size(), std::min<std::size_t>(args.jobs, left));
             });

    if (sharded)
        write_shard_results(out_dir,
                            {args.input.string(), identity, shard.index, shard.count, reports});
    const int code = report(args, reports, args.input.string(), out_dir);
    if (args.update) return bless_cases(reports, args.all) ? 0 : 1;
    return code;
}

}  // namespace glint
