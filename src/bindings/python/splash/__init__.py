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
Documented in docs/hosts/python.md; the docstrings follow numpydoc, the signatures carry type hints
(the package is typed: py.typed).
"""
from __future__ import annotations

import ctypes
import os
import sys
import warnings
from typing import Dict, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import _events
from ._capi import (RANGE_ERROR, RANGE_EXTRAPOLATE, RANGE_WARN_ONCE, SplashError, _POLICIES, _EjectaResult,
                    _WarningHandler, _set_warning_handler,
                    _UncertaintyBands, _arrays, _bands_at, _has_bands,
                    _bed_ejecta_n, _bed_ejecta_one, _bed_free, _bed_rebound_n, _bed_rebound_one, _bed_open,
                    _bed_threshold, _check, _cohesion, _ejecta_n, _ejecta_one, _NUMBER, _ReboundPair,
                    _froude, _lib, _model_count, _model_free, _model_name, _model_name_at, _model_open, _ptr,
                    _rebound_n, _string, _vp)
from ._events import Events, Generator, MeansTable, SPEEDS

__all__ = ["Model", "Bed", "Events", "Generator", "MeansTable", "SplashError", "SplashRangeWarning", "models", "version", "__version__",
           "froude_number",
           "cohesion_number", "RANGE_ERROR", "RANGE_WARN_ONCE", "RANGE_EXTRAPOLATE", "SPEEDS"]


FloatOrArray = Union[float, np.ndarray]
"""A float for scalar inputs, else an array of the inputs' broadcast shape."""
MomentsDict = Dict[str, FloatOrArray]
_byref = ctypes.byref  # the scalar paths' one global lookup instead of two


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


def _like_inputs(out: np.ndarray, *inputs: npt.ArrayLike) -> FloatOrArray:
    """numpy's convention: scalars in, a float out; arrays in, an array of their broadcast shape."""
    shape = np.broadcast_shapes(*(np.shape(x) for x in inputs))
    return float(out.reshape(-1)[0]) if shape == () else out.reshape(shape)


def _broadcast_dicts(one, *inputs: npt.ArrayLike) -> dict:
    """`one` (a dict of floats for scalar arguments) over the broadcast inputs: a dict of arrays of their
    shape, or the scalar call's dict itself."""
    arrays = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in inputs))
    if arrays[0].shape == ():
        return one(*(float(x) for x in arrays))
    results = [one(*(float(x) for x in point)) for point in zip(*(a.ravel() for a in arrays))]
    return {key: np.array([r[key] for r in results]).reshape(arrays[0].shape) for key in results[0]}


def version() -> str:
    """The loaded library's version.

    Returns
    -------
    str
        Major, minor and patch, e.g. ``"0.1.0"``.
    """
    return _lib.splash_version().decode()


__version__ = version()  # the loaded library's: the package is a thin layer over it


def models() -> list:
    """The names of the models compiled into the library.

    Returns
    -------
    list of str
        E.g. ``['beladjine2007', 'dem2d-dry', 'dem2d-moist', 'kok2009', 'ralaiarisoa2022']``.
    """
    count = ctypes.c_int32(0)
    _check(_model_count(ctypes.byref(count)))
    return [_string(lambda b, s, n, i=i: _model_name_at(i, b, s, n)) for i in range(count.value)]


def froude_number(speed: float, diameter: float, gravity: float = 9.80665) -> float:
    """The impact Froude number from SI values.

    Parameters
    ----------
    speed : float
        Impact speed V, m/s, >= 0.
    diameter : float
        Mean grain diameter d, m, > 0.
    gravity : float, optional
        Gravitational acceleration g, m/s^2, > 0 (default: standard gravity).

    Returns
    -------
    float
        Fr = V / sqrt(g d), dimensionless.

    Raises
    ------
    SplashError
        For a negative speed, a diameter or gravity <= 0, or a value that is not finite.
    """
    out = ctypes.c_double()
    _check(_froude(speed, diameter, gravity, ctypes.byref(out)))
    return out.value


def cohesion_number(surface_tension: float, density: float, diameter: float, gravity: float = 9.80665) -> float:
    """The cohesion number of Eq. 6 from SI values.

    Parameters
    ----------
    surface_tension : float
        Surface tension Gamma of the liquid, N/m, >= 0 (0.072 for water).
    density : float
        Grain density rho_p, kg/m^3, > 0 (2650 for quartz).
    diameter : float
        Mean grain diameter d, m, > 0.
    gravity : float, optional
        Gravitational acceleration g, m/s^2, > 0.

    Returns
    -------
    float
        Co = 6 Gamma / (rho_p d^2 g), dimensionless.

    Raises
    ------
    SplashError
        For a value out of its range or not finite.
    """
    out = ctypes.c_double()
    _check(_cohesion(surface_tension, density, diameter, gravity, ctypes.byref(out)))
    return out.value


class Model:
    """One parameter set of the splash laws.

    Parameters
    ----------
    name_or_path : str or os.PathLike, optional
        A built-in name (see :func:`models`) or the path to a model file (docs/model-format.md);
        None for the default, ``ralaiarisoa2022``.
    range_policy : {"warn", "error", "extrapolate"}, optional
        What an input outside the model's calibrated range does: ``"warn"`` evaluates and issues a
        :class:`SplashRangeWarning` once per variable, ``"error"`` raises :class:`SplashError`,
        ``"extrapolate"`` evaluates silently. Impossible inputs (Fr < 0, theta outside
        [1e-6, pi/2]) always raise.

    Raises
    ------
    SplashError
        For an unknown name or a model file that cannot be read (the message names the file, line
        and key).
    ValueError
        For an unknown range_policy.

    Notes
    -----
    A Model is immutable; share it between threads.
    """

    def __init__(self, name_or_path: Optional[Union[str, os.PathLike]] = None, range_policy: str = "warn") -> None:
        if range_policy not in _POLICIES:
            raise ValueError(f"range_policy {range_policy!r}: expected one of {', '.join(_POLICIES)}")
        handle = _vp()
        name = None if name_or_path is None else os.fsencode(name_or_path)
        _check(_model_open(name, _POLICIES[range_policy], ctypes.byref(handle)))
        self._handle = handle

    def __del__(self) -> None:
        if getattr(self, "_handle", None):
            _model_free(self._handle)
            self._handle = None

    @property
    def name(self) -> str:
        """The model's name, from its file's ``name`` (a built-in's is the name it is opened by)."""
        return _string(lambda b, s, n: _model_name(self._handle, b, s, n))

    def __repr__(self) -> str:
        return f"splash.Model({self.name!r})"

    def rebound(self, theta: npt.ArrayLike) -> Tuple[FloatOrArray, FloatOrArray]:
        """Mean restitution coefficients of the impacting grain (Eqs. 8-9) on a bed without bridges (a dry
        bed, or a model without a bond energy); on a wet bed, :meth:`Bed.rebound`.

        Parameters
        ----------
        theta : array_like
            Impact angles from the horizontal, radians, in [1e-6, pi/2].

        Returns
        -------
        e, e_z : float or ndarray
            The mean of |v_out| / |v_in| and of v_out,z / |v_in,z| over rebounds; floats for a
            scalar theta, else arrays of its shape.
        """
        (angles,) = _arrays(theta)
        e, e_z = np.empty_like(angles), np.empty_like(angles)
        _check(_rebound_n(self._handle, angles.size, _ptr(angles), _ptr(e), _ptr(e_z)))
        return _like_inputs(e, theta), _like_inputs(e_z, theta)

    def ejecta(self, fr: npt.ArrayLike, theta: npt.ArrayLike, co: npt.ArrayLike = 0.0,
               omega: npt.ArrayLike = 0.0) -> FloatOrArray:
        """Mean number of ejected grains N_ej (Eqs. 10-11 dry, 22-30 moist), broadcast over the inputs.

        Parameters
        ----------
        fr : array_like
            Impact Froude numbers V / sqrt(g d), in [0, 1e4].
        theta : array_like
            Impact angles from the horizontal, radians, in [1e-6, pi/2].
        co : array_like, optional
            Cohesion numbers (Eq. 6), >= 0; 0 is a dry bed.
        omega : array_like, optional
            Liquid contents, mass fractions in [0, 1) (0.01 is 1 %).

        Returns
        -------
        float or ndarray
            N_ej >= 0: a float for scalar inputs, else an array of their broadcast shape.

        Raises
        ------
        SplashError
            For an impossible input (the message names it, its flat index for arrays, its value and range), or one outside
            the calibrated range under range_policy="error".
        """
        if isinstance(fr, _NUMBER) and isinstance(theta, _NUMBER) and isinstance(co, _NUMBER) and isinstance(omega, _NUMBER):
            r = _EjectaResult()
            status = _ejecta_one(self._handle, fr, theta, co, omega, _byref(r))
            if status:
                _check(status)
            return r.n_ej
        if np.ndim(co) == 0 and np.ndim(omega) == 0:
            return self.bed(co, omega).ejecta(fr, theta)  # one bed: its evaluator, the same bits, faster
        a, b, c, d = _arrays(fr, theta, co, omega)
        out = np.empty_like(a)
        _check(_ejecta_n(self._handle, a.size, _ptr(a), _ptr(b), _ptr(c), _ptr(d), _ptr(out)))
        return _like_inputs(out, fr, theta, co, omega)

    def ejecta_detail(self, fr: npt.ArrayLike, theta: npt.ArrayLike, co: npt.ArrayLike = 0.0,
                      omega: npt.ArrayLike = 0.0) -> Dict[str, Union[float, str, np.ndarray]]:
        """N_ej with the terms of its law, broadcast over the inputs (units as in :meth:`ejecta`).

        Returns
        -------
        dict
            ``n_ej``; ``fr_c``, the bed's threshold Froude number; ``n0``, the slope of N_ej above it;
            ``fr_star``; ``regime``, ``"cohesive"`` or ``"cohesionless"`` (which branch of Eq. 25
            applies). Floats and strings for scalar inputs, else arrays of the broadcast shape.
        """
        def one(f, t, c, o):
            r = _EjectaResult()
            _check(_ejecta_one(self._handle, f, t, c, o, ctypes.byref(r)))
            return {"n_ej": r.n_ej, "fr_c": r.fr_c, "n0": r.n0, "fr_star": r.fr_star,
                    "regime": "cohesive" if r.regime == 1 else "cohesionless"}
        return _broadcast_dicts(one, fr, theta, co, omega)

    @property
    def has_uncertainty_bands(self) -> bool:
        """Whether the model states its uncertainty bands (a calibration's ``[uncertainty.band]``)."""
        flag = ctypes.c_int32()
        _check(_has_bands(self._handle, ctypes.byref(flag)))
        return bool(flag.value)

    def uncertainty_bands(self, fr: npt.ArrayLike, theta: npt.ArrayLike, co: npt.ArrayLike = 0.0,
                          omega: npt.ArrayLike = 0.0) -> MomentsDict:
        """The means and their two bands (docs/theory.md, "Two bands"), broadcast over the inputs.

        Parameters
        ----------
        fr, theta, co, omega : array_like
            As in :meth:`ejecta`.

        Returns
        -------
        dict
            ``n_ej``, ``e``, ``e_z``: the means; ``*_mean_sd``: standard deviations of the mean over
            bed realisations (how well the law is known: for a large bed, or to compare models);
            ``*_bed_sd``: where one realisation's mean may lie (one DEM packing, one wind-tunnel bed).
            Floats for scalar inputs, else arrays of the broadcast shape.

        Raises
        ------
        SplashError
            For a model without bands (see :attr:`has_uncertainty_bands`).
        """
        def one(f, t, c, o):
            r = _UncertaintyBands()
            _check(_bands_at(self._handle, f, t, c, o, ctypes.byref(r)))
            return {name: getattr(r, name) for name, _ in _UncertaintyBands._fields_}
        return _broadcast_dicts(one, fr, theta, co, omega)

    def bed(self, co: npt.ArrayLike, omega: npt.ArrayLike) -> Union["Bed", np.ndarray]:
        """The model bound to a bed: what depends on (Co, Omega) alone is computed once.

        Parameters
        ----------
        co : array_like
            Cohesion number (Eq. 6), >= 0.
        omega : array_like
            Liquid content, a mass fraction in [0, 1).

        Returns
        -------
        Bed or ndarray of Bed
            A Bed for scalars; for arrays, an object array of Beds of their broadcast shape.
        """
        if np.ndim(co) == 0 and np.ndim(omega) == 0:
            return Bed(self, co, omega)
        c, o = np.broadcast_arrays(np.asarray(co, dtype=np.float64), np.asarray(omega, dtype=np.float64))
        beds = np.empty(c.shape, dtype=object)
        for index in np.ndindex(c.shape):
            beds[index] = Bed(self, c[index], o[index])
        return beds

    def threshold(self, co: npt.ArrayLike, omega: npt.ArrayLike) -> FloatOrArray:
        """The threshold Froude number Fr_c of beds (:attr:`Bed.threshold`), broadcast.

        Parameters
        ----------
        co, omega : array_like
            As in :meth:`bed`.

        Returns
        -------
        float or ndarray
            Fr_c: a float for scalars, else an array of the broadcast shape.
        """
        beds = self.bed(co, omega)
        if isinstance(beds, Bed):
            return beds.threshold
        return np.vectorize(lambda b: b.threshold, otypes=[np.float64])(beds)

    @property
    def has_distributions(self) -> bool:
        """Whether the model can sample events (it has ``[distributions]``) or gives means only."""
        return _events.has_distributions(self._handle)


class Bed:
    """A model bound to one bed (made by :meth:`Model.bed`).

    Parameters
    ----------
    model : Model
        The parameter set.
    co : float
        Cohesion number (Eq. 6), >= 0.
    omega : float
        Liquid content, a mass fraction in [0, 1).

    Notes
    -----
    A Bed is immutable; share it between threads.
    """

    def __init__(self, model: Model, co: float, omega: float) -> None:
        handle = _vp()
        _check(_bed_open(model._handle, float(co), float(omega), ctypes.byref(handle)))
        self._handle = handle
        self._label = f"{model.name!r}, co={float(co):g}, omega={float(omega):g}"

    def __repr__(self) -> str:
        return f"splash.Bed({self._label})"

    def __del__(self) -> None:
        if getattr(self, "_handle", None):
            _bed_free(self._handle)
            self._handle = None

    @property
    def threshold(self) -> float:
        """The bed's threshold Froude number Fr_c (dimensionless). A law whose threshold depends on the
        angle (dem2d-moist) multiplies it by (1 - e(theta)^2)^-gamma; :meth:`Model.ejecta_detail` gives
        the threshold at an angle (``fr_c``)."""
        out = ctypes.c_double()
        _check(_bed_threshold(self._handle, ctypes.byref(out)))
        return out.value

    def ejecta(self, fr: npt.ArrayLike, theta: npt.ArrayLike) -> FloatOrArray:
        """Mean number of ejected grains on this bed, broadcast over fr and theta.

        Parameters
        ----------
        fr : array_like
            Impact Froude numbers, in [0, 1e4].
        theta : array_like
            Impact angles from the horizontal, radians, in [1e-6, pi/2].

        Returns
        -------
        float or ndarray
            N_ej: a float for scalars, else an array of the broadcast shape.
        """
        if isinstance(fr, _NUMBER) and isinstance(theta, _NUMBER):  # one impact: the C scalar call
            r = _EjectaResult()
            status = _bed_ejecta_one(self._handle, fr, theta, _byref(r))
            if status:
                _check(status)
            return r.n_ej
        a, b = _arrays(fr, theta)
        out = np.empty_like(a)
        _check(_bed_ejecta_n(self._handle, a.size, _ptr(a), _ptr(b), _ptr(out)))
        return _like_inputs(out, fr, theta)

    def rebound(self, fr: npt.ArrayLike, theta: npt.ArrayLike) -> Tuple[FloatOrArray, FloatOrArray]:
        """Mean restitution coefficients on this bed: Eqs. 8-9 less the energy of the bridges broken,
        e^2 = e_8^2 - c Co (Omega/Omega0)^(1/3) / Fr^2, no lower than min(e_8, e_floor) (docs/theory.md,
        "Rebound on a wet bed").

        Parameters
        ----------
        fr, theta : array_like
            As in :meth:`ejecta`, broadcast.

        Returns
        -------
        e, e_z : float or ndarray
            Floats for scalars, else arrays of the broadcast shape; :meth:`Model.rebound`'s on a dry
            bed or for a model without a bond energy.
        """
        if isinstance(fr, _NUMBER) and isinstance(theta, _NUMBER):  # one impact: the C scalar call
            pair = _ReboundPair()
            status = _bed_rebound_one(self._handle, fr, theta, _byref(pair), _byref(pair, 8))
            if status:
                _check(status)
            return pair.e, pair.e_z
        a, b = _arrays(fr, theta)
        e, e_z = np.empty_like(a), np.empty_like(a)
        _check(_bed_rebound_n(self._handle, a.size, _ptr(a), _ptr(b), _ptr(e), _ptr(e_z)))
        return _like_inputs(e, fr, theta), _like_inputs(e_z, fr, theta)

    def sample(self, fr: npt.ArrayLike, theta: npt.ArrayLike, generator: Generator) -> Events:
        """Splash events of impacts, drawn in order (docs/distributions.md).

        Parameters
        ----------
        fr, theta : array_like
            As in :meth:`ejecta`, broadcast and flattened: one event per element.
        generator : Generator
            The random stream; the same state gives the same events.

        Returns
        -------
        Events
            Flat arrays, velocities in units of sqrt(g d).

        Raises
        ------
        SplashError
            For a model without ``[distributions]`` (see :attr:`Model.has_distributions`).
        """
        fr, theta = _arrays(fr, theta)
        return _events.sample(self._handle, generator, fr.ravel(), theta.ravel())

    def moments(self, fr: npt.ArrayLike, theta: npt.ArrayLike) -> MomentsDict:
        """Means and variances of the splash event of an impact (docs/distributions.md).

        Parameters
        ----------
        fr, theta : array_like
            As in :meth:`ejecta`, broadcast.

        Returns
        -------
        dict
            Rebound quantities per rebound, ejection quantities per ejected grain, velocities in
            sqrt(g d), angles in radians, momenta in m sqrt(g d): each a float for scalar inputs,
            else an array of their broadcast shape.
        """
        return _broadcast_dicts(lambda f, t: _events.moments(self._handle, f, t), fr, theta)

    def means(self, fr: npt.ArrayLike, theta: npt.ArrayLike) -> MomentsDict:
        """What a continuum code integrates of the splash, per impact (docs/distributions.md, "Means").

        Parameters
        ----------
        fr, theta : array_like
            As in :meth:`ejecta`, broadcast; arrays go to the library in one call.

        Returns
        -------
        dict
            ``rebound_probability``; ``rebound_vx``, ``rebound_vz`` (given a rebound) and ``ejecta_vx``,
            ``ejecta_vz`` (per ejected grain), sqrt(g d); ``ejecta_count``; per impact, the rebound's
            and the ejecta's momenta ``rebound_momentum_x``, ``_z``, ``ejecta_momentum_x``, ``_z``
            (m sqrt(g d)) and kinetic energies ``rebound_energy``, ``ejecta_energy`` (m g d), and the
            impactor's ``impact_momentum_x``, ``_z`` and ``impact_energy``: each a float for scalar
            inputs, else an array of their broadcast shape.

        Raises
        ------
        SplashError
            For a model without ``[distributions]``, or a bad input (naming it, and its flat index for arrays).
        """
        shape = np.broadcast(np.asarray(fr), np.asarray(theta)).shape  # _arrays gives at least 1-d
        fr, theta = _arrays(fr, theta)
        return _events.means_dict(_events.means(self._handle, fr.ravel(), theta.ravel()), shape)

    def means_over(self, speeds: str, a: npt.ArrayLike, b: npt.ArrayLike, theta: npt.ArrayLike) -> MomentsDict:
        """:meth:`means` per impact over impacts whose speeds follow a family (as :meth:`moments_over`).

        Returns
        -------
        dict
            As :meth:`means`: E[P v] and E[N v] of the population, not products at its mean speed.
        """
        return _broadcast_dicts(lambda x, y, t: _events.means_over(self._handle, speeds, x, y, t), a, b, theta)

    def moments_over(self, speeds: str, a: npt.ArrayLike, b: npt.ArrayLike, theta: npt.ArrayLike) -> MomentsDict:
        """The moments averaged over impact speeds.

        Parameters
        ----------
        speeds : {"lognormal", "truncated_normal", "exponential"}
            The family of the impact Froude numbers: ``"lognormal"`` (a, b = mu, sigma of ln Fr),
            ``"truncated_normal"`` (mu, sigma of Fr, on Fr >= 0) or ``"exponential"`` (a = the mean
            Fr; b ignored).
        a, b : array_like
            The family's parameters, broadcast with theta.
        theta : array_like
            Impact angles, radians, in [1e-6, pi/2].

        Returns
        -------
        dict
            As :meth:`moments`.

        Raises
        ------
        SplashError
            For an unknown family, or one with more than 1e-9 of its impacts above Fr = 1e4.
        """
        return _broadcast_dicts(lambda x, y, t: _events.moments_over(self._handle, speeds, x, y, t), a, b, theta)
