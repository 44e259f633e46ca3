// The robust design search: the design choices that give the best tracking of the paper
// scenario while the loop meets required margins (requirements.hpp): stable, and damped if
// asked, over ranges of true delay, plant mass and input gain (each varied alone, the
// others nominal), and a multi-loop disk margin at the input if asked.
//
// Choices (the search's coordinates): per axis a factor on the angle gains and one on the
// rate gains of the base K (row i's columns 0..2 and 3..5), the eigenvalue mu_i of I - L B
// per axis (L rate-only, observer_design.hpp), omega0, the predictor order r, and the
// robustness filter pole p. The factors, 1 - mu, 1 - p and omega0 are searched in log
// coordinates.
//
// Score (minimized): the worst axis of the last-60 % RMS tracking error relative to the
// reference design's (the paper's) in the paper scenario, which has no feedforward.
// Feasible: better than the comparison design (`corrected` with the paper's gains) on every
// axis of that scenario (and with feedforward too if required; with feedforward no worse
// than without, if required; without its reference and disturbance errors cancelling, if
// required), and the margins at every required check point. The run with
// feedforward is always recorded.
//
// Method, and why: the constraints are spectral radii and a disk margin, non-smooth and
// costly (tens to hundreds of ms each), the score is a 10 000-step simulation, cheap by
// comparison, and the landscape has several basins (fast observer and weak filter, or slow
// observer and strong filter). So:
//   1. a space-filling Latin-hypercube sample of the whole box (plus seeds), each design
//      simulated and its delay margin scanned: a global map, which is also the trade-off
//      figure's data;
//   2. compass (pattern) searches from the best designs of stage 1 in distinct basins:
//      poll +-step along each coordinate, move to the best improvement (feasible first,
//      then by a score penalized by how far the design misses its margins, with
//      kCompassPenalty: a start that tracks well but misses a margin restores it first),
//      halve the step when none. The starts are ranked with the milder kStartPenalty.
//      Derivative-free and needing only a feasibility oracle, it suits non-smooth
//      constraints. The margins are checked only for a candidate whose score would improve
//      on the incumbent, fail-fast in the order the checks usually fail.
// Both stages run their candidates on `threads` threads. The final design's margins are
// then computed exactly (margins.hpp) by the caller.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "design_types.hpp"
#include "dpc/paper_config.hpp"
#include "margins.hpp"
#include "requirements.hpp"
#include "tracking.hpp"

namespace dpc::design {

struct DesignChoice {
    std::array<double, 3> angle_gain_scale{{1, 1, 1}};  ///< [-] factor on row i's angle gains of the base K
    std::array<double, 3> rate_gain_scale{{1, 1, 1}};   ///< [-] factor on row i's rate gains
    std::array<double, 3> observer_eigenvalue{{0.9, 0.9, 0.9}};  ///< mu_i of I - L B
    double omega0_rad_s = PaperSettings<double>::omega0_rad_s;  ///< [rad/s] by default the paper's
    int predictor_order = PaperSettings<double>::predictor_order;
    double filter_pole = 0;

    /// Both factors of each row equal: K's rows scaled.
    void scale_rows(const std::array<double, 3> &factors) { angle_gain_scale = rate_gain_scale = factors; }
};

/// How the penalty of a missed margin is weighed: e^(weight * miss), with the miss in
/// spectral-radius units (kDiskMissWeight converts a disk margin's shortfall into them).
constexpr double kStartPenalty = 100;    ///< a factor 2.7 at a miss of 0.01: ranks the compass starts mildly
/// a factor 2.7 at a miss of 0.001: in the compass a design missing a margin restores it
/// before its tracking counts
constexpr double kCompassPenalty = 1000;
constexpr double kDiskMissWeight = 0.02;  ///< a disk margin 0.1 short weighs as rho 0.002 too large

struct SearchProgress {
    const char *stage = "";  ///< "seeds and Latin hypercube", "compass"
    int visited = 0, planned = 0;  ///< designs so far, and the stage's budget
    int feasible = 0;              ///< designs found meeting every requirement
    double best_score = std::numeric_limits<double>::infinity();  ///< of the best feasible design
    double seconds = 0;
};

struct SearchSettings {
    int latin_hypercube_samples = 120;
    int compass_max_evaluations = 200;  ///< shared among the starts
    int compass_starts = 2;             ///< the best first-stage designs (by feasibility, then a
                                        ///< score penalized by instability), this far apart:
    double compass_start_separation = 0.3;  ///< (Euclidean, in the unit box of the coordinates)
    double compass_initial_step = 0.2;  ///< fraction of each coordinate's range (order: +-1)
    double compass_min_step = 0.0125;
    double check_delay_step = 0.5;      ///< [samples] grid of the delay check within the requirement
    double margin_scan_limit = 3;       ///< [samples] the figure's delay margin is scanned up to this
    unsigned seed = 1;
    int threads = 2;
    std::vector<DesignChoice> seeds;    ///< extra starting designs, evaluated with the built-in seed
    std::function<void(const SearchProgress &)> on_progress;  ///< called every few designs (optional)
};

struct Candidate {
    DesignChoice choice;
    Tracking plain, feedforward;
    double score = 0;               ///< worst axis of plain RMS / the reference design's
    bool beats_comparison = false;  ///< better than the comparison design on every axis (see Requirements)
    bool checked = false;           ///< the stability checks were run
    bool meets_margins = false;     ///< every required margin met
    std::string failed_check;       ///< the first check found failing
    double worst_rho = 0;           ///< largest rho over the check points evaluated
    double disk_margin = std::numeric_limits<double>::quiet_NaN();  ///< when required and evaluated
    double miss = 0;                ///< how far it misses its margins, in spectral-radius units
    /// [samples] largest d on the check grid with [-d, d] stable: scanned up to the limit in
    /// the first stage; in the compass stage the requirement itself for a feasible design,
    /// NaN (not known) for the others.
    double delay_margin = std::numeric_limits<double>::quiet_NaN();
    std::string stage;              ///< "seed", "lhs" or "compass"
};

struct SearchResult {
    Candidate best;                 ///< the feasible design of least score (stage "none" if none)
    bool found = false;
    std::vector<Candidate> visited;
    Tracking reference_plain, reference_feedforward;    ///< the paper design (proposed)
    Tracking comparison_plain, comparison_feedforward;  ///< corrected with the paper's gains
    int spectral_radii = 0;
    int disk_margins = 0;
    double seconds = 0;
};

/// The design a choice makes from `base` (its K's angle and rate gains scaled per row, L
/// placed, predictor, filter; mode proposed). Empty string on success, else why the choice
/// is not a valid design.
std::string design_from_choice(const Design &base, const DesignChoice &choice, Design &out);

/// Runs the search. `base` supplies the model, h, T and the K whose gains are scaled;
/// `reference` (the paper design) and `comparison` (corrected mode) define the score and
/// the tracking requirement.
SearchResult robust_search(const Design &base, const Design &reference, const Design &comparison,
                           const PlantFamily &family, const Requirements &required, const SearchSettings &settings);

/// The visited designs as CSV (one header line), for the trade-off figure.
std::string visited_csv(const SearchResult &result);

/// The choice in full precision, two lines: "angle gain factors ... rate gain factors ...;
/// observer eigenvalues ...; omega0 ..., r ..., filter pole ...", each line after `indent`.
std::string choice_text(const DesignChoice &c, const std::string &indent);

/// A progress line for stderr: "robust search: compass 40/200 designs, 3 feasible, best 1.92x, 37 s".
std::string progress_line(const SearchProgress &p);

}  // namespace dpc::design
