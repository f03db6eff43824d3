"""A model's mean laws evaluated by the runtime library itself, through its Python package, for the
reports' figures: the fitted model file and the paper's (ralaiarisoa2022), so that no report holds its
own copy of the laws. splash-calibrate sets PYTHONPATH and SPLASH_LIBRARY for the scripts."""
import math

import numpy as np
import splash  # the runtime library's package


class Law:
    """A model's mean laws (Eqs. 8-11, 22-30), evaluated by the runtime library through its Python
    package (splash-calibrate sets PYTHONPATH and SPLASH_LIBRARY): the fitted model file, or the
    paper's (ralaiarisoa2022). Angles in degrees, as the results files give them."""

    def __init__(self, name_or_path):
        self.model = splash.Model(name_or_path, range_policy="extrapolate")

    def _detail(self, co, omega, theta):
        return self.model.ejecta_detail(60.0, math.radians(theta), co, omega)

    def fr_c(self, co, omega):
        return self._detail(co, omega, 10.0)["fr_c"]

    def n0(self, co, omega, theta):
        return self._detail(co, omega, theta)["n0"]

    def n0_factor(self, co, omega, theta):
        """N0 / N0^(0): what the cohesion does to the slope (Fr* = Fr times it)."""
        return self.n0(co, omega, theta) / self.n0(0.0, 0.0, theta)

    def n_ej(self, fr, theta, co=0.0, omega=0.0):
        """N_ej at Froude numbers fr (a number or an array)."""
        return self.model.ejecta(np.asarray(fr, dtype=float), math.radians(theta), co, omega)

    def rebound(self, theta, fr=60.0, co=0.0, omega=0.0):
        """Eqs. 8-9 on the bed (less the bonds' energy, for a model with one): (e, e_z) at theta and
        Froude numbers fr (a number or an array)."""
        return self.model.bed(co, omega).rebound(np.asarray(fr, dtype=float), math.radians(theta))


PAPER_LAW = Law("ralaiarisoa2022")
