// The C API over the single-precision core: conversions between row-major float arrays
// and the core's fixed-size matrices, pointer checks, and the opaque storage of dpc_t.
#include "dpc/dpc.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "dpc/c_config.hpp"
#include "dpc/controller.hpp"
#include "dpc/discretize.hpp"
#include "dpc/heli_model.hpp"
#include "dpc/paper_config.hpp"

namespace {

using Ctl = dpc::Controller<float, DPC_NX, DPC_NU, DPC_MAX_DELAY, DPC_MAX_ORDER>;
using D = Ctl::D;
using dpc::raw_enum_value;
using dpc::store_row_major;

dpc_status_t to_c(dpc::Status s) { return static_cast<dpc_status_t>(static_cast<int>(s)); }

// A word that fresh or foreign storage is unlikely to hold; set only by a successful init.
constexpr std::uint32_t kInitializedMagic = 0x44504331u;  // "DPC1"

struct Storage {
    std::uint32_t magic = 0;
    Ctl controller;
};

static_assert(sizeof(Storage) <= sizeof(dpc_t), "DPC_STORAGE_BYTES is too small for the controller");
static_assert(sizeof(dpc_t) - sizeof(Storage) <= 256, "DPC_STORAGE_BYTES wastes more than 256 bytes");
static_assert(alignof(Storage) <= alignof(dpc_t), "dpc_t is under-aligned for the controller");
static_assert(DPC_MAX_DELAY >= 1 && DPC_MAX_DELAY <= 65535, "DPC_MAX_DELAY must fit delay_steps (uint16_t)");

static_assert(static_cast<int>(dpc::Mode::None) == DPC_MODE_NONE, "mode tables disagree");

static_assert(alignof(Storage) <= DPC_STORAGE_ALIGNMENT, "the alignment check is weaker than the controller needs");

// The split API's two objects, each with its own word: a constants object is usable once
// dpc_constants_init succeeded on it, a state once dpc_state_reset did.
constexpr std::uint32_t kStateMagic = 0x44505353u;  // "DPSS"
struct ConstantsStorage {
    std::uint32_t magic = 0;
    Ctl::Constants constants;
};
struct StateStorage {
    std::uint32_t magic = 0;
    Ctl::State state;
};
static_assert(sizeof(ConstantsStorage) <= sizeof(dpc_constants_t), "DPC_CONSTANTS_BYTES is too small");
static_assert(sizeof(dpc_constants_t) - sizeof(ConstantsStorage) <= 256, "DPC_CONSTANTS_BYTES wastes more than 256 bytes");
static_assert(sizeof(StateStorage) <= sizeof(dpc_state_t), "DPC_STATE_BYTES is too small");
static_assert(sizeof(dpc_state_t) - sizeof(StateStorage) <= 256, "DPC_STATE_BYTES wastes more than 256 bytes");
static_assert(alignof(ConstantsStorage) <= DPC_STORAGE_ALIGNMENT && alignof(StateStorage) <= DPC_STORAGE_ALIGNMENT,
              "the alignment check is weaker than the split objects need");

// An alignment test needs the address as a number.
bool misaligned(const void *p) {
    return reinterpret_cast<std::uintptr_t>(p) % DPC_STORAGE_ALIGNMENT != 0;  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}

/// The constants behind p, or why there are none (NULL, misaligned, never initialized).
struct ConstantsLookup {
    const Ctl::Constants *constants;
    dpc_status_t why;
};
ConstantsLookup look_up(const dpc_constants_t *p) {
    if (p == nullptr) return {nullptr, DPC_ERR_NULL_POINTER};
    if (misaligned(p)) return {nullptr, DPC_ERR_MISALIGNED};
    const auto *s = static_cast<const ConstantsStorage *>(static_cast<const void *>(p->opaque));
    if (s->magic != kInitializedMagic) return {nullptr, DPC_ERR_NOT_INITIALIZED};
    return {&s->constants, DPC_OK};
}
StateStorage *storage_of(dpc_state_t *p) { return static_cast<StateStorage *>(static_cast<void *>(p->opaque)); }
const StateStorage *storage_of(const dpc_state_t *p) {
    return static_cast<const StateStorage *>(static_cast<const void *>(p->opaque));
}

/// dpc_step's argument rules around one step call: NULL u_out, then NULL x or x_ref (the
/// safe command), then the step on maps over the caller's arrays.
template <typename StepFn>
dpc_status_t checked_step(const Ctl::Constants &constants, const float x[6], const float x_ref[6], const float u_ff[3],
                          float u_out[3], StepFn step) {
    if (u_out == nullptr) return DPC_ERR_NULL_POINTER;
    if (x == nullptr || x_ref == nullptr) {
        store_row_major(Ctl::safe_command_of(constants), u_out);
        return DPC_ERR_NULL_POINTER;
    }
    D::VecU ff, u;
    if (u_ff != nullptr) ff = Eigen::Map<const D::VecU>(u_ff);
    const dpc::Status s = step(Eigen::Map<const D::VecX>(x), Eigen::Map<const D::VecX>(x_ref),
                               u_ff != nullptr ? &ff : nullptr, u);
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

Storage *storage_of(dpc_t *self) { return static_cast<Storage *>(static_cast<void *>(self->opaque)); }
const Storage *storage_of(const dpc_t *self) { return static_cast<const Storage *>(static_cast<const void *>(self->opaque)); }

/// The running controller behind self, or why there is none. Checked in this order, so
/// that nothing is read through a NULL or misaligned pointer.
struct Lookup {
    const Ctl *controller;
    dpc_status_t why;  ///< DPC_OK exactly when controller is set
};
Lookup look_up(const dpc_t *self) {
    if (self == nullptr) return {nullptr, DPC_ERR_NULL_POINTER};
    if (misaligned(self)) return {nullptr, DPC_ERR_MISALIGNED};
    const Storage *s = storage_of(self);
    if (s->magic != kInitializedMagic) return {nullptr, DPC_ERR_NOT_INITIALIZED};
    return {&s->controller, DPC_OK};
}
Ctl *mutable_controller(dpc_t *self, const Lookup &found) {
    return found.controller != nullptr ? &storage_of(self)->controller : nullptr;
}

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

/// What a call that finds no controller or state writes to its command: zeros, not the safe
/// command, which needs a configuration.
void clear_command(float u_out[3]) {
    if (u_out != nullptr) store_row_major(D::VecU::Zero(), u_out);
}

/// Why a split-API state cannot be used (checked in this order: NULL, misaligned, never
/// reset), or DPC_OK.
dpc_status_t check_state(const dpc_state_t *state) {
    if (state == nullptr) return DPC_ERR_NULL_POINTER;
    if (misaligned(state)) return DPC_ERR_MISALIGNED;
    if (storage_of(state)->magic != kStateMagic) return DPC_ERR_NOT_INITIALIZED;
    return DPC_OK;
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

dpc_status_t dpc_step(dpc_t *self, const float x[6], const float x_ref[6], const float u_ff[3], float u_out[3]) {
    const Lookup found = look_up(self);
    Ctl *ctl = mutable_controller(self, found);
    if (ctl == nullptr) {
        clear_command(u_out);
        return found.why;
    }
    return checked_step(ctl->constants(), x, x_ref, u_ff, u_out, [ctl](const auto &xm, const auto &rm, const D::VecU *ff, D::VecU &u) {
        return ctl->step(xm, rm, ff, u);
    });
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
    const dpc::Status s = ctl->step_dropout(Eigen::Map<const D::VecX>(x_ref), u_ff != nullptr ? &ff : nullptr, u);
    store_row_major(u, u_out);
    return to_c(s);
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
    return checked_step(c, x, x_ref, u_ff, u_out, [&c, &s](const auto &xm, const auto &rm, const D::VecU *ff, D::VecU &u) {
        return Ctl::step_state(c, s, xm, rm, ff, u);
    });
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
