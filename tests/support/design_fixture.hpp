// Shared fixture of the design tests: a mismatched plant started from a pseudo-random
// state and past input history (deterministic: wobble, not <random>).
#pragma once

#include "mismatched_plant.hpp"
#include "support/paper_fixture.hpp"

namespace dpc::test {

/// x(0) and the plant's past commands u(-1) .. u(-h_p - 1) off the trim, from `seed`.
inline design::MismatchedPlant plant_from_random_start(const design::TruePlant &plant, const VecU &trim_input,
                                                       long seed) {
    VecX x0;
    for (int i = 0; i < 6; ++i) x0(i) = 0.05 * wobble(seed, i);
    design::MismatchedPlant sim(plant, trim_input, x0);
    for (int j = 1; j <= static_cast<int>(plant.delay_steps) + 1; ++j)
        sim.set_past_input(j, VecU(-trim_input + 0.01 * VecU(wobble(j, 0), wobble(j, 1), wobble(j, 2))));
    return sim;
}

}  // namespace dpc::test
