// The simulated airframe behind hal.h: the plants of sim_host/ in float, with the input
// delay inside, the paper's disturbance, and one sample per hal_wait_tick(). Shared by the
// host stub and the mps2 board, so both run the same plant code. No heap: one static
// instance, as a board's driver state would be.
#include <cstdint>

#include "continuous_plant.hpp"
#include "discrete_plant.hpp"
#include "dpc/dpc.h"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"
#include "hal/hal.h"
#include "paper_scenario.hpp"

namespace {

using D = dpc::HeliDims<float>;

struct Airframe {
    hal_plant_kind_t kind = HAL_PLANT_DISCRETE;
    dpc::sim::DiscretePlant<float, DPC_MAX_DELAY> discrete;
    dpc::sim::ContinuousPlant<float, DPC_MAX_DELAY> continuous;
    dpc::sim::PaperDisturbance<float> disturbance{0.01f};
    D::VecU latched_u = D::VecU::Zero();
    bool ready = false;
};

Airframe g_airframe;

const D::VecX &state() {
    return g_airframe.kind == HAL_PLANT_DISCRETE ? g_airframe.discrete.state() : g_airframe.continuous.state();
}

long sample() {
    return g_airframe.kind == HAL_PLANT_DISCRETE ? g_airframe.discrete.sample() : g_airframe.continuous.sample();
}

}  // namespace

extern "C" {

int hal_init(const hal_airframe_t *airframe) {
    g_airframe.ready = false;
    if (airframe == nullptr) return -1;
    dpc::HeliParams<float> heli = dpc::paper_heli_params<float>();
    heli.mass = airframe->mass_kg;
    heli.C_mr = airframe->counter_torque_N_m;
    const float T = airframe->sample_period_s;
    D::MatXX A_c, A;
    D::MatXU B_c, B;
    if (!dpc::ok(dpc::continuous_heli_model(heli, A_c, B_c))) return -1;
    if (!dpc::ok(dpc::discretize<float, 6, 3>(A_c, B_c, T, dpc::Discretization::Euler, A, B))) return -1;
    const D::VecU trim = dpc::trim_disturbance_input(heli);
    g_airframe.kind = airframe->plant;
    g_airframe.disturbance = dpc::sim::PaperDisturbance<float>{T, airframe->disturbance_amplitude};
    g_airframe.latched_u = -trim;  // until the loop writes, the rotor holds trim
    bool configured = false;
    if (airframe->plant == HAL_PLANT_DISCRETE)
        configured = g_airframe.discrete.configure(A, B, trim, airframe->delay_steps, D::VecX::Zero());
    else if (airframe->plant == HAL_PLANT_CONTINUOUS)
        configured = g_airframe.continuous.configure(A_c, B_c, trim, T, airframe->delay_steps, D::VecX::Zero());
    g_airframe.ready = configured;
    return configured ? 0 : -1;
}

void hal_read_state(float x[6]) {
    const D::VecX &s = state();
    for (int i = 0; i < 6; ++i) x[i] = s(i);
}

void hal_write_actuators(const float u[3]) { g_airframe.latched_u = D::VecU(u[0], u[1], u[2]); }

void hal_wait_tick(void) {
    if (!g_airframe.ready) return;
    if (g_airframe.kind == HAL_PLANT_DISCRETE)
        g_airframe.discrete.advance(g_airframe.latched_u, g_airframe.disturbance);
    else
        g_airframe.continuous.advance(g_airframe.latched_u, g_airframe.disturbance);
}

uint32_t hal_sample_index(void) { return static_cast<uint32_t>(sample()); }

void hal_true_disturbance(float d[3]) {
    const D::VecU v = g_airframe.disturbance.at_sample(sample());
    for (int i = 0; i < 3; ++i) d[i] = v(i);
}

}  // extern "C"
