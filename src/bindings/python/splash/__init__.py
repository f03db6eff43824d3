"""Python interface to the splash runtime library: the splash laws of a grain impacting a dry or moist
granular bed (Ralaiarisoa et al., Phys. Rev. E 105, 054902, 2022), evaluated over numpy arrays.

It is ctypes over the library's C API (include/splash/splash.h): the installed libsplash is loaded as
it is, each array call is one call into the library (no Python loop per impact), and the numbers are
the C++ library's to the last bit. Units are the library's (docs/theory.md): Fr = V / sqrt(g d) in
[0, 1e4]; theta in radians from the horizontal, [1e-6, pi/2]; Co = F_c^max / (m g); Omega a mass
fraction in [0, 1). As numpy does, scalars in give a float out, arrays an array of their broadcast shape.

    import numpy as np, splash
    model = splash.Model("ralaiarisoa2022")
    n_ej = model.ejecta(fr=np.array([20.0, 60.0]), theta=np.radians(10), co=100, omega=0.01)
    bed = model.bed(co=100, omega=0.01)
    bed.threshold, bed.ejecta(np.linspace(20, 120, 6), np.radians(10))
    events = bed.sample(np.full(1000, 60.0), np.radians(10), splash.Generator(seed=7))
    events.ejecta_count.mean(), bed.moments(60.0, np.radians(10))["ejecta_count_mean"]

Bad input raises splash.SplashError carrying the library's message (argument, value, valid range).
Documented in docs/hosts/python.md.
"""
import ctypes
import os
import sys
import warnings

import numpy as np

from . import _events
from ._capi import (RANGE_ERROR, RANGE_EXTRAPOLATE, RANGE_WARN_ONCE, SplashError, _POLICIES, _EjectaResult,
                    _WarningHandler, _set_warning_handler,
                    _UncertaintyBands, _arrays, _bands_at, _has_bands,
                    _bed_ejecta_n, _bed_free, _bed_open, _bed_threshold, _check, _cohesion, _ejecta_n, _ejecta_one,
                    _froude, _lib, _model_count, _model_free, _model_name, _model_name_at, _model_open, _ptr,
                    _rebound_n, _string, _vp)
from ._events import Events, Generator, SPEEDS

__all__ = ["Model", "Bed", "Events", "Generator", "SplashError", "SplashRangeWarning", "models", "version", "__version__",
           "froude_number",
           "cohesion_number", "RANGE_ERROR", "RANGE_WARN_ONCE", "RANGE_EXTRAPOLATE", "SPEEDS"]


class SplashRangeWarning(UserWarning):
    """An input outside the model's calibrated range, evaluated anyway (range_policy="warn"); said once
    per model and variable. Filter it with the warnings module, or pass range_policy="error"."""


def _warn_from_library(message, _user_data):
    # Attribute the warning to the first caller outside this package, as warnings does for its own.
    level, frame = 1, sys._getframe(1)
    while frame is not None and frame.f_globals.get("__name__", "").startswith("splash"):
        level, frame = level + 1, frame.f_back
    warnings.warn(message.decode(errors="replace"), SplashRangeWarning, stacklevel=level + 1)


_warning_handler = _WarningHandler(_warn_from_library)  # kept alive: the library holds the pointer
_set_warning_handler(_warning_handler, None)


def _like_inputs(out, *inputs):
    """numpy's convention: scalars in, a float out; arrays in, an array of their broadcast shape."""
    shape = np.broadcast_shapes(*(np.shape(x) for x in inputs))
    return float(out.reshape(-1)[0]) if shape == () else out.reshape(shape)


def _broadcast_dicts(one, *inputs):
    """`one` (a dict of floats for scalar arguments) over the broadcast inputs: a dict of arrays of their
    shape, or the scalar call's dict itself."""
    arrays = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in inputs))
    if arrays[0].shape == ():
        return one(*(float(x) for x in arrays))
    results = [one(*(float(x) for x in point)) for point in zip(*(a.ravel() for a in arrays))]
    return {key: np.array([r[key] for r in results]).reshape(arrays[0].shape) for key in results[0]}


def version():
    """The library's version, e.g. "0.1.0"."""
    return _lib.splash_version().decode()


__version__ = version()  # the loaded library's: the package is a thin layer over it


def models():
    """Names of the models compiled into the library."""
    count = ctypes.c_int32(0)
    _check(_model_count(ctypes.byref(count)))
    return [_string(lambda b, s, n, i=i: _model_name_at(i, b, s, n)) for i in range(count.value)]


def froude_number(speed, diameter, gravity=9.80665):
    """Fr = V / sqrt(g d), from SI values (m/s, m, m/s^2)."""
    out = ctypes.c_double()
    _check(_froude(speed, diameter, gravity, ctypes.byref(out)))
    return out.value


def cohesion_number(surface_tension, density, diameter, gravity=9.80665):
    """Co = 6 Gamma / (rho_p d^2 g), from SI values (N/m, kg/m^3, m, m/s^2)."""
    out = ctypes.c_double()
    _check(_cohesion(surface_tension, density, diameter, gravity, ctypes.byref(out)))
    return out.value


class Model:
    """One parameter set: a built-in name (see models()), a path to a model file, or None for the
    default. range_policy: "error", "warn" (once per variable) or "extrapolate", for inputs outside
    the model's calibrated range (impossible inputs always raise)."""

    def __init__(self, name_or_path=None, range_policy="warn"):
        if range_policy not in _POLICIES:
            raise ValueError(f"range_policy {range_policy!r}: expected one of {', '.join(_POLICIES)}")
        handle = _vp()
        name = None if name_or_path is None else os.fsencode(name_or_path)
        _check(_model_open(name, _POLICIES[range_policy], ctypes.byref(handle)))
        self._handle = handle

    def __del__(self):
        if getattr(self, "_handle", None):
            _model_free(self._handle)
            self._handle = None

    @property
    def name(self):
        return _string(lambda b, s, n: _model_name(self._handle, b, s, n))

    def __repr__(self):
        return f"splash.Model({self.name!r})"

    def rebound(self, theta):
        """Mean restitution coefficients (e, e_z) of Eqs. 8-9 at impact angles theta (radians): floats
        for a scalar, else arrays of theta's shape."""
        (angles,) = _arrays(theta)
        e, e_z = np.empty_like(angles), np.empty_like(angles)
        _check(_rebound_n(self._handle, angles.size, _ptr(angles), _ptr(e), _ptr(e_z)))
        return _like_inputs(e, theta), _like_inputs(e_z, theta)

    def ejecta(self, fr, theta, co=0.0, omega=0.0):
        """Mean number of ejected grains (Eqs. 10-11, 22-30), broadcast over the inputs: a float for
        scalars, else an array of their broadcast shape."""
        if np.ndim(co) == 0 and np.ndim(omega) == 0:
            return self.bed(co, omega).ejecta(fr, theta)  # one bed: its evaluator, the same bits, faster
        a, b, c, d = _arrays(fr, theta, co, omega)
        out = np.empty_like(a)
        _check(_ejecta_n(self._handle, a.size, _ptr(a), _ptr(b), _ptr(c), _ptr(d), _ptr(out)))
        return _like_inputs(out, fr, theta, co, omega)

    def ejecta_detail(self, fr, theta, co=0.0, omega=0.0):
        """One impact: dict of n_ej, fr_c (the bed's threshold), n0 (the slope), fr_star and regime."""
        r = _EjectaResult()
        _check(_ejecta_one(self._handle, float(fr), float(theta), float(co), float(omega), ctypes.byref(r)))
        return {"n_ej": r.n_ej, "fr_c": r.fr_c, "n0": r.n0, "fr_star": r.fr_star,
                "regime": "cohesive" if r.regime == 1 else "cohesionless"}

    @property
    def has_uncertainty_bands(self):
        """Whether the model states its uncertainty bands (a calibration's [uncertainty.band])."""
        flag = ctypes.c_int32()
        _check(_has_bands(self._handle, ctypes.byref(flag)))
        return bool(flag.value)

    def uncertainty_bands(self, fr, theta, co=0.0, omega=0.0):
        """One impact: the means n_ej, e, e_z and their two bands as standard deviations (docs/theory.md,
        "Two bands"): *_mean_sd, how well the mean over bed realisations is known, and *_bed_sd, where
        one realisation's mean (one packing, one wind-tunnel bed) may lie. A dict; raises SplashError
        for a model without bands."""
        r = _UncertaintyBands()
        _check(_bands_at(self._handle, float(fr), float(theta), float(co), float(omega), ctypes.byref(r)))
        return {name: getattr(r, name) for name, _ in _UncertaintyBands._fields_}

    def bed(self, co, omega):
        """The model bound to one bed: what depends on (Co, Omega) alone is computed once."""
        return Bed(self, co, omega)

    @property
    def has_distributions(self):
        """Whether the model can sample events (it has [distributions]) or gives means only."""
        return _events.has_distributions(self._handle)


class Bed:
    """A model bound to a bed of cohesion number co and liquid content omega."""

    def __init__(self, model, co, omega):
        handle = _vp()
        _check(_bed_open(model._handle, float(co), float(omega), ctypes.byref(handle)))
        self._handle = handle
        self._label = f"{model.name!r}, co={float(co):g}, omega={float(omega):g}"

    def __repr__(self):
        return f"splash.Bed({self._label})"

    def __del__(self):
        if getattr(self, "_handle", None):
            _bed_free(self._handle)
            self._handle = None

    @property
    def threshold(self):
        """The bed's threshold Froude number Fr_c."""
        out = ctypes.c_double()
        _check(_bed_threshold(self._handle, ctypes.byref(out)))
        return out.value

    def ejecta(self, fr, theta):
        """Mean number of ejected grains on this bed, broadcast over fr and theta (radians): a float for
        scalars, else an array of their broadcast shape."""
        a, b = _arrays(fr, theta)
        out = np.empty_like(a)
        _check(_bed_ejecta_n(self._handle, a.size, _ptr(a), _ptr(b), _ptr(out)))
        return _like_inputs(out, fr, theta)

    def sample(self, fr, theta, generator):
        """Splash events of impacts fr, theta (radians), broadcast, drawn in order with `generator`
        (a splash.Generator): an Events of flat arrays. The same generator state, the same events."""
        fr, theta = _arrays(fr, theta)
        return _events.sample(self._handle, generator, fr.ravel(), theta.ravel())

    def moments(self, fr, theta):
        """Means and variances of the event of an impact, a dict (docs/distributions.md): rebound
        quantities per rebound, ejection quantities per ejected grain, angles in radians. Each value a
        float for scalar fr, theta, else an array of their broadcast shape."""
        return _broadcast_dicts(lambda f, t: _events.moments(self._handle, f, t), fr, theta)

    def moments_over(self, speeds, a, b, theta):
        """The moments averaged over impacts at angle theta whose Froude numbers follow `speeds`:
        "lognormal" (a, b = mu, sigma of ln Fr), "truncated_normal" (mu, sigma, on Fr >= 0) or
        "exponential" (a = the mean; b ignored). a, b and theta broadcast as in moments()."""
        return _broadcast_dicts(lambda x, y, t: _events.moments_over(self._handle, speeds, x, y, t), a, b, theta)

