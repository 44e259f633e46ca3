/**
 * \file dpc_status.h
 * The result codes of the C API, the one table of them: the C++ core's dpc::Status takes
 * its values from here (status.hpp), and dpc_status_str() gives every one a sentence.
 * Included by dpc.h.
 */
#ifndef DPC_STATUS_H
#define DPC_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/** Result codes. DPC_OK is 0; every error is negative and names one cause. */
typedef enum {
    DPC_OK = 0,
    DPC_ERR_NULL_POINTER = -1,           /**< a required pointer argument is NULL */
    DPC_ERR_NOT_INITIALIZED = -2,        /**< dpc_init never succeeded on this storage */
    DPC_ERR_SAMPLE_PERIOD = -3,          /**< T not finite or T <= 0 */
    DPC_ERR_DELAY_RANGE = -4,            /**< delay_steps == 0 or > DPC_MAX_DELAY (or delay <= 0 s) */
    DPC_ERR_DELAY_NOT_WHOLE = -5,        /**< dpc_delay_steps: h_c / T is not a whole number */
    DPC_ERR_ORDER_RANGE = -6,            /**< predictor_order > DPC_MAX_ORDER, or > delay_steps - 2 in PROPOSED */
    DPC_ERR_OMEGA0 = -7,                 /**< omega0 not finite, <= 0, or omega0 * T >= 2 */
    DPC_ERR_MODE = -8,                   /**< mode is not a dpc_mode_t value */
    DPC_ERR_NONFINITE_CONFIG = -9,       /**< NaN/Inf in A, B, K, L or Md */
    DPC_ERR_INPUT_LIMITS = -10,          /**< u_min > u_max, NaN limit, u_min = +Inf or u_max = -Inf */
    DPC_ERR_CLOSED_LOOP_UNSTABLE = -11,  /**< A - B K is not Schur stable */
    DPC_ERR_OBSERVER_UNSTABLE = -12,     /**< I - L B is not Schur stable */
    DPC_ERR_MODEL_PARAMS = -13,          /**< dpc_heli_model: non-finite or non-physical parameters */
    DPC_ERR_PRECOMPUTE_OVERFLOW = -14,   /**< A^h or some A^i B overflows float */
    DPC_ERR_NONFINITE_STATE = -15,       /**< dpc_step: x holds a NaN/Inf */
    DPC_ERR_NONFINITE_REFERENCE = -16,   /**< dpc_step: x_ref holds a NaN/Inf */
    DPC_ERR_NONFINITE_FEEDFORWARD = -17, /**< dpc_step: u_ff holds a NaN/Inf */
    DPC_ERR_STEP_OVERFLOW = -18,         /**< dpc_step: finite inputs but the arithmetic overflowed (the
                                              command before saturation, or a value the step
                                              stores: prediction, observer or predictor state) */
    DPC_ERR_MISALIGNED = -19,            /**< self is not DPC_STORAGE_ALIGNMENT-aligned: a cast buffer, not a
                                              dpc_t object; nothing is read or written through it */
    DPC_ERR_FILTER_POLE = -20,           /**< filter_pole not finite, < 0 or >= 1 */
    DPC_ERR_HORIZON_AMPLIFICATION = -21, /**< constant-time horizon only (the default build): A amplifies
                                              rounding over the horizon by max_{p<=h} ||A^p||_inf > 1000,
                                              more than the constant-time sum may; build with
                                              -DDPC_HORIZON=direct for such a model */
    DPC_ERR_DROPOUT_LIMIT = -22,         /**< dpc_step_dropout: more than max_dropouts samples in a row without a
                                              measurement, or none since dpc_init / dpc_reset */
    DPC_ERR_SWITCH_MODE = -23,           /**< dpc_switch_config: the new configuration has another mode (another
                                              controller structure, not a design switch) */
    DPC_ERR_SWITCH_DELAY = -24,          /**< dpc_switch_config: the new configuration has another delay_steps; the
                                              delay is the plant's and does not change with the design */
    DPC_ERR_SWITCH_SAMPLE_PERIOD = -25,  /**< dpc_switch_config: the new configuration has another T; a new loop
                                              rate is a new controller (dpc_init), not a switch */
    DPC_ERR_SWITCH_OVERFLOW = -26        /**< dpc_switch_config: re-forming the state for the new design gave a
                                              NaN/Inf (the new model or gains on the kept histories) */
} dpc_status_t;

/** The most negative status: the codes are DPC_STATUS_MIN .. DPC_OK, every one in use. */
#define DPC_STATUS_MIN DPC_ERR_SWITCH_OVERFLOW

#ifdef __cplusplus
}
#endif

#endif /* DPC_STATUS_H */
