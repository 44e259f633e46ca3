// The simulated airframe behind hal.h: the plants of sim_host/ in float, with the input
// delay inside, the paper's disturbance, and one sample per hal_wait_tick(). Shared by the
// host stub and the mps2 board, so both run the same plant code. No heap: one static
// instance, as a board's driver state would be.
#include <cstdint>

#include "dpc/dpc.h"
#include "dpc/heli_model.hpp"
#include "hal/hal.h"
#include "paper_plant.hpp"

namespace {

using D = dpc::HeliDims<float>;

struct Airframe {
    dpc::sim::PaperPlant<float, DPC_MAX_DELAY> plant;
    D::VecU latched_u = D::VecU::Zero();
    bool ready = false;
};

Airframe g_airframe;

}  // namespace

extern "C" {

int hal_init(const hal_airframe_t *airframe) {
    g_airframe.ready = false;
    if (airframe == nullptr) return -1;
    if (airframe->plant != HAL_PLANT_DISCRETE && airframe->plant != HAL_PLANT_CONTINUOUS) return -1;
    dpc::HeliParams<float> heli = dpc::paper_heli_params<float>();
    heli.mass = airframe->mass_kg;
    heli.C_mr = airframe->counter_torque_N_m;
    const float T = airframe->sample_period_s;
    const dpc::sim::PlantKind kind =
        airframe->plant == HAL_PLANT_DISCRETE ? dpc::sim::PlantKind::Discrete : dpc::sim::PlantKind::Continuous;
    const dpc::Status s = g_airframe.plant.configure(kind, heli, T, dpc::Discretization::Euler, airframe->delay_steps,
                                                     dpc::sim::PaperDisturbance<float>{T, airframe->disturbance_amplitude});
    if (!dpc::ok(s)) return -1;
    g_airframe.latched_u = -dpc::trim_disturbance_input(heli);  // until the loop writes, the rotor holds trim
    g_airframe.ready = true;
    return 0;
}

void hal_read_state(float x[6]) {
    const D::VecX &s = g_airframe.plant.state();
    for (int i = 0; i < 6; ++i) x[i] = s(i);
}

void hal_write_actuators(const float u[3]) { g_airframe.latched_u = D::VecU(u[0], u[1], u[2]); }

void hal_wait_tick(void) {
    if (g_airframe.ready) g_airframe.plant.advance(g_airframe.latched_u);
}

uint32_t hal_sample_index(void) { return static_cast<uint32_t>(g_airframe.plant.sample()); }

void hal_true_disturbance(float d[3]) {
    const D::VecU v = g_airframe.plant.disturbance(g_airframe.plant.sample());
    for (int i = 0; i < 3; ++i) d[i] = v(i);
}

}  // extern "C"
