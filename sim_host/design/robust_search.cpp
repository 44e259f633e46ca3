#include "robust_search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

#include "closed_loop.hpp"
#include "dpc/config_check.hpp"
#include "observer_design.hpp"
#include "parallel.hpp"

namespace dpc::design {

namespace {

/// The continuous coordinates, each mapped from [0, 1] onto a log range.
constexpr int kContinuous = 8;  // 3 K scales, 3 observer eigenvalues, filter, omega0
constexpr int kMaxSearchOrder = 2;

struct Box {
    double lo, hi;  // of the log coordinate
};
const Box kBox[kContinuous] = {
    {std::log(0.1), std::log(4.0)}, {std::log(0.1), std::log(4.0)}, {std::log(0.1), std::log(4.0)},  // K row scale
    {std::log(2e-4), std::log(0.1)}, {std::log(2e-4), std::log(0.1)}, {std::log(2e-4), std::log(0.1)},  // 1 - mu
    {std::log(1e-3), 0.0},                                                                            // 1 - p
    {std::log(0.03), std::log(3.0)},                                                                  // omega0
};

struct Point {
    std::array<double, kContinuous> u{};  // in [0, 1]
    int order = 2;
};

double from_unit(int i, double u) { return std::exp(kBox[i].lo + u * (kBox[i].hi - kBox[i].lo)); }
double to_unit(int i, double value) {
    return std::clamp((std::log(value) - kBox[i].lo) / (kBox[i].hi - kBox[i].lo), 0.0, 1.0);
}

DesignChoice choice_at(const Point &p) {
    DesignChoice c;
    for (int i = 0; i < 3; ++i) {
        c.k_scale[static_cast<size_t>(i)] = from_unit(i, p.u[static_cast<size_t>(i)]);
        c.observer_eigenvalue[static_cast<size_t>(i)] = 1 - from_unit(3 + i, p.u[static_cast<size_t>(3 + i)]);
    }
    c.filter_pole = 1 - from_unit(6, p.u[6]);
    c.omega0_rad_s = from_unit(7, p.u[7]);
    c.predictor_order = p.order;
    return c;
}

Point point_of(const DesignChoice &c) {
    Point p;
    for (int i = 0; i < 3; ++i) {
        p.u[static_cast<size_t>(i)] = to_unit(i, c.k_scale[static_cast<size_t>(i)]);
        p.u[static_cast<size_t>(3 + i)] = to_unit(3 + i, 1 - c.observer_eigenvalue[static_cast<size_t>(i)]);
    }
    p.u[6] = to_unit(6, 1 - c.filter_pole);
    p.u[7] = to_unit(7, c.omega0_rad_s);
    p.order = c.predictor_order;
    return p;
}

/// One stability check point: a plant with one property off nominal.
using Check = OffNominal;

class Evaluator {
public:
    Evaluator(const Design &base, const Tracking &reference, const Tracking &comparison_plain,
              const Tracking &comparison_ff, const PlantFamily &family, const Requirements &required,
              const SearchSettings &settings)
        : base_(base), reference_(reference), comparison_plain_(comparison_plain), comparison_ff_(comparison_ff),
          family_(family), required_(required), settings_(settings) {}

    /// Tracking, score and the comparison test.
    bool simulate(Candidate &c, Design &d) const {
        if (!design_from_choice(base_, c.choice, d).empty()) {
            c.score = std::numeric_limits<double>::infinity();
            c.failed_check = "invalid design";
            return false;
        }
        c.plain = paper_scenario_tracking(d, false);
        c.feedforward = paper_scenario_tracking(d, true);
        c.score = 0;
        c.beats_comparison = !c.plain.diverged && !c.feedforward.diverged;
        for (size_t a = 0; a < 3; ++a) {
            c.score = std::max(c.score, c.plain.rms_deg[a] / reference_.rms_deg[a]);
            c.beats_comparison = c.beats_comparison && c.plain.rms_deg[a] < comparison_plain_.rms_deg[a] &&
                                 (!required_.feedforward_too || c.feedforward.rms_deg[a] < comparison_ff_.rms_deg[a]);
        }
        if (c.plain.diverged) c.score = std::numeric_limits<double>::infinity();
        return true;
    }

    /// rho < 1 at every required check point; stops at the first failure when `fail_fast`.
    void check_margins(Candidate &c, const Design &d, bool fail_fast) {
        c.checked = true;
        c.meets_margins = true;
        for (const Check &k : required_checks()) {
            const double rho = radius(d, k);
            c.worst_rho = std::max(c.worst_rho, rho);
            if (!(rho < 1)) {
                if (c.meets_margins) c.failed_check = k.name();
                c.meets_margins = false;
                if (fail_fast) return;
            }
        }
    }

    /// The largest d on the check grid, up to the scan limit, with every delay in [-d, d] stable.
    void scan_delay_margin(Candidate &c, const Design &d, double from) {
        const double step = settings_.check_delay_step;
        double margin = from;
        for (double t = from + step; t <= settings_.margin_scan_limit + 1e-9; t += step) {
            const double lo = radius(d, {Check::Delay, -t}), hi = radius(d, {Check::Delay, t});
            if (!(lo < 1) || !(hi < 1)) break;
            margin = t;
        }
        c.delay_margin = margin;
    }

    int spectral_radii() const { return radii_; }

    double radius(const Design &d, const Check &k) {
        ++radii_;
        return closed_loop_spectral_radius(d, k.plant(d, family_));
    }

private:
    /// In the order checks usually fail, so that fail-fast stops early.
    std::vector<Check> required_checks() const {
        const Requirements &r = required_;
        std::vector<Check> checks = {{Check::Gain, 1.0},  // nominal
                                     {Check::Gain, r.gain_hi},     {Check::Delay, r.delay_hi},
                                     {Check::Delay, r.delay_lo},   {Check::Mass, r.mass_hi_kg},
                                     {Check::Gain, r.gain_lo},     {Check::Mass, r.mass_lo_kg}};
        for (double t = settings_.check_delay_step; t < std::max(r.delay_hi, -r.delay_lo) - 1e-9;
             t += settings_.check_delay_step) {
            if (t <= r.delay_hi) checks.push_back({Check::Delay, t});
            if (-t >= r.delay_lo) checks.push_back({Check::Delay, -t});
        }
        checks.push_back({Check::Mass, 0.5 * (r.mass_lo_kg + r.mass_hi_kg)});
        checks.push_back({Check::Gain, std::sqrt(r.gain_lo)});
        checks.push_back({Check::Gain, std::sqrt(r.gain_hi)});
        return checks;
    }

    const Design &base_;
    const Tracking &reference_, &comparison_plain_, &comparison_ff_;
    const PlantFamily &family_;
    const Requirements &required_;
    const SearchSettings &settings_;
    std::atomic_int radii_{0};
};

/// The score of a candidate that tracks well enough but is unstable somewhere, inflated
/// by how unstable: e^(weight (rho - 1)).
double penalized_score(const Candidate &c, double weight) {
    return c.score * std::exp(weight * std::max(0.0, c.worst_rho - 1));
}

/// Feasible candidates first, by score; then those that track well enough with every check
/// run, by penalized score; then the other checked ones, by how far from stable they are;
/// then the rest, by score. The starts are ranked with a mild penalty (weight 100: a factor
/// 2.7 at rho = 1.01), so that designs that track well but miss a margin start a search;
/// the compass search uses a strong one (weight 1000), so that it restores stability first.
bool better(const Candidate &a, const Candidate &b, double weight) {
    const bool fa = a.meets_margins && a.beats_comparison, fb = b.meets_margins && b.beats_comparison;
    if (fa != fb) return fa;
    if (fa) return a.score < b.score;
    const bool ta = a.checked && a.beats_comparison, tb = b.checked && b.beats_comparison;
    if (ta != tb) return ta;
    if (ta) return penalized_score(a, weight) < penalized_score(b, weight);
    if (a.checked != b.checked) return a.checked;
    if (a.checked) return a.worst_rho < b.worst_rho;
    return a.score < b.score;
}

void compass_search(Evaluator &eval, const SearchSettings &settings, double required_delay, Point at, int budget,
                    Candidate &incumbent, std::vector<Candidate> &visited) {
    auto in_compass = [](const Candidate &a, const Candidate &b) { return better(a, b, 1000); };
    double step = settings.compass_initial_step;
    int evaluations = 0;
    while (step >= settings.compass_min_step && evaluations < budget) {
        std::vector<Point> polls;
        for (int i = 0; i < kContinuous; ++i)
            for (double sign : {-1.0, 1.0}) {
                Point p = at;
                p.u[static_cast<size_t>(i)] = std::clamp(p.u[static_cast<size_t>(i)] + sign * step, 0.0, 1.0);
                if (p.u[static_cast<size_t>(i)] != at.u[static_cast<size_t>(i)]) polls.push_back(p);
            }
        for (int dr : {-1, 1}) {
            Point p = at;
            p.order += dr;
            if (p.order >= 0 && p.order <= kMaxSearchOrder) polls.push_back(p);
        }
        std::vector<Candidate> polled(polls.size());
        const bool incumbent_feasible = incumbent.meets_margins && incumbent.beats_comparison;
        parallel_for(static_cast<int>(polls.size()), settings.threads, [&](int i) {
            Candidate &c = polled[static_cast<size_t>(i)];
            c.choice = choice_at(polls[static_cast<size_t>(i)]);
            c.stage = "compass";
            Design d;
            if (!eval.simulate(c, d)) return;
            if (incumbent_feasible && (!c.beats_comparison || !(c.score < incumbent.score))) return;  // cannot win
            eval.check_margins(c, d, incumbent_feasible);
            if (c.meets_margins) c.delay_margin = required_delay;
        });
        evaluations += static_cast<int>(polls.size());
        const Candidate &best_poll = *std::min_element(polled.begin(), polled.end(), in_compass);
        visited.insert(visited.end(), polled.begin(), polled.end());
        if (in_compass(best_poll, incumbent)) {
            incumbent = best_poll;
            at = point_of(incumbent.choice);
        } else {
            step *= 0.5;
        }
    }
}

std::vector<Point> latin_hypercube(int n, unsigned seed) {
    std::mt19937 rng(seed);
    auto uniform = [&rng]() { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; };
    std::vector<Point> points(static_cast<size_t>(n));
    for (int dim = 0; dim <= kContinuous; ++dim) {
        std::vector<int> strata(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) strata[static_cast<size_t>(i)] = i;
        std::shuffle(strata.begin(), strata.end(), rng);
        for (int i = 0; i < n; ++i) {
            const int s = strata[static_cast<size_t>(i)];
            if (dim < kContinuous)
                points[static_cast<size_t>(i)].u[static_cast<size_t>(dim)] = (s + uniform()) / n;
            else
                points[static_cast<size_t>(i)].order = s % (kMaxSearchOrder + 1);
        }
    }
    return points;
}

}  // namespace

std::string design_from_choice(const Design &base, const DesignChoice &choice, Design &out) {
    out = base;
    out.mode = Mode::Proposed;
    for (int i = 0; i < 3; ++i) out.K.row(i) *= choice.k_scale[static_cast<size_t>(i)];
    const VecU mu(choice.observer_eigenvalue[0], choice.observer_eigenvalue[1], choice.observer_eigenvalue[2]);
    const std::string observer = observer_gain_from_eigenvalues(base.B, mu, out.L);
    if (!observer.empty()) return observer;
    const std::string predictor =
        check_predictor(choice.predictor_order, choice.omega0_rad_s, base.sample_period_s, base.delay_steps);
    if (!predictor.empty()) return predictor;
    out.predictor_order = choice.predictor_order;
    out.omega0_rad_s = choice.omega0_rad_s;
    out.filter_pole = choice.filter_pole;
    const Status s = check_params<65535, 16>(out);
    return ok(s) ? "" : status_string(s);
}

SearchResult robust_search(const Design &base, const Design &reference, const Design &comparison,
                           const PlantFamily &family, const Requirements &required, const SearchSettings &settings) {
    const auto t0 = std::chrono::steady_clock::now();
    SearchResult result;
    result.reference_plain = paper_scenario_tracking(reference, false);
    result.reference_feedforward = paper_scenario_tracking(reference, true);
    result.comparison_plain = paper_scenario_tracking(comparison, false);
    result.comparison_feedforward = paper_scenario_tracking(comparison, true);
    Evaluator eval(base, result.reference_plain, result.comparison_plain, result.comparison_feedforward, family,
                   required, settings);
    const double required_delay = std::min(-required.delay_lo, required.delay_hi);

    // Stage 1: seeds and a Latin hypercube, each with its delay margin; the full checks for
    // those that track well enough and hold the required delays.
    std::vector<Candidate> stage1;
    {
        DesignChoice issue_note;  // the issue's quick study: paper K, observer gain at 3 %, p = 0.98
        const MatUU LB = reference.L * reference.B;
        for (int i = 0; i < 3; ++i) issue_note.observer_eigenvalue[static_cast<size_t>(i)] = 1 - 0.03 * LB(i, i);
        issue_note.filter_pole = 0.98;
        Candidate seed;
        seed.choice = issue_note;
        seed.stage = "seed";
        stage1.push_back(seed);
        for (const Point &p : latin_hypercube(settings.latin_hypercube_samples, settings.seed)) {
            Candidate c;
            c.choice = choice_at(p);
            c.stage = "lhs";
            stage1.push_back(c);
        }
    }
    parallel_for(static_cast<int>(stage1.size()), settings.threads, [&](int i) {
        Candidate &c = stage1[static_cast<size_t>(i)];
        Design d;
        if (!eval.simulate(c, d)) return;
        const double nominal = eval.radius(d, {Check::Gain, 1.0});
        if (!(nominal < 1)) {
            c.failed_check = "nominal";
            c.worst_rho = nominal;
            c.checked = true;
            return;
        }
        eval.scan_delay_margin(c, d, 0);
        if (c.beats_comparison && c.delay_margin >= required_delay) eval.check_margins(c, d, false);
    });
    result.visited = stage1;

    // Stage 2: compass searches from the best designs of stage 1 in distinct basins.
    std::vector<Candidate> ranked = stage1;
    auto for_start = [](const Candidate &a, const Candidate &b) { return better(a, b, 100); };
    std::sort(ranked.begin(), ranked.end(), for_start);
    std::vector<Point> starts;
    for (const Candidate &c : ranked) {
        if (static_cast<int>(starts.size()) == std::max(1, settings.compass_starts)) break;
        if (!c.beats_comparison || !c.checked) break;  // a start tracks well enough, checked in full
        const Point p = point_of(c.choice);
        bool distinct = true;
        for (const Point &q : starts) {
            double d2 = 0;
            for (int i = 0; i < kContinuous; ++i) d2 += std::pow(p.u[static_cast<size_t>(i)] - q.u[static_cast<size_t>(i)], 2);
            distinct = distinct && std::sqrt(d2) > settings.compass_start_separation;
        }
        if (distinct) starts.push_back(p);
    }
    if (starts.empty()) starts.push_back(point_of(ranked.front().choice));
    Candidate best = ranked.front();
    const int budget = settings.compass_max_evaluations / static_cast<int>(starts.size());
    for (const Point &start : starts) {
        Candidate incumbent;
        for (const Candidate &c : ranked)
            if (point_of(c.choice).u == start.u && point_of(c.choice).order == start.order) {
                incumbent = c;
                break;
            }
        compass_search(eval, settings, required_delay, start, budget, incumbent, result.visited);
        if (better(incumbent, best, 1000)) best = incumbent;
    }
    const Candidate &incumbent = best;
    result.best = incumbent;
    result.found = incumbent.meets_margins && incumbent.beats_comparison;
    result.spectral_radii = eval.spectral_radii();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

std::string visited_csv(const SearchResult &result) {
    std::ostringstream s;
    s << "stage,k_scale_roll,k_scale_pitch,k_scale_yaw,mu_roll,mu_pitch,mu_yaw,omega0_rad_s,order,filter_pole,"
         "rms_phi_deg,rms_theta_deg,rms_psi_deg,ff_rms_phi_deg,ff_rms_theta_deg,ff_rms_psi_deg,score,"
         "beats_comparison,checked,meets_margins,delay_margin_samples,worst_rho,failed_check\n";
    s.precision(10);
    for (const Candidate &c : result.visited) {
        const DesignChoice &d = c.choice;
        s << c.stage << ',' << d.k_scale[0] << ',' << d.k_scale[1] << ',' << d.k_scale[2] << ','
          << d.observer_eigenvalue[0] << ',' << d.observer_eigenvalue[1] << ',' << d.observer_eigenvalue[2] << ','
          << d.omega0_rad_s << ',' << d.predictor_order << ',' << d.filter_pole;
        for (double v : c.plain.rms_deg) s << ',' << v;
        for (double v : c.feedforward.rms_deg) s << ',' << v;
        s << ',' << c.score << ',' << c.beats_comparison << ',' << c.checked << ',' << c.meets_margins << ','
          << c.delay_margin << ',' << c.worst_rho << ',' << c.failed_check << '\n';
    }
    return s.str();
}

}  // namespace dpc::design
