// Figures of the design engine, printed: the exact margins of the paper design in every
// mode, the cost of one closed-loop spectral radius per mode (median of repeated runs) and
// of a whole margin report.
//   dpc_design_bench margins       margins of the paper design (Table II, r = 2, omega0 = 0.35)
//   dpc_design_bench timing        ms per spectral radius and per margin report
//   dpc_design_bench robust CSV    the robust search; visited designs into CSV
//   dpc_design_bench edges         rho just inside and outside each edge of the paper design
//                                  (the points test_design_margins.cpp simulates)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "dpc/paper_config.hpp"
#include "margins.hpp"
#include "robust_search.hpp"
#include "spectral_radius.hpp"

using namespace dpc;
using namespace dpc::design;

namespace {

Design paper_design() {
    Design d;
    paper_controller_params(paper_heli_params<double>(), Discretization::Euler, d);
    return d;
}

std::string range(const StableRange &r, int decimals) {
    if (r.empty) return "empty (nominal unstable)";
    char lo[64], hi[64];
    std::snprintf(lo, sizeof lo, "%+.*f", decimals, r.lo);
    std::snprintf(hi, sizeof hi, "%+.*f", decimals, r.hi);
    return std::string("[") + lo + (r.lo_at_limit ? " (range end)" : "") + ", " + hi +
           (r.hi_at_limit ? " (range end)" : "") + "]";
}

void print_margins(const Margins &m) {
    for (const ModeMargins &mm : m.modes) {
        std::printf("%s\n", mode_name(mm.mode));
        std::printf("  rho_nominal      %.6f\n", mm.rho_nominal);
        std::printf("  delay_samples    %s\n", range(mm.delay_samples, 0).c_str());
        std::printf("  stable offsets  ");
        for (int j : mm.stable_delay_offsets) std::printf(" %+d", j);
        std::printf("\n  delay_fraction   %s\n", range(mm.delay_fraction, 3).c_str());
        std::printf("  plant_mass_kg    %s\n", range(mm.plant_mass_kg, 3).c_str());
        std::printf("  input_gain       %s\n", range(mm.input_gain, 4).c_str());
        std::printf("  input_gain_dB    %s\n", range(mm.input_gain_dB, 2).c_str());
        std::printf("  spectral radii   %d\n", mm.spectral_radii);
    }
}

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

int run_margins() {
    const auto t0 = std::chrono::steady_clock::now();
    const Margins m = margins_all_modes(paper_design(), PlantFamily{});
    if (!m.error.empty()) {
        std::fprintf(stderr, "%s\n", m.error.c_str());
        return 1;
    }
    print_margins(m);
    std::printf("margin report, 5 modes on 2 threads: %.0f ms\n", ms_since(t0));
    return 0;
}

int run_timing() {
    const Mode modes[] = {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None};
    std::printf("mode        states  build ms  rho ms (median of 15)  margin report ms (1 thread)\n");
    for (Mode mode : modes) {
        Design d = paper_design();
        d.mode = mode;
        ClosedLoop loop;
        build_closed_loop(d, plant_with_delay(d, d.delay_steps + 1.5), loop);
        std::vector<double> build, rho;
        for (int i = 0; i < 15; ++i) {
            auto t = std::chrono::steady_clock::now();
            build_closed_loop(d, plant_with_delay(d, d.delay_steps + 1.5), loop);
            build.push_back(ms_since(t));
            t = std::chrono::steady_clock::now();
            volatile double r = spectral_radius(loop.M);
            (void)r;
            rho.push_back(ms_since(t));
        }
        const auto t = std::chrono::steady_clock::now();
        const ModeMargins mm = mode_margins(d, PlantFamily{});
        std::printf("%-10s  %6d  %8.2f  %8.2f               %8.0f (%d radii)\n", mode_name(mode),
                    static_cast<int>(loop.M.rows()), median(build), median(rho), ms_since(t), mm.spectral_radii);
    }
    return 0;
}

void print_edge(const char *what, const Design &d, const TruePlant &inside, double in, const TruePlant &outside,
                double out) {
    std::printf("  %-16s inside %9.4f rho %.6f   outside %9.4f rho %.6f\n", what, in,
                closed_loop_spectral_radius(d, inside), out, closed_loop_spectral_radius(d, outside));
}

int run_edges() {
    const Design paper = paper_design();
    const Margins m = margins_all_modes(paper, PlantFamily{});
    for (const ModeMargins &mm : m.modes) {
        if (mm.delay_samples.empty) continue;
        Design d = paper;
        d.mode = mm.mode;
        const double h = d.delay_steps;
        std::printf("%s\n", mode_name(mm.mode));
        const StableRange &w = mm.delay_samples, &f = mm.delay_fraction, &ms = mm.plant_mass_kg, &g = mm.input_gain;
        if (!w.lo_at_limit) print_edge("delay whole lo", d, plant_with_delay(d, h + w.lo), w.lo, plant_with_delay(d, h + w.lo - 1), w.lo - 1);
        if (!w.hi_at_limit) print_edge("delay whole hi", d, plant_with_delay(d, h + w.hi), w.hi, plant_with_delay(d, h + w.hi + 1), w.hi + 1);
        if (!f.lo_at_limit) print_edge("delay fraction lo", d, plant_with_delay(d, h + f.lo + 0.01), f.lo + 0.01, plant_with_delay(d, h + f.lo - 0.02), f.lo - 0.02);
        if (!f.hi_at_limit) print_edge("delay fraction hi", d, plant_with_delay(d, h + f.hi - 0.01), f.hi - 0.01, plant_with_delay(d, h + f.hi + 0.02), f.hi + 0.02);
        if (!ms.lo_at_limit) print_edge("mass lo", d, plant_with_mass(d, PlantFamily{}, ms.lo + 0.05), ms.lo + 0.05, plant_with_mass(d, PlantFamily{}, ms.lo - 0.1), ms.lo - 0.1);
        if (!ms.hi_at_limit) print_edge("mass hi", d, plant_with_mass(d, PlantFamily{}, ms.hi - 0.05), ms.hi - 0.05, plant_with_mass(d, PlantFamily{}, ms.hi + 0.1), ms.hi + 0.1);
        if (!g.lo_at_limit) print_edge("gain lo", d, plant_with_gain(d, g.lo + 0.005), g.lo + 0.005, plant_with_gain(d, g.lo - 0.01), g.lo - 0.01);
        if (!g.hi_at_limit) print_edge("gain hi", d, plant_with_gain(d, g.hi - 0.005), g.hi - 0.005, plant_with_gain(d, g.hi + 0.01), g.hi + 0.01);
    }
    return 0;
}

void print_tracking(const char *name, const Tracking &plain, const Tracking &ff) {
    std::printf("%-22s plain %.4f %.4f %.4f   feedforward %.4f %.4f %.4f%s\n", name, plain.rms_deg[0], plain.rms_deg[1],
                plain.rms_deg[2], ff.rms_deg[0], ff.rms_deg[1], ff.rms_deg[2],
                plain.diverged || ff.diverged ? " (diverged)" : "");
}

int run_robust(const char *csv_path) {
    const Design paper = paper_design();
    Design corrected = paper;
    corrected.mode = Mode::Corrected;
    SearchSettings settings;
    settings.on_progress = [](const SearchProgress &p) { std::fprintf(stderr, "%s\n", progress_line(p).c_str()); };
    const SearchResult r = robust_search(paper, paper, corrected, PlantFamily{}, Requirements{}, settings);
    std::FILE *csv = std::fopen(csv_path, "w");
    if (csv == nullptr || std::fputs(visited_csv(r).c_str(), csv) < 0 || std::fclose(csv) != 0) {
        std::fprintf(stderr, "cannot write %s\n", csv_path);
        return 1;
    }
    std::printf("search: %zu designs visited, %d spectral radii, %.1f s\n", r.visited.size(), r.spectral_radii, r.seconds);
    print_tracking("paper (proposed)", r.reference_plain, r.reference_feedforward);
    print_tracking("corrected (paper K)", r.comparison_plain, r.comparison_feedforward);
    const Candidate &b = r.best;
    std::printf("best (%s, %s): score %.3f, delay margin %.2f, worst rho %.6f%s%s\n", b.stage.c_str(),
                r.found ? "meets every target" : "INFEASIBLE", b.score, b.delay_margin, b.worst_rho,
                b.failed_check.empty() ? "" : ", fails at ", b.failed_check.c_str());
    print_tracking("best", b.plain, b.feedforward);
    const DesignChoice &c = b.choice;
    std::fputs(choice_text(c, "  ").c_str(), stdout);
    Design best;
    design_from_choice(paper, c, best);
    std::printf("  K =\n");
    for (int i = 0; i < 3; ++i) {
        std::printf("   ");
        for (int j = 0; j < 6; ++j) std::printf(" %.10g", best.K(i, j));
        std::printf("\n");
    }
    std::printf("  L =\n");
    for (int i = 0; i < 3; ++i) {
        std::printf("   ");
        for (int j = 0; j < 6; ++j) std::printf(" %.10g", best.L(i, j));
        std::printf("\n");
    }
    const auto t0 = std::chrono::steady_clock::now();
    const Margins m = margins_all_modes(best, PlantFamily{});
    print_margins(m);
    std::printf("margin report of the best design: %.0f ms\n", ms_since(t0));
    return 0;
}

}  // namespace

int main(int argc, char **argv) {
    const std::string what = argc > 1 ? argv[1] : "margins";
    if (what == "margins") return run_margins();
    if (what == "timing") return run_timing();
    if (what == "robust" && argc > 2) return run_robust(argv[2]);
    if (what == "edges") return run_edges();
    std::fprintf(stderr, "usage: dpc_design_bench margins|timing|edges|robust CSV\n");
    return 2;
}
