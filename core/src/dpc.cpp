// The C API over the single-precision core, its configuration calls: the model, the
// paper's configuration, init and reset (not real-time; compiled for size on a target).
// The real-time calls are in dpc_step.cpp, the storage both use in c_api_storage.hpp.
#include "dpc/dpc.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "c_api_storage.hpp"
#include "dpc/c_config.hpp"
#include "dpc/controller.hpp"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"
#include "dpc/paper_config.hpp"

namespace {

using namespace dpc::c_api;  // NOLINT(google-build-using-namespace): this file implements that API
using dpc::raw_enum_value;
using dpc::store_row_major;

/// The helicopter's fields, which dpc_heli_params_t and dpc::HeliParams<float> name alike:
/// the one list of them, for both directions.
template <typename From, typename To>
void copy_heli_fields(const From &f, To &t) {
    t.Ixx = f.Ixx, t.Iyy = f.Iyy, t.Izz = f.Izz, t.Ixz = f.Ixz, t.K_beta = f.K_beta, t.I_beta = f.I_beta;
    t.gamma_beta = f.gamma_beta, t.S_beta = f.S_beta, t.h_R = f.h_R, t.l_T = f.l_T, t.n_blades = f.n_blades;
    t.mass = f.mass, t.gravity = f.gravity, t.C_mr = f.C_mr;
}
static_assert(sizeof(dpc_heli_params_t) == sizeof(dpc::HeliParams<float>), "a helicopter field missing from one of the structs");

dpc::HeliParams<float> heli_from(const dpc_heli_params_t &h) {
    dpc::HeliParams<float> p{};
    copy_heli_fields(h, p);
    return p;
}

}  // namespace

extern "C" {

const char *dpc_status_str(dpc_status_t status) {
    return dpc::status_string(static_cast<dpc::Status>(raw_enum_value(status)));
}

const char *dpc_mode_str(dpc_mode_t mode) { return dpc::mode_name(static_cast<dpc::Mode>(raw_enum_value(mode))); }

void dpc_heli_params_paper(dpc_heli_params_t *params) {
    if (params == nullptr) return;
    *params = dpc_heli_params_t{};
    copy_heli_fields(dpc::paper_heli_params<float>(), *params);
}

dpc_status_t dpc_heli_model(const dpc_heli_params_t *params, float T, int zoh, float A[36], float B[18],
                            float Md[3]) {
    if (params == nullptr || A == nullptr || B == nullptr || Md == nullptr) return DPC_ERR_NULL_POINTER;
    if (!std::isfinite(T) || !(T > 0.0f)) return DPC_ERR_SAMPLE_PERIOD;
    const dpc::HeliParams<float> p = heli_from(*params);
    D::MatXX A_c, A_d;
    D::MatXU B_c, B_d;
    const dpc::Status model = dpc::continuous_heli_model(p, A_c, B_c);
    if (!dpc::ok(model)) return to_c(model);
    const dpc::Status s = dpc::discretize<float, DPC_NX, DPC_NU>(
        A_c, B_c, T, zoh != 0 ? dpc::Discretization::ZeroOrderHold : dpc::Discretization::Euler, A_d, B_d);
    if (!dpc::ok(s)) return to_c(s);
    const D::VecU trim = dpc::trim_disturbance_input(p);
    store_row_major(A_d, A);
    store_row_major(B_d, B);
    store_row_major(trim, Md);
    return DPC_OK;
}

dpc_status_t dpc_delay_steps(float delay_s, float T, uint16_t *delay_steps) {
    if (delay_steps == nullptr) return DPC_ERR_NULL_POINTER;
    int h = 0;
    const dpc::Status s = dpc::delay_steps_from_seconds(delay_s, T, h);
    if (!dpc::ok(s)) return to_c(s);
    if (h > 65535) return DPC_ERR_DELAY_RANGE;
    *delay_steps = static_cast<uint16_t>(h);
    return DPC_OK;
}

dpc_status_t dpc_reference_lead(dpc_mode_t mode, uint16_t delay_steps, uint16_t *lead_steps) {
    if (lead_steps == nullptr) return DPC_ERR_NULL_POINTER;
    const int m = raw_enum_value(mode);
    if (!dpc::is_valid_mode(m)) return DPC_ERR_MODE;
    *lead_steps = static_cast<uint16_t>(dpc::reference_lead(static_cast<dpc::Mode>(m), delay_steps));
    return DPC_OK;
}

void dpc_config_paper(dpc_config_t *cfg) {
    if (cfg == nullptr) return;
    Ctl::Params p;
    if (!dpc::ok(dpc::paper_controller_params(dpc::paper_heli_params<float>(), dpc::Discretization::Euler, p))) {
        *cfg = dpc_config_t{};
        return;
    }
    *cfg = dpc::config_from_params(p);
}

size_t dpc_storage_size(void) { return sizeof(Storage); }

dpc_status_t dpc_init(dpc_t *self, const dpc_config_t *cfg) {
    if (cfg == nullptr) return DPC_ERR_NULL_POINTER;
    const Lookup found = look_up(self);
    if (found.why == DPC_ERR_NULL_POINTER || found.why == DPC_ERR_MISALIGNED) return found.why;
    const Ctl::Params p = dpc::params_from_config(*cfg);
    if (Ctl *running = mutable_controller(self, found)) return to_c(running->init(p));  // unchanged on error
    const dpc::Status s = dpc::check_params<DPC_MAX_DELAY, DPC_MAX_ORDER>(p);
    if (!dpc::ok(s)) return to_c(s);  // fresh storage stays untouched
    Storage *storage = storage_of(self);
    // NOLINTNEXTLINE(cppcoreguidelines-owning-memory): placed in the caller's storage, which owns it
    Ctl *ctl = new (&storage->controller) Ctl();
    const dpc::Status init = ctl->init(p);
    if (!dpc::ok(init)) return to_c(init);  // unreachable: the same checks passed above
    storage->magic = kInitializedMagic;
    return DPC_OK;
}

void dpc_reset(dpc_t *self) {
    if (Ctl *ctl = mutable_controller(self, look_up(self))) ctl->reset();
}

dpc_status_t dpc_constants_init(dpc_constants_t *constants, const dpc_config_t *cfg) {
    if (constants == nullptr || cfg == nullptr) return DPC_ERR_NULL_POINTER;
    if (misaligned(constants)) return DPC_ERR_MISALIGNED;
    auto *storage = static_cast<ConstantsStorage *>(static_cast<void *>(constants->opaque));
    const Ctl::Params p = dpc::params_from_config(*cfg);
    const dpc::Status s = dpc::check_params<DPC_MAX_DELAY, DPC_MAX_ORDER>(p);
    if (!dpc::ok(s)) return to_c(s);  // the storage stays as it was
    // NOLINTNEXTLINE(cppcoreguidelines-owning-memory): placed in the caller's storage, which owns it
    Ctl::Constants *c = new (&storage->constants) Ctl::Constants();
    const dpc::Status init = Ctl::init_constants(p, *c);
    if (!dpc::ok(init)) return to_c(init);  // unreachable: the same checks passed above
    storage->magic = kInitializedMagic;
    return DPC_OK;
}

dpc_status_t dpc_state_reset(dpc_state_t *state, const dpc_constants_t *constants) {
    if (state == nullptr) return DPC_ERR_NULL_POINTER;
    const ConstantsLookup found = look_up(constants);
    if (found.why != DPC_OK) return found.why;
    if (misaligned(state)) return DPC_ERR_MISALIGNED;
    StateStorage *storage = storage_of(state);
    // NOLINTNEXTLINE(cppcoreguidelines-owning-memory): placed in the caller's storage, which owns it
    Ctl::State *s = new (&storage->state) Ctl::State();
    Ctl::reset_state(*found.constants, *s);
    storage->magic = kStateMagic;
    return DPC_OK;
}

dpc_status_t dpc_switch_config(dpc_t *ctrl, const dpc_config_t *next) {
    if (next == nullptr) return DPC_ERR_NULL_POINTER;
    const Lookup found = look_up(ctrl);
    Ctl *ctl = mutable_controller(ctrl, found);
    if (ctl == nullptr) return found.why;
    return to_c(ctl->switch_config(dpc::params_from_config(*next)));
}

dpc_status_t dpc_state_switch(dpc_state_t *state, const dpc_constants_t *from, const dpc_constants_t *to) {
    if (state == nullptr) return DPC_ERR_NULL_POINTER;
    const ConstantsLookup old_design = look_up(from);
    if (old_design.why != DPC_OK) return old_design.why;
    const ConstantsLookup new_design = look_up(to);
    if (new_design.why != DPC_OK) return new_design.why;
    const dpc_status_t why = check_state(state);
    if (why != DPC_OK) return why;
    return to_c(dpc::switch_state<Ctl>(*old_design.constants, *new_design.constants, storage_of(state)->state));
}

}  // extern "C"
