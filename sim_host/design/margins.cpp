#include "margins.hpp"

#include "parallel.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace dpc::design {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One side of the connected stable interval around a stable `nominal`: step outward with
/// `next` (towards `limit`) until unstable, then bisect to `resolution`. Returns the last
/// stable value and whether it is the limit.
std::pair<double, bool> stable_edge(const std::function<bool(double)> &stable, double nominal, double limit,
                                    const std::function<double(double)> &next, double resolution) {
    const double direction = limit >= nominal ? 1 : -1;
    double good = nominal;
    while (direction * (limit - good) > 0) {
        double probe = next(good);
        if (direction * (probe - limit) > 0) probe = limit;
        if (stable(probe)) {
            good = probe;
            continue;
        }
        double bad = probe;
        while (std::fabs(bad - good) > resolution) {
            const double mid = 0.5 * (good + bad);
            (stable(mid) ? good : bad) = mid;
        }
        return {good, false};
    }
    return {limit, true};
}

StableRange stable_range(const std::function<bool(double)> &stable, double nominal, double lo_limit, double hi_limit,
                         const std::function<double(double)> &up, const std::function<double(double)> &down,
                         double resolution) {
    StableRange r;
    const auto lo = stable_edge(stable, nominal, lo_limit, down, resolution);
    const auto hi = stable_edge(stable, nominal, hi_limit, up, resolution);
    r.lo = lo.first;
    r.lo_at_limit = lo.second;
    r.hi = hi.first;
    r.hi_at_limit = hi.second;
    return r;
}

StableRange empty_range() {
    StableRange r;
    r.lo = r.hi = kNaN;
    r.empty = true;
    return r;
}

}  // namespace

TruePlant plant_with_mass(const Design &design, const PlantFamily &family, double mass_kg) {
    TruePlant p = nominal_plant(design);
    HeliParams<double> heli = family.model_heli;
    heli.mass = mass_kg;
    if (!set_plant_model(heli, design.sample_period_s, family.discretization, p).empty())
        p.A.setConstant(kNaN);  // rejected parameters: the loop cannot be built, counted unstable
    return p;
}

TruePlant plant_with_gain(const Design &design, double input_gain) {
    TruePlant p = nominal_plant(design);
    p.input_gain.setConstant(input_gain);
    return p;
}

TruePlant plant_with_channel_gain(const Design &design, int channel, double input_gain) {
    TruePlant p = nominal_plant(design);
    p.input_gain(channel) = input_gain;
    return p;
}

TruePlant plant_with_delay(const Design &design, double delay_steps) {
    TruePlant p = nominal_plant(design);
    p.delay_steps = delay_steps;
    return p;
}

StableRange gain_range(const Design &design, const std::function<TruePlant(double)> &plant_at,
                       const MarginSearch &search, int &spectral_radii) {
    auto gain_stable = [&](double g) {
        ++spectral_radii;
        return closed_loop_spectral_radius(design, plant_at(g)) < 1;
    };
    const double factor = search.gain_scan_factor;
    return stable_range(
        gain_stable, 1, search.gain_min, search.gain_max, [factor](double g) { return g * factor; },
        [factor](double g) { return g / factor; }, search.gain_resolution);
}

ModeMargins mode_margins(const Design &design, const PlantFamily &family, const MarginSearch &search) {
    ModeMargins m;
    m.mode = design.mode;
    const int h = design.delay_steps;
    auto stable_for = [&m, &design](const TruePlant &p) {
        ++m.spectral_radii;
        return closed_loop_spectral_radius(design, p) < 1;  // NaN (unbuildable) counts unstable
    };
    ++m.spectral_radii;
    m.rho_nominal = closed_loop_spectral_radius(design, nominal_plant(design));
    if (!(m.rho_nominal < 1)) {
        m.delay_samples = m.delay_fraction = m.plant_mass_kg = m.input_gain = m.input_gain_dB = empty_range();
        for (int j = -search.delay_span_samples; j <= search.delay_span_samples; ++j)
            if (j != 0 && h + j >= 0 && stable_for(plant_with_delay(design, h + j))) m.stable_delay_offsets.push_back(j);
        return m;
    }

    // Whole delays: every offset is evaluated; the interval is the run of stable ones around 0.
    const int span = search.delay_span_samples;
    std::vector<bool> whole(static_cast<size_t>(2 * span + 1), false);
    for (int j = -span; j <= span; ++j) {
        const bool s = j == 0 || (h + j >= 0 && stable_for(plant_with_delay(design, h + j)));
        whole[static_cast<size_t>(j + span)] = s;
        if (s) m.stable_delay_offsets.push_back(j);
    }
    int lo = 0, hi = 0;
    while (lo > -span && whole[static_cast<size_t>(lo - 1 + span)]) --lo;
    while (hi < span && whole[static_cast<size_t>(hi + 1 + span)]) ++hi;
    m.delay_samples.lo = lo;
    m.delay_samples.hi = hi;
    m.delay_samples.lo_at_limit = lo == -span;
    m.delay_samples.hi_at_limit = hi == span;

    auto delay_stable = [&](double t) { return h + t >= 0 && stable_for(plant_with_delay(design, h + t)); };
    const double dt = search.delay_scan_step;
    m.delay_fraction = stable_range(
        delay_stable, 0, std::max(-static_cast<double>(span), -static_cast<double>(h)), span,
        [dt](double t) { return t + dt; }, [dt](double t) { return t - dt; }, search.delay_resolution);

    auto mass_stable = [&](double kg) { return stable_for(plant_with_mass(design, family, kg)); };
    const double dm = search.mass_scan_step_kg;
    m.plant_mass_kg = stable_range(
        mass_stable, family.model_heli.mass, search.mass_min_kg, search.mass_max_kg, [dm](double kg) { return kg + dm; },
        [dm](double kg) { return kg - dm; }, search.mass_resolution_kg);

    m.input_gain = gain_range(design, [&design](double g) { return plant_with_gain(design, g); }, search,
                              m.spectral_radii);
    m.input_gain_dB = m.input_gain;
    m.input_gain_dB.lo = 20 * std::log10(m.input_gain.lo);
    m.input_gain_dB.hi = 20 * std::log10(m.input_gain.hi);
    return m;
}

Margins margins_all_modes(const Design &design, const PlantFamily &family, const MarginSearch &search, int threads) {
    Margins out;
    const Mode modes[] = {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None};
    for (Mode mode : modes) {
        Design d = design;
        d.mode = mode;
        ClosedLoop probe;
        const std::string why = build_closed_loop(d, nominal_plant(d), probe);
        if (!why.empty()) {
            out.error = std::string(mode_name(mode)) + ": " + why;
            return out;
        }
    }
    out.modes.resize(5);
    // The most expensive modes first, so that the workers finish together.
    const int order[] = {0, 2, 1, 3, 4};
    parallel_for(5, threads, [&](int i) {
        Design d = design;
        d.mode = modes[order[i]];
        out.modes[static_cast<size_t>(order[i])] = mode_margins(d, family, search);
    });
    return out;
}

}  // namespace dpc::design
