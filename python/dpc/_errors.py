"""The exceptions of the dpc package: one class per status of the C API (dpc_status.h)."""


class Error(Exception):
    """A call the C API rejected.

    status:   the dpc_status_t code (negative)
    sentence: dpc_status_str(status)
    u:        for a rejected step, the safe command the C API wrote (numpy float32 (3,)); else None
    """

    def __init__(self, message, status, sentence, u=None):
        super().__init__(message)
        self.status = status
        self.sentence = sentence
        self.u = u


class StudyError(ValueError):
    """A study file or dict that the study reader refuses; the message is dpc_sim --config's."""


class DesignError(ValueError):
    """A design file that dpc_design refuses, or a design it cannot make; dpc_design's message."""


# DPC_ERR_<NAME> = code -> <Name>Error, a subclass of Error.
_STATUS_NAMES = {
    -1: "NULL_POINTER", -2: "NOT_INITIALIZED", -3: "SAMPLE_PERIOD", -4: "DELAY_RANGE",
    -5: "DELAY_NOT_WHOLE", -6: "ORDER_RANGE", -7: "OMEGA0", -8: "MODE", -9: "NONFINITE_CONFIG",
    -10: "INPUT_LIMITS", -11: "CLOSED_LOOP_UNSTABLE", -12: "OBSERVER_UNSTABLE", -13: "MODEL_PARAMS",
    -14: "PRECOMPUTE_OVERFLOW", -15: "NONFINITE_STATE", -16: "NONFINITE_REFERENCE",
    -17: "NONFINITE_FEEDFORWARD", -18: "STEP_OVERFLOW", -19: "MISALIGNED", -20: "FILTER_POLE",
    -21: "HORIZON_AMPLIFICATION", -22: "DROPOUT_LIMIT", -23: "SWITCH_MODE", -24: "SWITCH_DELAY",
    -25: "SWITCH_SAMPLE_PERIOD", -26: "SWITCH_OVERFLOW",
}


def _class_name(status_name):
    return "".join(word.capitalize() for word in status_name.split("_")) + "Error"


ERROR_CLASSES = {
    code: type(_class_name(name), (Error,), {"__doc__": f"DPC_ERR_{name} ({code})."})
    for code, name in _STATUS_NAMES.items()
}
globals().update({cls.__name__: cls for cls in ERROR_CLASSES.values()})


def error_for(status, sentence, message, u=None):
    """The exception instance for a rejected call (the compiled module raises it)."""
    return ERROR_CLASSES.get(status, Error)(message, status, sentence, u)
