// dpc_design DESIGN.json [--header FILE.h] [--study FILE.json] [--report FILE.json] [--plots DIR] [--robust]
// Makes the controller a design file asks for, prints its gains, poles, exact margins and
// flying qualities in every mode and tracking, and writes the C header, the study file,
// the margins JSON and the figures of its flying qualities.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "config_header.hpp"
#include "design_build.hpp"
#include "design_file.hpp"
#include "design_report.hpp"
#include "flying_qualities.hpp"
#include "qualities_report.hpp"
#include "margins.hpp"
#include "robust_search.hpp"
#include "sim/study_controller.hpp"
#include "study_file.hpp"

using namespace dpc;
using namespace dpc::design;

namespace {

/// Exit statuses, one per kind of failure.
enum Exit {
    kOk = 0,
    kUsage = 2,          ///< the command line is wrong
    kBadDesignFile = 3,  ///< the design file cannot be read, or a key, type or value in it is wrong
    kBadDesign = 4,      ///< the design cannot be made, or dpc_init would reject it
    kCannotWrite = 5,    ///< an output file cannot be written
    kNoRobustDesign = 6  ///< --robust found no design meeting the required margins
};

const char *const kUsageText =
    "usage: dpc_design DESIGN.json [--header FILE.h] [--study FILE.json] [--report FILE.json] [--plots DIR]\n"
    "                  [--robust [--visited FILE.csv]]\n"
    "  Makes the controller of a design file (a study file with a \"design\" section), prints its gains,\n"
    "  poles, exact margins and flying qualities (margins at the plant input, damping, step responses)\n"
    "  in every mode and tracking; --header writes a C99 header with a static const dpc_config_t,\n"
    "  --study a study file for dpc_sim --config, --report the margins as JSON, --plots the figures of\n"
    "  the design's mode (Bode, Nyquist, sigma, step responses) into DIR; --robust first searches the\n"
    "  design choices for the best tracking within design.required_margins (--visited: every design it\n"
    "  visited, as CSV).\n"
    "  Exit status: 0 done; 2 command line; 3 design file unreadable or wrong (the message names the\n"
    "  key); 4 design cannot be made or is rejected by dpc_init; 5 output not writable; 6 --robust\n"
    "  found no design meeting the required margins.\n";

struct Options {
    std::string design, header, study, report, plots, visited;
    bool robust = false;
    bool help = false;
};

std::string parse(const std::vector<std::string> &args, Options &o) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string &a = args[i];
        if (a == "--help" || a == "-h") {
            o.help = true;
        } else if (a == "--robust") {
            o.robust = true;
        } else if (a == "--header" || a == "--study" || a == "--report" || a == "--plots" || a == "--visited") {
            if (i + 1 >= args.size()) return a + (a == "--plots" ? ": expected a folder after it" : ": expected a file name after it");
            std::string &target = a == "--header"   ? o.header
                                  : a == "--study"  ? o.study
                                  : a == "--report" ? o.report
                                  : a == "--plots"  ? o.plots
                                                    : o.visited;
            if (!target.empty()) return a + ": given twice";
            target = args[++i];
        } else if (!a.empty() && a[0] == '-') {
            return a + ": unknown option";
        } else {
            if (!o.design.empty()) return a + ": a second design file (give one)";
            o.design = a;
        }
    }
    if (o.design.empty() && !o.help) return "expected a design file (dpc_design --help)";
    if (!o.visited.empty() && !o.robust) return "--visited: only with --robust (it writes the search's designs)";
    return "";
}

bool write_file(const std::string &path, const std::string &text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    return static_cast<bool>(out);
}

std::string tracking_text(const char *name, const Tracking &plain, const Tracking &ff) {
    char s[200];
    std::snprintf(s, sizeof s, "  %-22s %.4f / %.4f / %.4f   with feedforward %.4f / %.4f / %.4f%s\n", name,
                  plain.rms_deg[0], plain.rms_deg[1], plain.rms_deg[2], ff.rms_deg[0], ff.rms_deg[1], ff.rms_deg[2],
                  plain.diverged || ff.diverged ? " (diverged)" : "");
    return s;
}

/// Runs the search from the built design and writes its best choice into the study.
/// "" when a design meeting every requirement was found.
std::string robust_design(DesignFile &f, const BuiltDesign &built, std::string &summary, std::string &visited) {
    Design base = built.design;
    base.mode = Mode::Proposed;
    Design comparison = base;
    comparison.mode = Mode::Corrected;
    const PlantFamily family{f.study.study.model, f.study.study.discretization};
    SearchSettings settings = f.search;
    settings.on_progress = [](const SearchProgress &p) { std::fprintf(stderr, "%s\n", progress_line(p).c_str()); };
    const SearchResult r = robust_search(base, base, comparison, family, f.required, settings);
    visited = visited_csv(r);
    const Requirements &q = f.required;
    char damping[64] = "", disk[64] = "";
    if (q.slowest_spectral_radius < 1) std::snprintf(damping, sizeof damping, ", slowest rho <= %g", q.slowest_spectral_radius);
    if (q.disk_margin > 0) std::snprintf(disk, sizeof disk, ", disk margin >= %g", q.disk_margin);
    char line[600];
    std::snprintf(line, sizeof line,
                  "Robust search (design.required_margins: delay h%+g .. h%+g, mass %g .. %g kg, input gain %g .. %g%s%s%s%s%s)\n"
                  "  %zu designs visited, %d spectral radii, %d disk margins, %.1f s; last-60 %% RMS of the paper scenario "
                  "phi / theta / psi [deg]:\n",
                  q.delay_lo, q.delay_hi, q.mass_lo_kg, q.mass_hi_kg, q.gain_lo, q.gain_hi,
                  damping, disk,
                  q.feedforward_too ? ", feedforward too" : "", q.feedforward_not_worse ? ", feedforward not worse" : "",
                  q.no_cancellation ? ", no cancellation" : "",
                  r.visited.size(), r.spectral_radii, r.disk_margins, r.seconds);
    summary = line;
    summary += tracking_text("the file's design", r.reference_plain, r.reference_feedforward);
    summary += tracking_text("corrected, its gains", r.comparison_plain, r.comparison_feedforward);
    summary += tracking_text(r.found ? "best (meets all)" : "best (INFEASIBLE)", r.best.plain, r.best.feedforward);
    const DesignChoice &c = r.best.choice;
    summary += "  choice:\n" + choice_text(c, "    ") + "\n";
    if (!r.found)
        return f.path + ": design.required_margins: no design found that meets them and beats corrected on every axis" +
               (r.best.failed_check.empty() ? "" : " (the best fails at " + r.best.failed_check + ")");
    Design best;
    const std::string why = design_from_choice(base, c, best);
    if (!why.empty()) return f.path + ": robust search: " + why;
    sim::ControllerSettings<double> &s = f.study.study.controller;
    s.mode = Mode::Proposed;
    s.K = best.K;
    s.L = best.L;
    s.predictor_order = best.predictor_order;
    s.omega0_rad_s = best.omega0_rad_s;
    s.filter_pole = best.filter_pole;
    return "";
}

int run(const Options &o) {
    DesignFile f;
    std::string error = read_design_file(o.design, f);
    if (!error.empty()) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return kBadDesignFile;
    }
    BuiltDesign built;
    error = build_design(f, built);
    if (!error.empty()) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return kBadDesign;
    }
    if (o.robust) {
        std::string summary, visited;
        error = robust_design(f, built, summary, visited);
        std::fputs(summary.c_str(), stdout);
        if (!o.visited.empty() && !write_file(o.visited, visited)) {
            std::fprintf(stderr, "%s: cannot write the file\n", o.visited.c_str());
            return kCannotWrite;
        }
        if (!error.empty()) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return kNoRobustDesign;
        }
        built.from_robust_search = true;
        error = study_design(f, built.design);
        if (!error.empty()) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return kBadDesign;
        }
    }
    const PlantFamily family{f.study.study.model, f.study.study.discretization};
    const Margins margins = margins_all_modes(built.design, family);
    if (!margins.error.empty()) {
        std::fprintf(stderr, "%s: margins: %s\n", o.design.c_str(), margins.error.c_str());
        return kBadDesign;
    }
    const std::vector<FlyingQualities> qualities = flying_qualities_all_modes(built.design, family, f.required);
    std::fputs(text_report(f, built, margins, qualities, study_tracking(f)).c_str(), stdout);
    dpc_config_t cfg;
    sim::study_controller_config(f.study.study, cfg);  // accepted by build_design already
    const struct {
        const std::string &path;
        std::string text;
    } outputs[] = {{o.header, o.header.empty() ? "" : config_header(cfg, o.design, "")},
                   {o.study, o.study.empty() ? "" : sim::study_to_json(f.study)},
                   {o.report, o.report.empty() ? "" : margins_json(margins, qualities)}};
    for (const auto &out : outputs) {
        if (out.path.empty()) continue;
        if (!write_file(out.path, out.text)) {
            std::fprintf(stderr, "%s: cannot write the file\n", out.path.c_str());
            return kCannotWrite;
        }
    }
    if (!o.plots.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(o.plots, ec);
        const FlyingQualities &own = qualities[static_cast<size_t>(built.design.mode)];
        error = write_quality_plots(o.plots, own, margins_json(margins, qualities), f.path);
        if (!error.empty()) {
            std::fprintf(stderr, "%s: %s\n", o.plots.c_str(), error.c_str());
            return kCannotWrite;
        }
    }
    return kOk;
}

}  // namespace

int main(int argc, char **argv) {
    Options o;
    const std::string error = parse(std::vector<std::string>(argv + 1, argv + argc), o);
    if (!error.empty()) {
        std::fprintf(stderr, "dpc_design: %s\n", error.c_str());
        return kUsage;
    }
    if (o.help) {
        std::fputs(kUsageText, stdout);
        return kOk;
    }
    return run(o);
}
