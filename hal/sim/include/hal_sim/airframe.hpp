// The simulated airframe's set-up: which study's plant stands behind hal.h's state,
// actuator and tick calls. Simulation only, C++ (a real board has no study); the flight
// loop never includes it, the programs that host a simulated flight do.
#pragma once

#include <cstdint>

#include "sim/study.hpp"

/// Sets up the airframe at sample 0, x(0) = 0, as the plant of `study` (its helicopter, kind,
/// true delay, input gain and disturbance; float). The rotor holds the trim until the loop
/// writes. Returns 0, or -1 if the study's plant is invalid or its delay exceeds the
/// airframe's capacity (DPC_MAX_DELAY samples).
int hal_sim_airframe_init(const dpc::sim::Study<float> &study);

/// Flags x(k) missing (hal_state_missing() nonzero) for `count` samples from sample `first`:
/// a sensor dropout for the loop to bridge. count 0 (the set-up's default): none.
void hal_sim_airframe_drop_states(uint32_t first, uint32_t count);

/// Advances the airframe by one sample under the latched u: what hal_wait_tick() does after
/// its wait. A timer-driven loop, whose wait is the timer, calls this itself.
void hal_sim_airframe_advance();
