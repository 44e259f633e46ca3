#include "robust_search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>

#include "closed_loop.hpp"
#include "design_limits.hpp"
#include "dpc/config_check.hpp"
#include "input_margins.hpp"
#include "observer_design.hpp"
#include "parallel.hpp"

namespace dpc::design {

namespace {

/// The continuous coordinates, each mapped from [0, 1] onto a log range.
constexpr int kContinuous = 11;  // 3 angle and 3 rate gain factors, 3 observer eigenvalues, filter, omega0
constexpr int kMaxSearchOrder = 4;  // the default libdpc build's DPC_MAX_ORDER: every design found fits it
constexpr int kAngle = 0, kRate = 3, kObserver = 6, kFilter = 9, kOmega = 10;  // first coordinate of each

struct Box {
    double lo, hi;  // of the log coordinate
};

struct Point {
    std::array<double, kContinuous> u{};  // in [0, 1]
    int order = 2;
};

/// The search box and the map between its unit cube and design choices. A damping
/// requirement rho <= rho_max bounds the observer, filter and predictor poles themselves
/// (each is a pole of the nominal closed loop, which separates), so the box starts there.
class Coordinates {
public:
    Coordinates(const Requirements &required, double sample_period_s) {
        const double slowest = std::min(1.0, required.slowest_spectral_radius);
        gain_ = {std::log(0.05), std::log(20.0)};
        observer_ = {std::log(std::max(2e-4, 1 - slowest)), std::log(0.1)};  // 1 - mu
        filter_ = {std::log(std::max(1e-3, 1 - slowest)), 0.0};           // 1 - p
        omega_ = {std::log(std::max(0.03, (1 - slowest) / sample_period_s)), std::log(3.0)};  // omega0 [rad/s]
    }

    DesignChoice choice_at(const Point &p) const {
        DesignChoice c;
        for (size_t i = 0; i < 3; ++i) {
            c.angle_gain_scale[i] = from_unit(kAngle + static_cast<int>(i), p.u[kAngle + i]);
            c.rate_gain_scale[i] = from_unit(kRate + static_cast<int>(i), p.u[kRate + i]);
            c.observer_eigenvalue[i] = 1 - from_unit(kObserver + static_cast<int>(i), p.u[kObserver + i]);
        }
        c.filter_pole = 1 - from_unit(kFilter, p.u[kFilter]);
        c.omega0_rad_s = from_unit(kOmega, p.u[kOmega]);
        c.predictor_order = p.order;
        return c;
    }

    Point point_of(const DesignChoice &c) const {
        Point p;
        for (size_t i = 0; i < 3; ++i) {
            p.u[kAngle + i] = to_unit(kAngle + static_cast<int>(i), c.angle_gain_scale[i]);
            p.u[kRate + i] = to_unit(kRate + static_cast<int>(i), c.rate_gain_scale[i]);
            p.u[kObserver + i] = to_unit(kObserver + static_cast<int>(i), 1 - c.observer_eigenvalue[i]);
        }
        p.u[kFilter] = to_unit(kFilter, 1 - c.filter_pole);
        p.u[kOmega] = to_unit(kOmega, c.omega0_rad_s);
        p.order = c.predictor_order;
        return p;
    }

private:
    const Box &box(int i) const {
        if (i < kObserver) return gain_;
        if (i < kFilter) return observer_;
        return i == kFilter ? filter_ : omega_;
    }
    double from_unit(int i, double u) const { return std::exp(box(i).lo + u * (box(i).hi - box(i).lo)); }
    double to_unit(int i, double value) const {
        return std::clamp((std::log(value) - box(i).lo) / (box(i).hi - box(i).lo), 0.0, 1.0);
    }

    Box gain_{}, observer_{}, filter_{}, omega_{};
};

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
        bool cancels = false;
        if (required_.no_cancellation) {
            const TrackingSplit split = paper_scenario_split(d);
            c.plain = split.both;
            c.feedforward = split.both_feedforward;
            for (size_t a = 0; a < 3; ++a)
                cancels = cancels || split.diverged ||
                          c.plain.rms_deg[a] < (1 - 1e-9) * std::max(split.reference_alone.rms_deg[a],
                                                                     split.disturbance_alone.rms_deg[a]);
        } else {
            c.plain = paper_scenario_tracking(d, false);
            c.feedforward = paper_scenario_tracking(d, true);
        }
        c.score = 0;
        c.beats_comparison = !c.plain.diverged && !c.feedforward.diverged && !cancels;
        for (size_t a = 0; a < 3; ++a) {
            c.score = std::max(c.score, c.plain.rms_deg[a] / reference_.rms_deg[a]);
            c.beats_comparison = c.beats_comparison && c.plain.rms_deg[a] < comparison_plain_.rms_deg[a] &&
                                 (!required_.feedforward_too || c.feedforward.rms_deg[a] < comparison_ff_.rms_deg[a]) &&
                                 (!required_.feedforward_not_worse || c.feedforward.rms_deg[a] <= c.plain.rms_deg[a]);
        }
        if (c.plain.diverged) c.score = std::numeric_limits<double>::infinity();
        return true;
    }

    /// Every required margin; stops at the first failure when `fail_fast`.
    void check_margins(Candidate &c, const Design &d, bool fail_fast) {
        c.checked = true;
        c.meets_margins = true;
        const std::vector<Check> checks = required_checks();
        for (size_t i = 0; i < checks.size(); ++i) {
            const double rho = radius(d, checks[i]);
            c.worst_rho = std::max(c.worst_rho, rho);
            if (!(rho < 1) || rho > required_.slowest_spectral_radius) fail(c, checks[i].name());
            if (!c.meets_margins && fail_fast) break;
            if (i == 0 && required_.disk_margin > 0 && rho < 1) {  // the disk margin needs the nominal loop stable
                c.disk_margin = disk_margin(d);
                if (!(c.disk_margin >= required_.disk_margin)) fail(c, "disk margin");
                if (!c.meets_margins && fail_fast) break;
            }
        }
        c.miss = std::max(0.0, c.worst_rho - std::min(1.0, required_.slowest_spectral_radius)) +
                 kDiskMissWeight * disk_shortfall(c);
    }

    double disk_shortfall(const Candidate &c) const {
        return required_.disk_margin > 0 && c.checked ? std::max(0.0, required_.disk_margin - (std::isnan(c.disk_margin) ? 0 : c.disk_margin))
                                                      : 0.0;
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
    int disk_margins() const { return disks_; }

    double radius(const Design &d, const Check &k) {
        ++radii_;
        return closed_loop_spectral_radius(d, k.plant(d, family_));
    }

private:
    static void fail(Candidate &c, const std::string &what) {
        if (c.meets_margins) c.failed_check = what;
        c.meets_margins = false;
    }

    double disk_margin(const Design &d) {
        ++disks_;
        InputLoopResponse response;
        if (!response.build(d, nominal_plant(d)).empty()) return 0;
        return input_disk_margin(response, grid_response(response, d.delay_steps, 1)).alpha;
    }

    /// Nominal first, then in the order checks usually fail, so that fail-fast stops early.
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
    std::atomic_int radii_{0}, disks_{0};
};

/// The score of a candidate that tracks well enough but misses a margin, inflated by how
/// far it misses: e^(weight miss).
double penalized_score(const Candidate &c, double weight) { return c.score * std::exp(weight * c.miss); }

/// Feasible candidates first, by score; then those that track well enough with every check
/// run, by penalized score; then the other checked ones, by how far from stable (and from
/// the disk margin) they are; then the rest, by score.
bool better(const Candidate &a, const Candidate &b, double weight, double disk_weight_a, double disk_weight_b) {
    const bool fa = a.meets_margins && a.beats_comparison, fb = b.meets_margins && b.beats_comparison;
    if (fa != fb) return fa;
    if (fa) return a.score < b.score;
    const bool ta = a.checked && a.beats_comparison, tb = b.checked && b.beats_comparison;
    if (ta != tb) return ta;
    if (ta) return penalized_score(a, weight) < penalized_score(b, weight);
    if (a.checked != b.checked) return a.checked;
    if (a.checked) return a.worst_rho + disk_weight_a < b.worst_rho + disk_weight_b;
    return a.score < b.score;
}

/// Reports progress every few designs, from any thread.
class Progress {
public:
    Progress(const SearchSettings &s, std::chrono::steady_clock::time_point start) : settings_(s), start_(start) {}

    void stage(const char *name, int planned) {
        const std::lock_guard<std::mutex> lock(mutex_);
        p_.stage = name;
        p_.visited = 0;
        p_.planned = planned;
    }

    void visited(const Candidate &c) {
        if (!settings_.on_progress) return;
        const std::lock_guard<std::mutex> lock(mutex_);
        ++p_.visited;
        if (c.meets_margins && c.beats_comparison) {
            ++p_.feasible;
            p_.best_score = std::min(p_.best_score, c.score);
        }
        const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        if (p_.visited % 10 == 0 || p_.visited == p_.planned || now - last_ >= 10) {
            last_ = now;
            p_.seconds = now;
            settings_.on_progress(p_);
        }
    }

private:
    const SearchSettings &settings_;
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    SearchProgress p_;
    double last_ = 0;
};

struct CompassRun {
    const Coordinates &coordinates;
    Evaluator &eval;
    const SearchSettings &settings;
    Progress &progress;
    double required_delay;
    std::vector<Candidate> &visited;

    bool in_compass(const Candidate &a, const Candidate &b) const {
        return better(a, b, kCompassPenalty, kDiskMissWeight * eval.disk_shortfall(a), kDiskMissWeight * eval.disk_shortfall(b));
    }

    std::vector<Point> polls_around(const Point &at, double step) const {
        std::vector<Point> polls;
        for (size_t i = 0; i < kContinuous; ++i)
            for (double sign : {-1.0, 1.0}) {
                Point p = at;
                p.u[i] = std::clamp(p.u[i] + sign * step, 0.0, 1.0);
                if (p.u[i] != at.u[i]) polls.push_back(p);
            }
        for (int dr : {-1, 1}) {
            Point p = at;
            p.order += dr;
            if (p.order >= 0 && p.order <= kMaxSearchOrder) polls.push_back(p);
        }
        return polls;
    }

    void run(Point at, int budget, Candidate &incumbent) {
        double step = settings.compass_initial_step;
        int evaluations = 0;
        while (step >= settings.compass_min_step && evaluations < budget) {
            std::vector<Point> polls = polls_around(at, step);
            if (static_cast<int>(polls.size()) > budget - evaluations) polls.resize(static_cast<size_t>(budget - evaluations));
            std::vector<Candidate> polled(polls.size());
            const bool incumbent_feasible = incumbent.meets_margins && incumbent.beats_comparison;
            parallel_for(static_cast<int>(polls.size()), settings.threads, [&](int i) {
                Candidate &c = polled[static_cast<size_t>(i)];
                c.choice = coordinates.choice_at(polls[static_cast<size_t>(i)]);
                c.stage = "compass";
                Design d;
                if (eval.simulate(c, d) && (!incumbent_feasible || (c.beats_comparison && c.score < incumbent.score))) {
                    eval.check_margins(c, d, incumbent_feasible);
                    if (c.meets_margins) c.delay_margin = required_delay;
                }
                progress.visited(c);
            });
            evaluations += static_cast<int>(polls.size());
            const Candidate &best_poll = *std::min_element(
                polled.begin(), polled.end(), [this](const Candidate &a, const Candidate &b) { return in_compass(a, b); });
            visited.insert(visited.end(), polled.begin(), polled.end());
            if (in_compass(best_poll, incumbent)) {
                incumbent = best_poll;
                at = coordinates.point_of(incumbent.choice);
            } else {
                step *= 0.5;
            }
        }
    }
};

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

/// The built-in seed (the reference design's K, observer poles at 3 % of its own bandwidth,
/// filter 0.98: a slow observer with a strong filter, stable for h-2 .. h+2), the settings'
/// seeds, then the Latin hypercube.
std::vector<Candidate> first_stage_designs(const Coordinates &coordinates, const Design &reference,
                                          const SearchSettings &settings) {
    std::vector<Candidate> designs;
    DesignChoice slow_observer;
    const MatUU LB = reference.L * reference.B;
    for (size_t i = 0; i < 3; ++i) slow_observer.observer_eigenvalue[i] = 1 - 0.03 * LB(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
    slow_observer.filter_pole = 0.98;
    std::vector<DesignChoice> seeds = {slow_observer};
    seeds.insert(seeds.end(), settings.seeds.begin(), settings.seeds.end());
    for (const DesignChoice &s : seeds) {
        Candidate c;
        c.choice = s;
        c.stage = "seed";
        designs.push_back(c);
    }
    for (const Point &p : latin_hypercube(settings.latin_hypercube_samples, settings.seed)) {
        Candidate c;
        c.choice = coordinates.choice_at(p);
        c.stage = "lhs";
        designs.push_back(c);
    }
    return designs;
}

/// The best first-stage designs, a start separation apart, that track well enough and were checked.
std::vector<Point> compass_starts(const Coordinates &coordinates, const std::vector<Candidate> &ranked,
                                  const SearchSettings &settings) {
    std::vector<Point> starts;
    for (const Candidate &c : ranked) {
        if (static_cast<int>(starts.size()) == std::max(1, settings.compass_starts)) break;
        if (!c.beats_comparison || !c.checked) break;
        const Point p = coordinates.point_of(c.choice);
        bool distinct = true;
        for (const Point &q : starts) {
            double d2 = 0;
            for (size_t i = 0; i < kContinuous; ++i) d2 += std::pow(p.u[i] - q.u[i], 2);
            distinct = distinct && std::sqrt(d2) > settings.compass_start_separation;
        }
        if (distinct) starts.push_back(p);
    }
    if (starts.empty()) starts.push_back(coordinates.point_of(ranked.front().choice));
    return starts;
}

}  // namespace

std::string design_from_choice(const Design &base, const DesignChoice &choice, Design &out) {
    out = base;
    out.mode = Mode::Proposed;
    for (Eigen::Index i = 0; i < 3; ++i) {
        out.K.row(i).head<3>() *= choice.angle_gain_scale[static_cast<size_t>(i)];
        out.K.row(i).tail<3>() *= choice.rate_gain_scale[static_cast<size_t>(i)];
    }
    const VecU mu(choice.observer_eigenvalue[0], choice.observer_eigenvalue[1], choice.observer_eigenvalue[2]);
    const std::string observer = observer_gain_from_eigenvalues(base.B, mu, out.L);
    if (!observer.empty()) return observer;
    const std::string predictor =
        check_predictor(choice.predictor_order, choice.omega0_rad_s, base.sample_period_s, base.delay_steps);
    if (!predictor.empty()) return predictor;
    out.predictor_order = choice.predictor_order;
    out.omega0_rad_s = choice.omega0_rad_s;
    out.filter_pole = choice.filter_pole;
    const Status s = check_params<kDesignMaxDelay, kDesignMaxOrder>(out);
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
    Progress progress(settings, t0);
    const Coordinates coordinates(required, base.sample_period_s);
    const double required_delay = std::min(-required.delay_lo, required.delay_hi);

    // Stage 1: seeds and a Latin hypercube, each with its delay margin; the full checks for
    // those that track well enough and hold the required delays.
    std::vector<Candidate> stage1 = first_stage_designs(coordinates, reference, settings);
    progress.stage("seeds and Latin hypercube", static_cast<int>(stage1.size()));
    parallel_for(static_cast<int>(stage1.size()), settings.threads, [&](int i) {
        Candidate &c = stage1[static_cast<size_t>(i)];
        Design d;
        if (eval.simulate(c, d)) {
            const double nominal = eval.radius(d, {Check::Gain, 1.0});
            if (!(nominal < 1)) {
                c.failed_check = "nominal";
                c.worst_rho = nominal;
                c.checked = true;
                c.miss = nominal - std::min(1.0, required.slowest_spectral_radius);
            } else {
                eval.scan_delay_margin(c, d, 0);
                if (c.beats_comparison && c.delay_margin >= required_delay) eval.check_margins(c, d, false);
            }
        }
        progress.visited(c);
    });
    result.visited = stage1;

    // Stage 2: compass searches from the best designs of stage 1 in distinct basins.
    std::vector<Candidate> ranked = stage1;
    std::sort(ranked.begin(), ranked.end(), [&](const Candidate &a, const Candidate &b) {
        return better(a, b, kStartPenalty, kDiskMissWeight * eval.disk_shortfall(a), kDiskMissWeight * eval.disk_shortfall(b));
    });
    const std::vector<Point> starts = compass_starts(coordinates, ranked, settings);
    Candidate best = ranked.front();
    const int budget = settings.compass_max_evaluations / static_cast<int>(starts.size());
    progress.stage("compass", budget * static_cast<int>(starts.size()));
    CompassRun compass{coordinates, eval, settings, progress, required_delay, result.visited};
    for (const Point &start : starts) {
        Candidate incumbent;
        for (const Candidate &c : ranked)
            if (coordinates.point_of(c.choice).u == start.u && coordinates.point_of(c.choice).order == start.order) {
                incumbent = c;
                break;
            }
        compass.run(start, budget, incumbent);
        if (compass.in_compass(incumbent, best)) best = incumbent;
    }
    result.best = best;
    result.found = best.meets_margins && best.beats_comparison;
    result.spectral_radii = eval.spectral_radii();
    result.disk_margins = eval.disk_margins();
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

std::string visited_csv(const SearchResult &result) {
    std::ostringstream s;
    s << "stage,angle_gain_roll,angle_gain_pitch,angle_gain_yaw,rate_gain_roll,rate_gain_pitch,rate_gain_yaw,"
         "mu_roll,mu_pitch,mu_yaw,omega0_rad_s,order,filter_pole,"
         "rms_phi_deg,rms_theta_deg,rms_psi_deg,ff_rms_phi_deg,ff_rms_theta_deg,ff_rms_psi_deg,score,"
         "beats_comparison,checked,meets_margins,delay_margin_samples,worst_rho,disk_margin,failed_check\n";
    s.precision(10);
    for (const Candidate &c : result.visited) {
        const DesignChoice &d = c.choice;
        s << c.stage;
        for (double v : d.angle_gain_scale) s << ',' << v;
        for (double v : d.rate_gain_scale) s << ',' << v;
        for (double v : d.observer_eigenvalue) s << ',' << v;
        s << ',' << d.omega0_rad_s << ',' << d.predictor_order << ',' << d.filter_pole;
        for (double v : c.plain.rms_deg) s << ',' << v;
        for (double v : c.feedforward.rms_deg) s << ',' << v;
        s << ',' << c.score << ',' << c.beats_comparison << ',' << c.checked << ',' << c.meets_margins << ','
          << c.delay_margin << ',' << c.worst_rho << ',' << c.disk_margin << ',' << c.failed_check << '\n';
    }
    return s.str();
}

std::string choice_text(const DesignChoice &c, const std::string &indent) {
    char s[600];
    std::snprintf(s, sizeof s,
                  "%sangle gain factors %.17g %.17g %.17g; rate gain factors %.17g %.17g %.17g;\n"
                  "%sobserver eigenvalues %.17g %.17g %.17g; omega0 %.17g rad/s, r %d, filter pole %.17g\n",
                  indent.c_str(), c.angle_gain_scale[0], c.angle_gain_scale[1], c.angle_gain_scale[2],
                  c.rate_gain_scale[0], c.rate_gain_scale[1], c.rate_gain_scale[2], indent.c_str(),
                  c.observer_eigenvalue[0], c.observer_eigenvalue[1], c.observer_eigenvalue[2], c.omega0_rad_s,
                  c.predictor_order, c.filter_pole);
    return s;
}

std::string progress_line(const SearchProgress &p) {
    char best[32] = "-";
    if (std::isfinite(p.best_score)) std::snprintf(best, sizeof best, "%.3fx the reference", p.best_score);
    char s[200];
    std::snprintf(s, sizeof s, "robust search: %s %d/%d designs, %d feasible, best %s, %.0f s", p.stage, p.visited,
                  p.planned, p.feasible, best, p.seconds);
    return s;
}

}  // namespace dpc::design
