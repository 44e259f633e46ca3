/**
 * \file dpc.h
 * dpc: delay-compensating predictive attitude control for an unmanned helicopter.
 * C99 API over the single-precision core. The firmware contract.
 *
 * Conventions
 *   - Matrices are float arrays in row-major order: A[i*6 + j] is A(i, j).
 *   - SI units; angles in rad. State x = [phi theta psi p q r] (rad, rad/s);
 *     input u = [u1 u2 u3] = [lateral cyclic (rad), longitudinal cyclic (rad), tail thrust (N)].
 *   - Disturbances are in input units (matched: B_d = B).
 *   - No function allocates, blocks, prints or aborts. Every fallible function returns a
 *     dpc_status_t; dpc_status_str() names every value.
 *
 * Real-time class
 *   dpc_step, dpc_step_dropout, dpc_telemetry, dpc_safe_command: real-time, bounded and
 *   data-independent.
 *   dpc_init, dpc_reset, dpc_switch_config, dpc_config_paper, dpc_heli_model, dpc_delay_steps:
 *   init-time.
 *   dpc_status_str, dpc_mode_str, dpc_reference_lead: pure, callable any time.
 *
 * Typical loop (one period T):
 * \code
 *     static dpc_t ctl;                       // static storage, no heap
 *     dpc_config_t cfg; dpc_config_paper(&cfg);
 *     if (dpc_init(&ctl, &cfg) != DPC_OK) { ... }
 *     for (;;) {
 *         read x(k); form x_ref = x_d(k + lead), lead from dpc_reference_lead();
 *         dpc_status_t s = dpc_step(&ctl, x, x_ref, NULL, u);
 *         apply u (also when s != DPC_OK: u then holds the documented safe command);
 *     }
 * \endcode
 */
#ifndef DPC_DPC_H
#define DPC_DPC_H

#include <stddef.h>
#include <stdint.h>

#include "dpc/dpc_build_config.h"
#include "dpc/dpc_status.h" /* dpc_status_t, the result codes */

#ifdef __cplusplus
extern "C" {
#endif

#define DPC_NX 6 /**< state dimension */
#define DPC_NU 3 /**< input dimension */

/** Controller variants (see MODEL.md section 4). */
typedef enum {
    DPC_MODE_PROPOSED = 0,  /**< DOB + disturbance predictor + corrected state prediction */
    DPC_MODE_DOB_HOLD = 1,  /**< DOB estimate held over the delay horizon */
    DPC_MODE_CORRECTED = 2, /**< prediction corrected by its own past error, no disturbance term */
    DPC_MODE_CLASSIC = 3,   /**< plain delay-horizon prediction, eq. (5) without disturbance */
    DPC_MODE_NONE = 4       /**< no prediction (diverges with the paper's 0.3 s delay) */
} dpc_mode_t;


/** A fixed sentence for every status; "unknown status code" for other values. Never NULL. */
const char *dpc_status_str(dpc_status_t status);

/** "proposed", "dob-hold", "corrected", "classic", "none"; "unknown" for other values. */
const char *dpc_mode_str(dpc_mode_t mode);

/** Controller configuration. The caller owns it; dpc_init copies what it needs. */
typedef struct {
    float T;                 /**< [s] sample period, > 0 */
    uint16_t delay_steps;    /**< [samples] input delay h, 1 <= h <= DPC_MAX_DELAY */
    float A[36];             /**< discrete state matrix, row-major 6x6 */
    float B[18];             /**< discrete input matrix, row-major 6x3 (B_d = B) */
    float K[18];             /**< feedback gain, row-major 3x6: u = -K (chi - x_ref); A - B K Schur */
    float L[18];             /**< observer gain, row-major 3x6; I - L B Schur */
    float Md[3];             /**< [input units] known constant disturbance (trim) M_d */
    uint8_t predictor_order; /**< r, 0 <= r <= DPC_MAX_ORDER; also r <= h - 2 in PROPOSED */
    float omega0;            /**< [rad/s] predictor pole, 0 < omega0 T < 2 */
    dpc_mode_t mode;         /**< which controller runs (see dpc_mode_t) */
    float u_min[3]; /**< [input units] lower limits on u (trim included); -INFINITY for none */
    float u_max[3]; /**< [input units] upper limits on u; +INFINITY for none */
    float filter_pole; /**< [-] pole p of the robustness filter on the prediction correction (our
                            extension, not the paper's), 0 <= p < 1: chi = xp + e_f with
                            e_f(k) = p e_f(k-1) + (1 - p) (x(k) - xp(k-h)) in PROPOSED and
                            CORRECTED. 0: the paper's unfiltered correction */
    uint16_t max_dropouts; /**< [samples] how many samples in a row dpc_step_dropout may bridge
                                without a measurement (0: none) */
} dpc_config_t;

/** The paper's Sec. IV configuration (MODEL.md section 5): T = 0.01 s, h = 30, Euler model
 *  of the paper's helicopter with m = 10 kg and C_mr = 3.8 N m as a known trim, Table II's
 *  K and L, r = 2, omega0 = 0.35 rad/s, PROPOSED mode, no saturation, no robustness filter
 *  (filter_pole = 0); dropouts bridged for up to 0.5 s (max_dropouts = 50). NULL: no effect. */
void dpc_config_paper(dpc_config_t *cfg);

/** Helicopter parameters (Table I of the paper plus mass and counter torque). */
typedef struct {
    float Ixx;                /**< [kg m^2] fuselage roll inertia */
    float Iyy;                /**< [kg m^2] fuselage pitch inertia */
    float Izz;                /**< [kg m^2] fuselage yaw inertia */
    float Ixz;                /**< [kg m^2] roll-yaw product of inertia */
    float K_beta;             /**< [N m/rad] hub stiffness */
    float I_beta;             /**< [kg m^2] blade flap inertia */
    float gamma_beta;         /**< [-] Lock number */
    float S_beta;             /**< [-] stiffness number */
    float h_R;                /**< [m] hub height above the centre of gravity */
    float l_T;                /**< [m] tail-rotor arm */
    float n_blades;           /**< [-] number of main-rotor blades, a whole number >= 1 */
    float mass;               /**< [kg] so that the hover thrust is m g */
    float gravity;            /**< [m/s^2] */
    float C_mr;               /**< [N m] main-rotor counter torque */
} dpc_heli_params_t;

/** Table I with m = 10 kg, g = 9.81 m/s^2, C_mr = 3.8 N m. NULL: no effect. */
void dpc_heli_params_paper(dpc_heli_params_t *params);

/** Discrete model x(k+1) = A x(k) + B [u(k-h) + Md + d(k)] for sample period T.
 *  zoh = 0: forward Euler (the paper's); zoh != 0: exact zero-order hold.
 *  Errors: DPC_ERR_NULL_POINTER; DPC_ERR_SAMPLE_PERIOD; DPC_ERR_MODEL_PARAMS (parameters
 *  non-finite or non-physical, or a continuous model or Md that overflows float);
 *  DPC_ERR_PRECOMPUTE_OVERFLOW (the discretization overflows). On error the outputs are
 *  not written; on DPC_OK every output entry is finite. */
dpc_status_t dpc_heli_model(const dpc_heli_params_t *params, float T, int zoh, float A[36], float B[18],
                            float Md[3]);

/** h = delay_s / T, which must be whole within float rounding (1e-9 relative in double).
 *  Errors: DPC_ERR_NULL_POINTER, DPC_ERR_SAMPLE_PERIOD, DPC_ERR_DELAY_RANGE (delay_s <= 0,
 *  not finite, below half a sample, or h > 65535), DPC_ERR_DELAY_NOT_WHOLE; on error
 *  *delay_steps is not written. */
dpc_status_t dpc_delay_steps(float delay_s, float T, uint16_t *delay_steps);

/** [samples] How far ahead of the current sample k the reference passed to dpc_step must
 *  be: x_ref = x_d(k + lead). lead = h (delay_steps) in every predicting mode, 0 in
 *  DPC_MODE_NONE. The one home of this rule: loops should not write it themselves.
 *  Errors: DPC_ERR_NULL_POINTER, DPC_ERR_MODE (not a dpc_mode_t value); on error
 *  *lead_steps is not written. */
dpc_status_t dpc_reference_lead(dpc_mode_t mode, uint16_t delay_steps, uint16_t *lead_steps);

/** \def DPC_STORAGE_BYTES
 *  Bytes of opaque storage for one controller at the built capacity, a multiple of 16:
 *  per delay sample 48 B (three histories), plus 72 B for the A^i B table in the direct
 *  horizon build; 32 B per predictor term (two state buffers and two coefficient vectors);
 *  and the fixed part (which holds the histories' spare slot). The library checks at compile time that the controller fits with
 *  < 256 B to spare. */
#if DPC_HORIZON_DIRECT
#define DPC_STORAGE_BYTES ((120u * DPC_MAX_DELAY + 32u * (DPC_MAX_ORDER + 1u) + 1256u + 15u) / 16u * 16u)
#else
#define DPC_STORAGE_BYTES ((48u * DPC_MAX_DELAY + 32u * (DPC_MAX_ORDER + 1u) + 1380u + 15u) / 16u * 16u)
#endif

/** Every function taking a dpc_t checks that it sits on this boundary (DPC_ERR_MISALIGNED
 *  otherwise). A dpc_t object has it; a dpc_t pointer cast from a byte buffer may not. */
#define DPC_STORAGE_ALIGNMENT 16u
/** \def DPC_STORAGE_ALIGN
 *  The attribute that puts dpc_t on DPC_STORAGE_ALIGNMENT, for the compiler at hand. */
#if defined(__GNUC__) || defined(__clang__)
#define DPC_STORAGE_ALIGN __attribute__((aligned(16)))
#elif defined(__cplusplus) && __cplusplus >= 201103L
#define DPC_STORAGE_ALIGN alignas(16)
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L
#define DPC_STORAGE_ALIGN _Alignas(16)
#elif defined(_MSC_VER)
#define DPC_STORAGE_ALIGN __declspec(align(16))
#else
#define DPC_STORAGE_ALIGN /* unknown compiler: place dpc_t on a 16-byte boundary yourself */
#endif

/** One controller: configuration-derived constants and state. A complete type of fixed
 *  size, meant for static storage; its contents are private. */
typedef struct {
    DPC_STORAGE_ALIGN unsigned char opaque[DPC_STORAGE_BYTES]; /**< private: the controller's constants and state */
} dpc_t;

/** sizeof the controller object inside dpc_t (<= DPC_STORAGE_BYTES). */
size_t dpc_storage_size(void);

/** Validates *cfg in full, then sets the controller up and resets it (u(j) = -Md for j < 0).
 *  On any error the storage is left exactly as it was: a controller that was running keeps
 *  its previous configuration and state; fresh storage stays uninitialized.
 *  Errors, the first that applies in this order: DPC_ERR_NULL_POINTER, _MISALIGNED, _SAMPLE_PERIOD,
 *  _DELAY_RANGE, _MODE, _ORDER_RANGE, _OMEGA0, _FILTER_POLE, _NONFINITE_CONFIG, _INPUT_LIMITS,
 *  _CLOSED_LOOP_UNSTABLE, _OBSERVER_UNSTABLE, _PRECOMPUTE_OVERFLOW (A^h, any A^i B, their
 *  sum, the predictor coefficients, or the observer's L(A - I) and L B overflow float),
 *  _HORIZON_AMPLIFICATION (constant-time build, every mode but NONE). */
dpc_status_t dpc_init(dpc_t *self, const dpc_config_t *cfg);

/** Back to sample 0 with the same configuration. NULL, misaligned or uninitialized: no effect. */
void dpc_reset(dpc_t *self);

/** One control period at sample k.
 *    x      x(k), the measured state.
 *    x_ref  x_d(k + lead), the desired state lead = dpc_reference_lead() samples ahead:
 *           x_d(k+h), or x_d(k) in DPC_MODE_NONE.
 *    u_ff   optional feedforward added before saturation (NULL for none).
 *    u_out  the command to apply now, trim included.
 *  On DPC_OK the controller has advanced one sample. On any error it has NOT advanced:
 *  a step rejected for its arguments (NULL, NaN/Inf) writes no byte of *self, and one
 *  rejected for DPC_ERR_STEP_OVERFLOW writes only scratch space, so that every later step
 *  computes bit for bit what it would have without the rejected call. u_out, if not
 *  NULL, holds the safe command:
 *    - DPC_ERR_NULL_POINTER (self, x or x_ref NULL) with self initialized, and
 *      DPC_ERR_NONFINITE_STATE, _REFERENCE, _FEEDFORWARD, DPC_ERR_STEP_OVERFLOW:
 *      the trim hold -Md clamped to [u_min, u_max] (zero net moment as modelled);
 *    - self NULL, DPC_ERR_MISALIGNED or DPC_ERR_NOT_INITIALIZED: zeros.
 *  After a rejected step the input history no longer matches what the plant receives if
 *  the safe command is applied; call dpc_reset() before resuming closed-loop control. */
dpc_status_t dpc_step(dpc_t *self, const float x[6], const float x_ref[6], const float u_ff[3], float u_out[3]);

/** One control period at sample k without a measurement of x(k) (a dropped sensor
 *  sample): the controller bridges it with its own model. The state it uses is the one-step
 *  model prediction from the state the last accepted step used (measured or bridged):
 *      x^(k) = A x_used(k-1) + B [u(k-1-h) + Md + dhat(k-1)],
 *  with the input that acted on the plant then and the disturbance estimate it held; the
 *  rest is dpc_step on x^(k). Run on x^(k), the observer holds dhat(k) = dhat(k-1) exactly
 *  over the gap; the first measured sample afterwards moves dhat by L (x(k) - x^(k)), the
 *  whole gap's model error, which decays as the observer's error dynamics I - L B.
 *    x_ref, u_ff, u_out  as dpc_step.
 *  At most cfg.max_dropouts samples in a row are bridged. Past that limit, or before the
 *  first measured dpc_step since dpc_init or dpc_reset, it returns DPC_ERR_DROPOUT_LIMIT
 *  with the safe command and changes nothing; the next dpc_step with a measurement resumes
 *  normally (no dpc_reset needed). NULL pointers, misalignment, NaN/Inf in x_ref or u_ff and
 *  overflow are rejected as by dpc_step, with the same statuses and the same guarantees. */
dpc_status_t dpc_step_dropout(dpc_t *self, const float x_ref[6], const float u_ff[3], float u_out[3]);

/** What the last accepted step computed (zeros before the first). */
typedef struct {
    float dhat[3];  /**< [input units] disturbance estimate dhat(k) */
    float dpred[3]; /**< [input units] Dhat(k) as used by the mode: prediction dhat(k+h|k) in
                         PROPOSED, dhat(k) in DOB_HOLD, 0 otherwise */
    float chi[6];   /**< [rad, rad/s] state the feedback acted on */
    float xp[6];    /**< [rad, rad/s] prediction xp(k) of x(k+h); 0 in DPC_MODE_NONE */
    float u[3];     /**< [input units] command u(k), trim included */
    uint32_t steps; /**< accepted steps since init or reset (saturates at UINT32_MAX) */
    uint32_t dropouts; /**< consecutive samples bridged by dpc_step_dropout up to the last accepted step (0 after a
                            measured one) */
} dpc_telemetry_t;

/** Errors: DPC_ERR_NULL_POINTER, DPC_ERR_MISALIGNED, DPC_ERR_NOT_INITIALIZED; on each, *out
 *  (if not NULL) is zeroed. */
dpc_status_t dpc_telemetry(const dpc_t *self, dpc_telemetry_t *out);

/** The command a rejected step returns (see dpc_step). Errors: DPC_ERR_NULL_POINTER,
 *  DPC_ERR_MISALIGNED, DPC_ERR_NOT_INITIALIZED; on each, u_out (if not NULL) is zeroed. */
dpc_status_t dpc_safe_command(const dpc_t *self, float u_out[3]);

/* ----- The split API: constants (flash) and state (RAM) -------------------------------
 * The same controller as dpc_t, in two objects: what never changes after init
 * (dpc_constants_t: gains, model, A^h and the horizon constants, predictor and observer
 * coefficients; read-only to a step, so it may be placed in flash once filled, or copied
 * there from RAM) and what a step advances (dpc_state_t: histories, estimator states,
 * telemetry). Several states may share one constants object. A state must be reset with
 * the constants it is stepped with. Same statuses, guarantees and real-time class as
 * dpc_init / dpc_reset / dpc_step. */

/** \def DPC_CONSTANTS_BYTES
 *  Bytes of dpc_constants_t at the built capacity, a multiple of 16: the fixed part, 8 B per
 *  predictor term and, in the direct horizon build only, 72 B per delay sample. */
/** \def DPC_STATE_BYTES
 *  Bytes of dpc_state_t at the built capacity, a multiple of 16: 48 B per delay sample
 *  (three histories), 24 B per predictor term and the fixed part (with the histories'
 *  spare slot). */
#if DPC_HORIZON_DIRECT
#define DPC_CONSTANTS_BYTES ((72u * DPC_MAX_DELAY + 8u * (DPC_MAX_ORDER + 1u) + 812u + 15u) / 16u * 16u)
#define DPC_STATE_BYTES ((48u * DPC_MAX_DELAY + 24u * (DPC_MAX_ORDER + 1u) + 416u + 15u) / 16u * 16u)
#else
#define DPC_CONSTANTS_BYTES ((8u * (DPC_MAX_ORDER + 1u) + 884u + 15u) / 16u * 16u)
#define DPC_STATE_BYTES ((48u * DPC_MAX_DELAY + 24u * (DPC_MAX_ORDER + 1u) + 512u + 15u) / 16u * 16u)
#endif

/** The constants of one controller: opaque, filled by dpc_constants_init, then read-only. */
typedef struct {
    DPC_STORAGE_ALIGN unsigned char opaque[DPC_CONSTANTS_BYTES]; /**< private */
} dpc_constants_t;

/** The state of one controller: opaque, set by dpc_state_reset, advanced by dpc_state_step. */
typedef struct {
    DPC_STORAGE_ALIGN unsigned char opaque[DPC_STATE_BYTES]; /**< private */
} dpc_state_t;

/** As dpc_init for the constants alone: validates *cfg in full (same errors, same order), then
 *  fills *constants. On error *constants is left as it was. Init-time. */
dpc_status_t dpc_constants_init(dpc_constants_t *constants, const dpc_config_t *cfg);

/** Sample 0 for *state with these constants (as dpc_reset). Errors: DPC_ERR_NULL_POINTER,
 *  DPC_ERR_MISALIGNED (either pointer), DPC_ERR_NOT_INITIALIZED (constants never
 *  initialized); on error *state is not written. Init-time. */
dpc_status_t dpc_state_reset(dpc_state_t *state, const dpc_constants_t *constants);

/** As dpc_step, on (constants, state): the same statuses, safe commands and guarantees
 *  (a rejected step writes no byte of *state but scratch, never *constants).
 *  DPC_ERR_NOT_INITIALIZED also when *state was never reset. Real-time. */
dpc_status_t dpc_state_step(const dpc_constants_t *constants, dpc_state_t *state, const float x[6],
                            const float x_ref[6], const float u_ff[3], float u_out[3]);

/** As dpc_telemetry, for a state. */
dpc_status_t dpc_state_telemetry(const dpc_state_t *state, dpc_telemetry_t *out);

/* ----- Switching designs without a bump ------------------------------------------------ */

/** Changes a running controller's design, from its next step on: gains, observer, predictor
 *  (order and omega0), robustness filter, model (A, B, Md), limits and max_dropouts, while
 *  keeping what the plant is still responding to: the commands actually sent, the state
 *  used last and the predictions. What the new design needs from the past is re-formed from
 *  them: the input histories under the new trim, the horizon sum under the new A and B, the
 *  observer so that its estimate dhat continues, the predictor's estimates truncated to the
 *  new order, and the filter from the correction last applied (so p = 0 -> p > 0 does not
 *  jump). And the command is handed over: the next step's command is the last one sent,
 *  u(k-1), the new design's law plus the offset u(k-1) - law, and that offset then decays by
 *  h / (h + 1) per step, so that the new design takes over within about the delay without a
 *  jump (docs/switching.md).
 *  mode, delay_steps and T must stay: the delay is the plant's and does not change with a
 *  payload or a gain; a new mode or loop rate is a new controller (dpc_init).
 *  Init-time, not for every period: O(DPC_MAX_DELAY + h) vector operations and a
 *  dpc_constants_t-sized temporary on the stack (figures in docs/switching.md).
 *  Errors, the first that applies: DPC_ERR_NULL_POINTER, _MISALIGNED, _NOT_INITIALIZED, every
 *  error of dpc_init for *next (same order), DPC_ERR_SWITCH_MODE, _SWITCH_DELAY,
 *  _SWITCH_SAMPLE_PERIOD, _SWITCH_OVERFLOW (a re-formed value not finite). On any error no
 *  byte of *ctrl changes. Before the first step since dpc_init or dpc_reset it is dpc_init
 *  with *next. */
dpc_status_t dpc_switch_config(dpc_t *ctrl, const dpc_config_t *next);

/** As dpc_switch_config for the split API: *state, stepped so far with *from, re-formed to be
 *  stepped with *to from now on (both constants filled by dpc_constants_init, e.g. two
 *  precomputed designs in flash; neither is written). Errors: DPC_ERR_NULL_POINTER,
 *  _MISALIGNED, _NOT_INITIALIZED (either constants, or the state never reset), then
 *  _SWITCH_MODE, _SWITCH_DELAY, _SWITCH_SAMPLE_PERIOD, _SWITCH_OVERFLOW; on error *state is
 *  unchanged. Init-time. */
dpc_status_t dpc_state_switch(dpc_state_t *state, const dpc_constants_t *from, const dpc_constants_t *to);

#ifdef __cplusplus
}
#endif

#endif /* DPC_DPC_H */
