// libdpc's real-time calls: the step (one compiled copy for the three step calls), the
// telemetry and the safe command. Compiled at the build's optimisation for speed; the
// configuration calls are in dpc.cpp.
#include "dpc/dpc.h"

#include "c_api_storage.hpp"
#include "dpc/c_config.hpp"
#include "dpc/controller.hpp"

namespace {

using namespace dpc::c_api;  // NOLINT(google-build-using-namespace): this file implements that API
using dpc::store_row_major;

/// The step, compiled once for dpc_step, dpc_state_step and dpc_step_dropout (on the state
/// it bridged): its argument rules (NULL u_out, then NULL x or x_ref: the safe command), then
/// the step on maps over the caller's arrays. Kept out of line: inlined into each caller it
/// would be most of libdpc's size three times over.
__attribute__((noinline)) dpc_status_t step_once(const Ctl::Constants &constants, Ctl::State &state,
                                                 const float x[6], const float x_ref[6], const float u_ff[3],
                                                 float u_out[3], bool bridged) {
    if (u_out == nullptr) return DPC_ERR_NULL_POINTER;
    if (x == nullptr || x_ref == nullptr) {
        store_row_major(Ctl::safe_command_of(constants), u_out);
        return DPC_ERR_NULL_POINTER;
    }
    D::VecU ff, u;
    if (u_ff != nullptr) ff = Eigen::Map<const D::VecU>(u_ff);
    const dpc::Status s = Ctl::step_on(constants, state, Eigen::Map<const D::VecX>(x), Eigen::Map<const D::VecX>(x_ref),
                                       u_ff != nullptr ? &ff : nullptr, u, bridged);
    store_row_major(u, u_out);
    return to_c(s);
}

void store_telemetry(const Ctl::Telemetry &t, dpc_telemetry_t *out) {
    store_row_major(t.dhat, out->dhat);
    store_row_major(t.dpred, out->dpred);
    store_row_major(t.chi, out->chi);
    store_row_major(t.xp, out->xp);
    store_row_major(t.u, out->u);
    out->steps = t.steps;
    out->dropouts = t.dropouts;
}

}  // namespace

extern "C" {

dpc_status_t dpc_step(dpc_t *self, const float x[6], const float x_ref[6], const float u_ff[3], float u_out[3]) {
    const Lookup found = look_up(self);
    Ctl *ctl = mutable_controller(self, found);
    if (ctl == nullptr) {
        clear_command(u_out);
        return found.why;
    }
    return step_once(ctl->constants(), ctl->state(), x, x_ref, u_ff, u_out, false);
}

dpc_status_t dpc_step_dropout(dpc_t *self, const float x_ref[6], const float u_ff[3], float u_out[3]) {
    const Lookup found = look_up(self);
    Ctl *ctl = mutable_controller(self, found);
    if (ctl == nullptr) {
        clear_command(u_out);
        return found.why;
    }
    if (u_out == nullptr) return DPC_ERR_NULL_POINTER;
    if (x_ref == nullptr) {
        store_row_major(ctl->safe_command(), u_out);
        return DPC_ERR_NULL_POINTER;
    }
    D::VecU ff, u;
    if (u_ff != nullptr) ff = Eigen::Map<const D::VecU>(u_ff);
    D::VecX bridged;
    const dpc::Status s = Ctl::bridge_dropout(ctl->constants(), ctl->state(), Eigen::Map<const D::VecX>(x_ref),
                                              u_ff != nullptr ? &ff : nullptr, bridged, u);
    if (!dpc::ok(s)) {
        store_row_major(u, u_out);
        return to_c(s);
    }
    return step_once(ctl->constants(), ctl->state(), bridged.data(), x_ref, u_ff, u_out, true);
}

dpc_status_t dpc_telemetry(const dpc_t *self, dpc_telemetry_t *out) {
    if (out == nullptr) return DPC_ERR_NULL_POINTER;
    const Lookup found = look_up(self);
    if (found.controller == nullptr) {
        *out = dpc_telemetry_t{};
        return found.why;
    }
    store_telemetry(found.controller->telemetry(), out);
    return DPC_OK;
}

dpc_status_t dpc_safe_command(const dpc_t *self, float u_out[3]) {
    if (u_out == nullptr) return DPC_ERR_NULL_POINTER;
    const Lookup found = look_up(self);
    store_row_major(found.controller != nullptr ? found.controller->safe_command() : D::VecU::Zero(), u_out);
    return found.why;
}

dpc_status_t dpc_state_step(const dpc_constants_t *constants, dpc_state_t *state, const float x[6],
                            const float x_ref[6], const float u_ff[3], float u_out[3]) {
    const ConstantsLookup found = look_up(constants);
    const dpc_status_t why = found.why != DPC_OK ? found.why : check_state(state);
    if (why != DPC_OK) {
        clear_command(u_out);
        return why;
    }
    Ctl::State &s = storage_of(state)->state;
    const Ctl::Constants &c = *found.constants;
    return step_once(c, s, x, x_ref, u_ff, u_out, false);
}

dpc_status_t dpc_state_telemetry(const dpc_state_t *state, dpc_telemetry_t *out) {
    if (out == nullptr) return DPC_ERR_NULL_POINTER;
    const dpc_status_t why = check_state(state);
    if (why != DPC_OK) {
        *out = dpc_telemetry_t{};
        return why;
    }
    store_telemetry(Ctl::telemetry_of(storage_of(state)->state), out);
    return DPC_OK;
}

}  // extern "C"
