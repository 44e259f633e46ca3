// The simulated airframe behind hal.h: the plant of a study in float, with the input delay
// inside, the study's disturbance, and one sample per hal_wait_tick(). Shared by the host
// stub and the mps2 board, so both run the same plant code. No heap: one static instance,
// as a board's driver state would be.
#include "hal_sim/airframe.hpp"

#include <cstdint>

#include "dpc/dpc.h"
#include "hal/hal.h"
#include "sim/study_plant.hpp"

namespace {

using D = dpc::HeliDims<float>;

struct Airframe {
    dpc::sim::StudyPlant<float, DPC_MAX_DELAY> plant;
    D::VecU latched_u = D::VecU::Zero();
    bool ready = false;
    uint32_t drop_first = 0;  ///< [samples] first sample whose state is flagged missing
    uint32_t drop_count = 0;  ///< [samples] how many in a row
};

// The simulated airframe is the HAL's device state: static, as a board's peripherals are.
// Its construction cannot throw on the target (built without exceptions); on the host,
// running out of memory before main() may end the run.
Airframe g_airframe;  // NOLINT(cert-err58-cpp)

}  // namespace

int hal_sim_airframe_init(const dpc::sim::Study<float> &study) {
    g_airframe.ready = false;
    if (!dpc::ok(g_airframe.plant.configure(study))) return -1;
    g_airframe.latched_u = -dpc::trim_disturbance_input(study.plant.heli);  // until the loop writes
    g_airframe.drop_count = 0;
    g_airframe.ready = true;
    return 0;
}

void hal_sim_airframe_drop_states(uint32_t first, uint32_t count) {
    g_airframe.drop_first = first;
    g_airframe.drop_count = count;
}

void hal_sim_airframe_advance() {
    if (g_airframe.ready) g_airframe.plant.advance(g_airframe.latched_u);
}

extern "C" {

void hal_read_state(float x[6]) {
    const D::VecX &s = g_airframe.plant.state();
    for (int i = 0; i < 6; ++i) x[i] = s(i);
}

int hal_state_missing(void) {
    const uint32_t k = hal_sample_index();
    return k >= g_airframe.drop_first && k - g_airframe.drop_first < g_airframe.drop_count ? 1 : 0;
}

void hal_write_actuators(const float u[3]) { g_airframe.latched_u = D::VecU(u[0], u[1], u[2]); }

void hal_wait_tick(void) { hal_sim_airframe_advance(); }

uint32_t hal_sample_index(void) { return static_cast<uint32_t>(g_airframe.plant.sample()); }

}  // extern "C"
