// libdpc's storage (the opaque dpc_t, dpc_constants_t, dpc_state_t) and the checks that
// find a controller in it, shared by the configuration calls (dpc.cpp) and the real-time
// ones (dpc_step.cpp). Internal: not installed, not part of the API.
#pragma once

#include <cstdint>

#include "dpc/c_config.hpp"
#include "dpc/controller.hpp"
#include "dpc/dpc.h"

namespace dpc::c_api {

using Ctl = dpc::Controller<float, DPC_NX, DPC_NU, DPC_MAX_DELAY, DPC_MAX_ORDER>;
using D = Ctl::D;

inline dpc_status_t to_c(dpc::Status s) { return static_cast<dpc_status_t>(static_cast<int>(s)); }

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
inline bool misaligned(const void *p) {
    return reinterpret_cast<std::uintptr_t>(p) % DPC_STORAGE_ALIGNMENT != 0;  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
}

/// The constants behind p, or why there are none (NULL, misaligned, never initialized).
struct ConstantsLookup {
    const Ctl::Constants *constants;
    dpc_status_t why;
};
inline ConstantsLookup look_up(const dpc_constants_t *p) {
    if (p == nullptr) return {nullptr, DPC_ERR_NULL_POINTER};
    if (misaligned(p)) return {nullptr, DPC_ERR_MISALIGNED};
    const auto *s = static_cast<const ConstantsStorage *>(static_cast<const void *>(p->opaque));
    if (s->magic != kInitializedMagic) return {nullptr, DPC_ERR_NOT_INITIALIZED};
    return {&s->constants, DPC_OK};
}
inline StateStorage *storage_of(dpc_state_t *p) { return static_cast<StateStorage *>(static_cast<void *>(p->opaque)); }
inline const StateStorage *storage_of(const dpc_state_t *p) {
    return static_cast<const StateStorage *>(static_cast<const void *>(p->opaque));
}

inline Storage *storage_of(dpc_t *self) { return static_cast<Storage *>(static_cast<void *>(self->opaque)); }
inline const Storage *storage_of(const dpc_t *self) { return static_cast<const Storage *>(static_cast<const void *>(self->opaque)); }

/// The running controller behind self, or why there is none. Checked in this order, so
/// that nothing is read through a NULL or misaligned pointer.
struct Lookup {
    const Ctl *controller;
    dpc_status_t why;  ///< DPC_OK exactly when controller is set
};
inline Lookup look_up(const dpc_t *self) {
    if (self == nullptr) return {nullptr, DPC_ERR_NULL_POINTER};
    if (misaligned(self)) return {nullptr, DPC_ERR_MISALIGNED};
    const Storage *s = storage_of(self);
    if (s->magic != kInitializedMagic) return {nullptr, DPC_ERR_NOT_INITIALIZED};
    return {&s->controller, DPC_OK};
}
inline Ctl *mutable_controller(dpc_t *self, const Lookup &found) {
    return found.controller != nullptr ? &storage_of(self)->controller : nullptr;
}

/// What a call that finds no controller or state writes to its command: zeros, not the safe
/// command, which needs a configuration.
inline void clear_command(float u_out[3]) {
    if (u_out != nullptr) dpc::store_row_major(D::VecU::Zero(), u_out);
}

/// Why a split-API state cannot be used (checked in this order: NULL, misaligned, never
/// reset), or DPC_OK.
inline dpc_status_t check_state(const dpc_state_t *state) {
    if (state == nullptr) return DPC_ERR_NULL_POINTER;
    if (misaligned(state)) return DPC_ERR_MISALIGNED;
    if (storage_of(state)->magic != kStateMagic) return DPC_ERR_NOT_INITIALIZED;
    return DPC_OK;
}

}  // namespace dpc::c_api
