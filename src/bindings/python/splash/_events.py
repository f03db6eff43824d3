"""Splash events over the C API: generators, batched sampling into numpy arrays, moments and means."""
from __future__ import annotations

import ctypes

import numpy as np

from ._capi import SplashError, _arrays, _check, _declare, _double_p, _i32p, _lib, _ptr, _vp

_i8p = ctypes.POINTER(ctypes.c_int8)
_i64p = ctypes.POINTER(ctypes.c_int64)
BUFFER_TOO_SMALL = 5

# Distributions of impact Froude numbers (splash.h).
SPEEDS = {"lognormal": 0, "truncated_normal": 1, "exponential": 2}

_MOMENT_FIELDS = ["rebound_probability", "e_mean", "e_var", "rebound_angle_mean", "rebound_angle_var",
                  "rebound_vx_mean", "rebound_vx_var", "rebound_vz_mean", "rebound_vz_var", "ejecta_count_mean",
                  "ejecta_count_var", "ejection_speed_mean", "ejection_speed_var", "ejection_angle_mean",
                  "ejection_angle_var", "ejection_vx_mean", "ejection_vx_var", "ejection_vz_mean", "ejection_vz_var",
                  "ejecta_vz_flux", "energy_ratio", "momentum_in_x", "momentum_in_z", "momentum_out_x",
                  "momentum_out_z"]


class _Moments(ctypes.Structure):
    _fields_ = [(name, ctypes.c_double) for name in _MOMENT_FIELDS]


# splash_means of splash.h, in its order.
_MEAN_FIELDS = ["rebound_probability", "rebound_vx", "rebound_vz", "ejecta_count", "ejecta_vx", "ejecta_vz",
                "rebound_momentum_x", "rebound_momentum_z", "ejecta_momentum_x", "ejecta_momentum_z",
                "rebound_energy", "ejecta_energy", "impact_momentum_x", "impact_momentum_z", "impact_energy"]


class _Means(ctypes.Structure):
    _fields_ = [(name, ctypes.c_double) for name in _MEAN_FIELDS]


_generator_open = _declare("splash_generator_open", ctypes.c_uint64, ctypes.POINTER(_vp))
_generator_free = _declare("splash_generator_free", _vp)
_generator_split = _declare("splash_generator_split", _vp, ctypes.POINTER(_vp))
_has_distributions = _declare("splash_model_has_distributions", _vp, _i32p)
_sample_n = _declare("splash_bed_sample_n", _vp, _vp, ctypes.c_int64, _double_p, _double_p, _i8p, _double_p, _double_p,
                     _i32p, _i8p, ctypes.c_int64, _double_p, _double_p, _i64p)
_moments = _declare("splash_bed_moments", _vp, ctypes.c_double, ctypes.c_double, ctypes.POINTER(_Moments))
_moments_over = _declare("splash_bed_moments_over", _vp, ctypes.c_int32, ctypes.c_double, ctypes.c_double,
                         ctypes.c_double, ctypes.POINTER(_Moments))
_means_n = _declare("splash_bed_means_n", _vp, ctypes.c_int64, _double_p, _double_p, ctypes.POINTER(_Means))
_table_open = _declare("splash_means_table_open", _vp, ctypes.c_double, ctypes.c_double, ctypes.c_int64, ctypes.c_double,
                       ctypes.c_double, ctypes.c_int64, ctypes.POINTER(_vp))
_table_free = _declare("splash_means_table_free", _vp)
_table_at_n = _declare("splash_means_table_at_n", _vp, ctypes.c_int64, _double_p, _double_p, ctypes.POINTER(_Means))
_means_over = _declare("splash_bed_means_over", _vp, ctypes.c_int32, ctypes.c_double, ctypes.c_double,
                       ctypes.c_double, ctypes.POINTER(_Means))


class Generator:
    """The library's random generator (xoshiro256**, seeded by splitmix64).

    Parameters
    ----------
    seed : int, optional
        Any integer; it is taken modulo 2^64. The same seed gives the same events wherever libm gives
        the same values (checked on glibc).

    Notes
    -----
    Not thread-safe: give each thread its own (different seeds, or :meth:`split`).
    """

    def __init__(self, seed: int = 1, _handle=None) -> None:
        if _handle is None:
            _handle = _vp()
            _check(_generator_open(int(seed) & 0xFFFFFFFFFFFFFFFF, ctypes.byref(_handle)))
        self._handle = _handle

    def __del__(self) -> None:
        if getattr(self, "_handle", None):
            _generator_free(self._handle)
            self._handle = None

    def split(self) -> "Generator":
        """A generator for another, independent stream, seeded from this one's next draw."""
        handle = _vp()
        _check(_generator_split(self._handle, ctypes.byref(handle)))
        return Generator(_handle=handle)


class Events:
    """Splash events in flat arrays (made by :meth:`Bed.sample`).

    Velocities are in units of sqrt(g d), x along the impact's horizontal motion, z up.

    Attributes
    ----------
    rebound : ndarray of bool
        Per event: whether the impacting grain rebounds.
    rebound_vx, rebound_vz : ndarray of float
        Per event: its rebound velocity (0 without a rebound).
    ejecta_count : ndarray of int32
        Per event: the number of ejected grains.
    energy_limited : ndarray of bool
        Per event: whether the energy bound changed the event.
    ejecta_vx, ejecta_vz : ndarray of float
        Per ejected grain: its velocity.
    event : ndarray of int
        Per ejected grain: the index of its event.
    """

    def __init__(self, rebound: np.ndarray, rebound_vx: np.ndarray, rebound_vz: np.ndarray, ejecta_count: np.ndarray,
                 energy_limited: np.ndarray, ejecta_vx: np.ndarray, ejecta_vz: np.ndarray) -> None:
        self.rebound = rebound
        self.rebound_vx = rebound_vx
        self.rebound_vz = rebound_vz
        self.ejecta_count = ejecta_count
        self.energy_limited = energy_limited
        self.ejecta_vx = ejecta_vx
        self.ejecta_vz = ejecta_vz
        self.event = np.repeat(np.arange(ejecta_count.size), ejecta_count)

    def __len__(self) -> int:
        return self.rebound.size

    def __repr__(self) -> str:
        return f"splash.Events({len(self)} events, {self.ejecta_vx.size} ejected grains)"


def has_distributions(model_handle):
    flag = ctypes.c_int32(0)
    _check(_has_distributions(model_handle, ctypes.byref(flag)))
    return flag.value == 1


def sample(bed_handle, generator, fr, theta):
    if not isinstance(generator, Generator):
        raise TypeError("generator must be a splash.Generator")
    n = fr.size
    rebound, limited = np.empty(n, np.int8), np.empty(n, np.int8)
    vx, vz, count = np.empty(n), np.empty(n), np.empty(n, np.int32)
    total = ctypes.c_int64(0)
    capacity = 8 * n + 16
    for _ in range(2):  # a second try with the size the first reported: the generator did not move
        ex, ez = np.empty(capacity), np.empty(capacity)
        status = _sample_n(bed_handle, generator._handle, n, _ptr(fr), _ptr(theta), rebound.ctypes.data_as(_i8p),
                           _ptr(vx), _ptr(vz), count.ctypes.data_as(_i32p), limited.ctypes.data_as(_i8p), capacity,
                           _ptr(ex), _ptr(ez), ctypes.byref(total))
        if status != BUFFER_TOO_SMALL:
            break
        capacity = total.value
    _check(status)
    t = total.value
    return Events(rebound.astype(bool), vx, vz, count, limited.astype(bool), ex[:t].copy(), ez[:t].copy())


def _as_dict(m):
    return {name: getattr(m, name) for name in _MOMENT_FIELDS}


def moments(bed_handle, fr, theta):
    m = _Moments()
    _check(_moments(bed_handle, fr, theta, ctypes.byref(m)))
    return _as_dict(m)


def _speeds_family(speeds):
    if speeds not in SPEEDS:
        raise SplashError(1, f"speeds {speeds!r}: expected one of {', '.join(SPEEDS)}")
    return SPEEDS[speeds]


def moments_over(bed_handle, speeds, a, b, theta):
    m = _Moments()
    _check(_moments_over(bed_handle, _speeds_family(speeds), a, b, theta, ctypes.byref(m)))
    return _as_dict(m)


def _means_rows(call, handle, fr, theta):
    """`call` (splash_bed_means_n or splash_means_table_at_n) on flat float64 arrays fr, theta: one call
    into the library, an (n, 15) array of doubles that splash_means rows fill in place."""
    out = np.empty((fr.size, len(_MEAN_FIELDS)))
    _check(call(handle, fr.size, _ptr(fr), _ptr(theta), out.ctypes.data_as(ctypes.POINTER(_Means))))
    return out


def means(bed_handle, fr, theta):
    return _means_rows(_means_n, bed_handle, fr, theta)


def means_dict(rows, shape):
    """The rows of _means_rows as a dict of the fields: floats for a scalar shape, else arrays."""
    if shape == ():
        return {name: float(rows[0, k]) for k, name in enumerate(_MEAN_FIELDS)}
    return {name: rows[:, k].reshape(shape) for k, name in enumerate(_MEAN_FIELDS)}


class MeansTable:
    """:meth:`Bed.means` tabulated on one bed over a grid uniform in Fr and theta, interpolated
    bilinearly: for a continuum code's per-cell lookup (about 40 ns a point in the library, arrays in
    one call), where Bed.means costs 35 us a point (docs/distributions.md, "Means for continuum codes").

    Parameters
    ----------
    bed : Bed
        The bed (its model must have ``[distributions]``).
    fr_min, fr_max : float
        The Froude numbers the table covers, 0 <= fr_min < fr_max <= 1e4.
    fr_points : int
        Nodes in Fr, >= 2 (64 over Fr 10 to 120 interpolates every shipped model within 0.3 % of each
        field's scale, with 32 in theta over 5 to 85 deg).
    theta_min, theta_max : float
        The angles it covers, radians, in [1e-6, pi/2].
    theta_points : int
        Nodes in theta, >= 2.

    Notes
    -----
    Building it costs fr_points * theta_points calls of Bed.means (a 64 x 32 table on dem2d-moist: 0.11 s).
    """

    def __init__(self, bed, fr_min: float, fr_max: float, fr_points: int, theta_min: float, theta_max: float,
                 theta_points: int) -> None:
        handle = _vp()
        _check(_table_open(bed._handle, fr_min, fr_max, int(fr_points), theta_min, theta_max, int(theta_points),
                           ctypes.byref(handle)))
        self._handle = handle

    def __del__(self) -> None:
        if getattr(self, "_handle", None):
            _table_free(self._handle)
            self._handle = None

    def __call__(self, fr, theta):
        """The interpolated means at (fr, theta), broadcast: a dict as :meth:`Bed.means` gives. Raises
        SplashError for a point outside the table (naming it, and its flat index for arrays)."""
        shape = np.broadcast(np.asarray(fr), np.asarray(theta)).shape
        a, b = _arrays(fr, theta)
        return means_dict(_means_rows(_table_at_n, self._handle, a.ravel(), b.ravel()), shape)


def means_over(bed_handle, speeds, a, b, theta):
    m = _Means()
    _check(_means_over(bed_handle, _speeds_family(speeds), a, b, theta, ctypes.byref(m)))
    return {name: getattr(m, name) for name in _MEAN_FIELDS}
