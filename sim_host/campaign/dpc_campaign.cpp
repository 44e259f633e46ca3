// dpc_campaign: the Monte Carlo robustness campaign of a study (see --help).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstring>
#include <thread>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "plot_script.hpp"
#include "shard_merge.hpp"
#include "sim/paper_study.hpp"


namespace fs = std::filesystem;
using namespace dpc::sim;

namespace {

constexpr int kExitWriteFailed = 1;
constexpr int kExitUsage = 2;

/// The help text after the draws.
const char *const kUsageRest =
    "mode flies the same draws. Run i draws from its own substreams of the seed, so the\n"
    "results do not depend on threads, order or shards.\n"
    "\n"
    "Writes DIR/runs.csv (every run and mode), DIR/campaign.{md,csv,json} (per controller:\n"
    "bounded fraction, median and 95th percentile of the last-60 % RMS error per axis with an\n"
    "unbounded run counted as infinite, the bounded fraction by delay error) and\n"
    "DIR/campaign.png (box plots).\n"
    "\n"
    "  --config FILE   the study the runs perturb (its controller, reference, disturbance, ...)\n"
    "  --runs N        runs, 1..10000000 (default 1000)\n"
    "  --seed S        campaign seed (default 1)\n"
    "  --steps N       samples per run (default: the study's)\n"
    "  --threads T     worker threads (default: every core)\n"
    "  --shard I/N     run only slice I of N (0 <= I < N): runs [I R / N, (I+1) R / N); writes\n"
    "                  DIR/runs.csv only. 'dpc_campaign merge' combines the slices into the\n"
    "                  tables and figure of the whole campaign, bit for bit\n"
    "  --precision P   float: libdpc through the C API (default); double: the C++ core\n"
    "  --no-plots      skip the figure\n"
    "\n"
    "Exit status: 0 done, 1 could not write, 2 bad command line, study or shard set.\n";

/// The help text; the draws it states are CampaignSpec's defaults.
std::string usage() {
    const CampaignSpec d;
    char draws[400];
    std::snprintf(draws, sizeof draws,
                  "study's: Ixx, Iyy, Izz, Ixz, S and gamma each times U(%g, %g), mass U(%g, %g) kg, true\n"
                  "delay h + U{%+d..%+d} samples, measurement noise %g deg and %g deg/s. Every controller\n",
                  1 - d.inertia_spread, 1 + d.inertia_spread, d.mass_min_kg, d.mass_max_kg, -d.delay_error_max,
                  d.delay_error_max, d.noise_angle_rad * kDegPerRad, d.noise_rate_rad_s * kDegPerRad);
    return std::string(
               "usage: dpc_campaign [--config STUDY.json] [--runs N] [--seed S] [--steps N] [--threads T]\n"
               "                    [--shard I/N] [--precision float|double] [--no-plots] --out DIR\n"
               "       dpc_campaign merge [--no-plots] --out DIR SHARD_DIR...\n"
               "\n"
               "Flies N closed loops of the study (default: the paper study) on plants drawn around the\n") +
           draws + kUsageRest;
}

bool parse_long(const std::string &s, long lo, long hi, long &v) {
    if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
    char *end = nullptr;
    errno = 0;
    v = std::strtol(s.c_str(), &end, 10);
    return errno == 0 && end == s.c_str() + s.size() && v >= lo && v <= hi;
}

int plot(const fs::path &dir) {
    std::string command;
    if (!run_plot_script(DPC_CAMPAIGN_PLOT, {dir.string()}, command)) {
        std::fprintf(stderr, "dpc_campaign: error: plotting failed (%s)\n", command.c_str());
        return kExitWriteFailed;
    }
    return 0;
}

/// runs.csv, the tables and the figure of a whole campaign from its records.
int write_results(const CampaignSpec &spec, const std::vector<RunRecord> &records, const fs::path &dir, bool plots) {
    if (!write_runs_csv(spec, records, (dir / "runs.csv").string()) ||
        !write_campaign_tables(spec, summarize(spec, records), dir.string())) {
        std::fprintf(stderr, "dpc_campaign: error: cannot write the results in %s\n", dir.c_str());
        return kExitWriteFailed;
    }
    std::printf("wrote %s\n", (dir / "campaign.md").c_str());
    return plots ? plot(dir) : 0;
}

int merge(const std::vector<std::string> &args) {
    bool plots = true;
    std::string out;
    std::vector<std::string> shards;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--no-plots") {
            plots = false;
        } else if (args[i] == "--out") {
            if (i + 1 >= args.size()) break;
            out = args[++i];
        } else {
            shards.push_back(args[i]);
        }
    }
    if (out.empty() || shards.empty()) {
        std::fprintf(stderr, "dpc_campaign: error: merge needs --out DIR and at least one shard directory\n");
        return kExitUsage;
    }
    std::vector<RunsShard> read(shards.size());
    for (size_t i = 0; i < shards.size(); ++i) {
        const std::string error = read_runs_csv((fs::path(shards[i]) / "runs.csv").string(), read[i]);
        if (!error.empty()) {
            std::fprintf(stderr, "dpc_campaign: error: %s\n", error.c_str());
            return kExitUsage;
        }
    }
    CampaignSpec spec;
    std::vector<RunRecord> all;
    const std::string error = merge_shards(read, spec, all);
    if (!error.empty()) {
        std::fprintf(stderr, "dpc_campaign: error: %s\n", error.c_str());
        return kExitUsage;
    }
    std::error_code ec;
    fs::create_directories(out, ec);
    return write_results(spec, all, out, plots);
}

}  // namespace

int main(int argc, char **argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "merge") return merge(std::vector<std::string>(args.begin() + 1, args.end()));
    CampaignSpec spec;
    spec.base = LoadedStudy{paper_study<double>(), {}, "", ""};
    std::string out, config;
    long threads = 0, shard = 0, shards = 1, steps = 0;
    bool plots = true;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        const bool has_value = i + 1 < args.size();
        long v = 0;
        std::string error;
        if (a == "--help" || a == "-h") {
            std::fputs(usage().c_str(), stdout);
            return 0;
        } else if (a == "--no-plots") {
            plots = false;
        } else if (a == "--out" && has_value) {
            out = args[++i];
        } else if (a == "--config" && has_value) {
            config = args[++i];
        } else if (a == "--runs" && has_value && parse_long(args[i + 1], 1, 10000000L, v)) {
            spec.runs = v;
            ++i;
        } else if (a == "--seed" && has_value && parse_long(args[i + 1], 0, LONG_MAX, v)) {
            spec.seed = static_cast<std::uint64_t>(v);
            ++i;
        } else if (a == "--steps" && has_value && parse_long(args[i + 1], 1, 1000000L, v)) {
            steps = v;
            ++i;
        } else if (a == "--threads" && has_value && parse_long(args[i + 1], 1, 1024, v)) {
            threads = v;
            ++i;
        } else if (a == "--precision" && has_value && (args[i + 1] == "float" || args[i + 1] == "double")) {
            spec.precision = args[++i] == "float" ? Precision::Float : Precision::Double;
        } else if (a == "--shard" && has_value) {
            const std::string s = args[++i];
            const size_t slash = s.find('/');
            if (slash == std::string::npos || !parse_long(s.substr(0, slash), 0, 1000000L, shard) ||
                !parse_long(s.substr(slash + 1), 1, 1000000L, shards) || shard >= shards) {
                std::fprintf(stderr, "dpc_campaign: error: --shard needs I/N with 0 <= I < N\n");
                return kExitUsage;
            }
        } else {
            std::fprintf(stderr, "dpc_campaign: error: bad or incomplete argument '%s' (see --help)\n", a.c_str());
            return kExitUsage;
        }
    }
    if (out.empty()) {
        std::fprintf(stderr, "dpc_campaign: error: --out DIR is required (see --help)\n");
        return kExitUsage;
    }
    if (!config.empty()) {
        const std::string error = read_study_file(config, spec.base);
        if (!error.empty()) {
            std::fprintf(stderr, "dpc_campaign: error: %s\n", error.c_str());
            return kExitUsage;
        }
        if (!spec.base.schedule.empty()) {  // a campaign varies the plant under one design
            std::fprintf(stderr, "dpc_campaign: error: %s: controller.schedule: not supported by a campaign\n",
                         config.c_str());
            return kExitUsage;
        }
    }
    if (steps > 0) spec.base.study.steps = steps;
    spec.study_id = study_fingerprint(spec.base);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) {
        std::fprintf(stderr, "dpc_campaign: error: cannot create %s: %s\n", out.c_str(), ec.message().c_str());
        return kExitWriteFailed;
    }
    const ShardRuns slice = shard_runs(spec.runs, shard, shards);
    const long first = slice.first, last = slice.last;
    const unsigned workers = threads > 0 ? static_cast<unsigned>(threads) : std::max(1u, std::thread::hardware_concurrency());
    const auto t0 = std::chrono::steady_clock::now();
    std::mutex report;
    double last_report = 0;
    const std::vector<RunRecord> records = run_campaign(spec, first, last, workers, [&](long done, long total) {
        const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::lock_guard<std::mutex> lock(report);
        if (done == total || now - last_report >= 5) {  // stage, count, elapsed, every 5 s and at the end
            last_report = now;
            std::fprintf(stderr, "dpc_campaign: flying runs %ld/%ld, %.0f s\n", done, total, now);
        }
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("runs %ld..%ld of %ld, %zu controllers, %u threads: %.1f s\n", first, last - 1, spec.runs,
                spec.modes.size(), workers, seconds);
    if (shards > 1) {
        if (!write_runs_csv(spec, records, (fs::path(out) / "runs.csv").string())) {
            std::fprintf(stderr, "dpc_campaign: error: cannot write %s/runs.csv\n", out.c_str());
            return kExitWriteFailed;
        }
        std::printf("wrote shard %ld/%ld to %s/runs.csv; combine with dpc_campaign merge\n", shard, shards, out.c_str());
        return 0;
    }
    return write_results(spec, records, out, plots);
}
