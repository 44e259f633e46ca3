#include "flying_qualities.hpp"

#include "parallel.hpp"

namespace dpc::design {

namespace {

CornerQualities corner_qualities(const Design &design, const PlantFamily &family, const Corner &c) {
    CornerQualities q;
    q.corner = c.name;
    const TruePlant plant = c.at.plant(design, family);
    ClosedLoop loop;
    if (!build_closed_loop(design, plant, loop).empty()) return q;
    q.damping = damping_of(loop.M, design.sample_period_s);
    q.stable = q.damping.spectral_radius < 1;
    for (int axis = 0; axis < 3; ++axis) q.steps[static_cast<size_t>(axis)] = step_response(design, plant, axis);
    return q;
}

}  // namespace

FlyingQualities flying_qualities(const Design &design, const PlantFamily &family, const Requirements &required) {
    FlyingQualities f;
    f.mode = design.mode;
    for (const Corner &c : required_corners(required)) f.corners.push_back(corner_qualities(design, family, c));
    f.nominal_stable = f.corners.front().stable;
    f.tracking = paper_scenario_split(design);
    if (!f.nominal_stable) return f;
    InputLoopResponse response;
    if (!response.build(design, nominal_plant(design)).empty()) return f;
    f.response = grid_response(response, design.delay_steps, 1);
    f.margins = input_margins(response, f.response);
    return f;
}

std::vector<FlyingQualities> flying_qualities_all_modes(const Design &design, const PlantFamily &family,
                                                        const Requirements &required, int threads) {
    const Mode modes[] = {Mode::Proposed, Mode::DobHold, Mode::Corrected, Mode::Classic, Mode::None};
    std::vector<FlyingQualities> out(5);
    parallel_for(5, threads, [&](int i) {
        Design d = design;
        d.mode = modes[i];
        out[static_cast<size_t>(i)] = flying_qualities(d, family, required);
    });
    return out;
}

}  // namespace dpc::design
