"""The C API's declarations for ctypes, and the helpers every part of the package shares: the loaded
library, status checking with the library's message, arrays in the C API's layout."""
import ctypes

import numpy as np

from ._library import load_library

# Range policies (splash.h).
RANGE_ERROR, RANGE_WARN_ONCE, RANGE_EXTRAPOLATE = 0, 1, 2
_POLICIES = {"error": RANGE_ERROR, "warn": RANGE_WARN_ONCE, "extrapolate": RANGE_EXTRAPOLATE}
_STATUS_NAMES = {1: "invalid argument", 2: "out of range", 3: "model file", 4: "unknown model",
                 5: "buffer too small", 6: "internal error"}

_lib = load_library()
_double_p = ctypes.POINTER(ctypes.c_double)


class SplashError(ValueError):
    """An error reported by the library: `status` is the C API's code, the message its explanation."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


class _EjectaResult(ctypes.Structure):
    _fields_ = [("n_ej", ctypes.c_double), ("fr_c", ctypes.c_double), ("n0", ctypes.c_double),
                ("fr_star", ctypes.c_double), ("regime", ctypes.c_int32), ("reserved", ctypes.c_int32)]


class _ReboundPair(ctypes.Structure):
    """e and e_z of one impact, in one allocation: the scalar call passes pointers into it."""
    _fields_ = [("e", ctypes.c_double), ("e_z", ctypes.c_double)]


class _UncertaintyBands(ctypes.Structure):
    _fields_ = [(name, ctypes.c_double) for name in ("n_ej", "e", "e_z", "n_ej_mean_sd", "e_mean_sd", "e_z_mean_sd",
                                                     "n_ej_bed_sd", "e_bed_sd", "e_z_bed_sd")]


def _declare(name, *argtypes):
    f = getattr(_lib, name)
    f.argtypes = list(argtypes)
    f.restype = ctypes.c_int32
    return f


_i32p = ctypes.POINTER(ctypes.c_int32)
_vp = ctypes.c_void_p
_last_error = _declare("splash_last_error", ctypes.c_char_p, ctypes.c_int32, _i32p)
_WarningHandler = ctypes.CFUNCTYPE(None, ctypes.c_char_p, ctypes.c_void_p)
_set_warning_handler = _declare("splash_set_warning_handler", _WarningHandler, ctypes.c_void_p)
_model_count = _declare("splash_builtin_model_count", _i32p)
_model_name_at = _declare("splash_builtin_model_name", ctypes.c_int32, ctypes.c_char_p, ctypes.c_int32, _i32p)
_model_open = _declare("splash_model_open", ctypes.c_char_p, ctypes.c_int32, ctypes.POINTER(_vp))
_model_free = _declare("splash_model_free", _vp)
_model_name = _declare("splash_model_name", _vp, ctypes.c_char_p, ctypes.c_int32, _i32p)
_rebound_n = _declare("splash_rebound_mean_n", _vp, ctypes.c_int64, _double_p, _double_p, _double_p)
_ejecta_one = _declare("splash_ejecta_mean", _vp, ctypes.c_double, ctypes.c_double, ctypes.c_double, ctypes.c_double,
                       ctypes.POINTER(_EjectaResult))
_ejecta_n = _declare("splash_ejecta_mean_n", _vp, ctypes.c_int64, _double_p, _double_p, _double_p, _double_p, _double_p)
_has_bands = _declare("splash_model_has_uncertainty_bands", _vp, _i32p)
_bands_at = _declare("splash_uncertainty_bands_at", _vp, ctypes.c_double, ctypes.c_double, ctypes.c_double,
                     ctypes.c_double, ctypes.POINTER(_UncertaintyBands))
_bed_open = _declare("splash_bed_open", _vp, ctypes.c_double, ctypes.c_double, ctypes.POINTER(_vp))
_bed_free = _declare("splash_bed_free", _vp)
_bed_threshold = _declare("splash_bed_threshold", _vp, _double_p)
_bed_ejecta_n = _declare("splash_bed_ejecta_mean_n", _vp, ctypes.c_int64, _double_p, _double_p, _double_p)
_bed_rebound_n = _declare("splash_bed_rebound_mean_n", _vp, ctypes.c_int64, _double_p, _double_p, _double_p, _double_p)
_bed_ejecta_one = _declare("splash_bed_ejecta_mean", _vp, ctypes.c_double, ctypes.c_double, ctypes.POINTER(_EjectaResult))
# Untyped pointers: byref(pair, 8), e_z's address, is then accepted (0.2 us less than two c_doubles).
_bed_rebound_one = _declare("splash_bed_rebound_mean", _vp, ctypes.c_double, ctypes.c_double, ctypes.c_void_p,
                            ctypes.c_void_p)
_froude = _declare("splash_froude_number", ctypes.c_double, ctypes.c_double, ctypes.c_double, _double_p)
_cohesion = _declare("splash_cohesion_number", ctypes.c_double, ctypes.c_double, ctypes.c_double, ctypes.c_double,
                     _double_p)
_lib.splash_version.restype = ctypes.c_char_p
_lib.splash_version.argtypes = []


def _string(getter):
    """Calls a C string getter for the length, then for the text."""
    length = ctypes.c_int32(0)
    getter(None, 0, ctypes.byref(length))
    buf = ctypes.create_string_buffer(length.value + 1)
    getter(buf, length.value + 1, ctypes.byref(length))
    return buf.value.decode()


def _check(status):
    if status != 0:
        message = _string(_last_error) or _STATUS_NAMES.get(status, "error")
        raise SplashError(status, message)


# A Python (or numpy) float or int: an input that takes the scalar path, the per-impact call of a
# host's time step, straight to the C scalar function (about 1.5 us, against 30 us through numpy's
# broadcasting; tests/bench/bench_python.py). Tested inline (isinstance(x, _NUMBER)): a helper
# function's call would cost a third of it.
_NUMBER = (float, int)


def _arrays(*values):
    """Broadcasts the inputs to one shape as contiguous float64 arrays (the C API's layout)."""
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in values))
    return [np.ascontiguousarray(a) for a in arrays]


def _ptr(a):
    return a.ctypes.data_as(_double_p)
