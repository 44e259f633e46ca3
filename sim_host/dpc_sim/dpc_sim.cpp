// dpc_sim: a study on the host, by default the paper's Sec. IV study (see --help).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "cli.hpp"
#include "plot_script.hpp"
#include "rejection.hpp"
#include "report.hpp"
#include "sim/mode_names.hpp"
#include "simulation.hpp"
#include "study_file.hpp"


namespace fs = std::filesystem;
using namespace dpc::sim;

namespace {

constexpr int kExitWriteFailed = 1;
constexpr int kExitUsage = 2;

void print_line(const SimResult &r, const RunMetrics &m) {
    std::printf("%-10s %-6s rms [deg] phi %.4g theta %.4g psi %.4g", dpc::mode_name(r.study.controller.mode),
                precision_name(r.precision), m.whole.rms_deg[0], m.whole.rms_deg[1], m.whole.rms_deg[2]);
    if (m.last.samples > 0)
        std::printf(" | last 60%% %.4g %.4g %.4g", m.last.rms_deg[0], m.last.rms_deg[1], m.last.rms_deg[2]);
    std::printf("%s\n", m.diverged ? "  (diverges)" : "");
}

bool write_text(const fs::path &path, const std::string &text) {
    std::FILE *f = std::fopen(path.c_str(), "w");
    if (f == nullptr) return false;
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    return std::fclose(f) == 0 && written;
}

/// Runs one controller into dir. Returns the exit status (0 ok).
int run_one(const LoadedStudy &study, Precision precision, const fs::path &dir, RunMetrics &metrics) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        std::fprintf(stderr, "dpc_sim: error: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
        return kExitWriteFailed;
    }
    const SimResult r = run_simulation(study.study, precision, study.schedule);
    if (!dpc::ok(r.init_status)) {
        std::fprintf(stderr, "dpc_sim: error: %s\n", rejection_message(r).c_str());
        return kExitUsage;
    }
    metrics = compute_metrics(r);
    const std::string csv = (dir / "trajectory.csv").string(), json = (dir / "summary.json").string();
    const std::string prediction = (dir / "prediction.csv").string();
    if (!write_trajectory_csv(r, csv) || !write_summary_json(r, metrics, json) || !write_prediction_csv(r, prediction) ||
        !write_text(dir / "study.json", study_to_json(study))) {
        std::fprintf(stderr, "dpc_sim: error: cannot write the results in %s\n", dir.c_str());
        return kExitWriteFailed;
    }
    print_line(r, metrics);
    return 0;
}

int plot(const fs::path &dir) {
    std::string command;
    if (!run_plot_script(DPC_PLOT_SCRIPT, {dir.string()}, command)) {
        std::fprintf(stderr, "dpc_sim: error: plotting failed (%s); python3-matplotlib installed?\n", command.c_str());
        return kExitWriteFailed;
    }
    return 0;
}

}  // namespace

int run(int argc, char **argv) {
    CliOptions cli;
    const std::string error = parse_cli(std::vector<std::string>(argv + 1, argv + argc), cli);
    if (!error.empty()) {
        std::fprintf(stderr, "dpc_sim: error: %s\n", error.c_str());
        return kExitUsage;
    }
    if (cli.help) {
        std::fputs(usage().c_str(), stdout);
        return 0;
    }
    if (cli.list_modes) {
        for (const std::string &name : mode_names()) std::printf("%s\n", name.c_str());
        return 0;
    }
    const fs::path out = cli.out_dir;
    if (!cli.compare) {
        RunMetrics m;
        return run_one(cli.study, cli.precision, out, m);
    }
    std::vector<ComparisonEntry> entries;
    for (dpc::Mode mode : all_modes()) {
        LoadedStudy s = cli.study;
        s.study.controller.mode = mode;
        ComparisonEntry e{dpc::mode_name(mode), {}};
        if (const int rc = run_one(s, cli.precision, out / e.controller, e.metrics)) return rc;
        entries.push_back(e);
    }
    if (!write_comparison(entries, (out / "comparison.md").string(), (out / "comparison.csv").string())) {
        std::fprintf(stderr, "dpc_sim: error: cannot write the comparison table in %s\n", out.c_str());
        return kExitWriteFailed;
    }
    std::printf("wrote %s\n", (out / "comparison.md").c_str());
    return cli.plots ? plot(out) : 0;
}

int main(int argc, char **argv) {
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc &) {
        std::fprintf(stderr, "dpc_sim: error: out of memory (a run is kept in memory; use fewer --steps)\n");
        return kExitWriteFailed;
    }
}
