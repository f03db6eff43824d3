"""The installed Python package as a user's script uses it (issue: Hosts): the same numbers as the C++
library to the last bit (against the installed `splash eval`, `splash sample` and `splash moments`),
numpy broadcasting, and the library's messages as Python exceptions.

    PYTHONPATH=PREFIX/lib/python3/dist-packages python3 test_splash_python.py PREFIX/bin/splash
"""
import csv
import io
import math
import os
import pathlib
import subprocess
import sys
import unittest
import warnings

import numpy as np

import splash

SPLASH_CLI = None


def csv_rows(lines):
    """The rows of the CLI's CSV, after its provenance comment line (which names the program)."""
    lines = list(lines)
    assert lines[0].startswith("# splash "), lines[0]
    return list(csv.DictReader(lines[1:]))


def cli_table(*args):
    out = subprocess.run([SPLASH_CLI, "eval", "--format", "csv", *args], check=True, capture_output=True, text=True).stdout
    return csv_rows(io.StringIO(out))


def shipped_model_file(name):
    """A shipped model file as installed beside the CLI under test (PREFIX/share/splash/models)."""
    import tomllib
    prefix = os.path.dirname(os.path.dirname(os.path.abspath(SPLASH_CLI)))
    with open(os.path.join(prefix, "share", "splash", "models", name + ".toml"), "rb") as f:
        return tomllib.load(f)


def radians(deg):
    return deg * (math.pi / 180.0)  # the library's own conversion (units.hpp), so the bits agree


class SameNumbersAsTheLibrary(unittest.TestCase):
    def test_ejecta_and_rebound_bit_for_bit(self):
        rows = cli_table("--fr", "5:120:5", "--theta", "10,17,40,90", "--co", "0,3,100,1000", "--omega", "0,0.01,0.05",
                         "--range-policy", "extrapolate")
        self.assertEqual(len(rows), 24 * 4 * 4 * 3)
        fr = np.array([float(r["Fr"]) for r in rows])
        theta = np.array([radians(float(r["theta_deg"])) for r in rows])
        co = np.array([float(r["Co"]) for r in rows])
        omega = np.array([float(r["Omega"]) for r in rows])
        model = splash.Model("ralaiarisoa2022", range_policy="extrapolate")
        n_ej = model.ejecta(fr, theta, co, omega)
        e, e_z = model.rebound(theta)
        for i, r in enumerate(rows):
            self.assertEqual(n_ej[i], float(r["N_ej"]), r)
            self.assertEqual(e[i], float(r["e"]), r)
            self.assertEqual(e_z[i], float(r["e_z"]), r)

    def test_bed_threshold_is_eq22(self):
        bed = splash.Model().bed(co=100, omega=0.01)
        self.assertAlmostEqual(bed.threshold, 12 * (100 / 5) ** 0.4, places=12)
        fr = np.linspace(20, 120, 6)
        np.testing.assert_array_equal(bed.ejecta(fr, radians(10)), splash.Model().ejecta(fr, radians(10), 100, 0.01))


class NumpyArrays(unittest.TestCase):
    def test_broadcasting_keeps_the_shape(self):
        fr = np.linspace(20, 120, 12).reshape(3, 4)
        out = splash.Model().ejecta(fr, radians(40))
        self.assertEqual(out.shape, (3, 4))
        self.assertEqual(out[2, 3], splash.Model().ejecta(120.0, radians(40)))

    def test_range_warnings_reach_the_warnings_module(self):
        model = splash.Model("dem2d-moist")  # range_policy="warn"; a fresh handle warns afresh
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            value = model.ejecta(150.0, radians(10), 1.0, 0.01)
        self.assertIsInstance(value, float)
        self.assertEqual([w.category for w in caught], [splash.SplashRangeWarning])
        # A scalar call takes the C scalar path, whose messages name no index.
        self.assertIn("Fr = 150 is outside the calibrated range [10, 120] of model 'dem2d-moist'", str(caught[0].message))
        self.assertEqual(caught[0].filename, __file__)  # attributed to the caller, not to the package

    def test_moments_broadcast_like_the_means(self):
        bed = splash.Model("dem2d-moist").bed(10.0, 0.01)
        fr = np.array([[20.0, 40.0], [60.0, 80.0]])
        table = bed.moments(fr, radians(30))
        self.assertEqual(table["ejecta_count_mean"].shape, (2, 2))
        self.assertEqual(table["ejecta_count_mean"][1, 0], bed.moments(60.0, radians(30))["ejecta_count_mean"])
        self.assertIsInstance(bed.moments(60.0, radians(30))["e_mean"], float)
        over = bed.moments_over("lognormal", [3.0, 3.4], 0.3, radians(30))
        self.assertEqual(over["ejecta_count_mean"][1], bed.moments_over("lognormal", 3.4, 0.3, radians(30))["ejecta_count_mean"])

    def test_scalar_calls_take_the_c_scalar_path_with_the_arrays_bits(self):
        # Floats and ints (Python's or numpy's) go straight to the C scalar functions: the same bits as
        # a one-element array, a float back, and errors naming the argument without an index.
        model = splash.Model("ralaiarisoa2022")
        bed = model.bed(100.0, 0.01)
        theta = radians(20)
        self.assertEqual(bed.ejecta(60.0, theta), bed.ejecta(np.array([60.0]), theta)[0])
        self.assertEqual(bed.ejecta(np.float64(60.0), theta), bed.ejecta(60, theta))
        self.assertIsInstance(bed.ejecta(60, theta), float)
        e, e_z = bed.rebound(60.0, theta)
        arrays = bed.rebound(np.array([60.0]), theta)
        self.assertEqual((e, e_z), (arrays[0][0], arrays[1][0]))
        self.assertIsInstance(e_z, float)
        self.assertEqual(model.ejecta(60.0, theta, 100.0, 0.01), bed.ejecta(60.0, theta))
        with self.assertRaisesRegex(splash.SplashError, r"^theta = 3 is invalid"):
            bed.ejecta(60.0, 3.0)
        with self.assertRaisesRegex(splash.SplashError, r"theta\[0\] = 3 is invalid"):
            bed.ejecta([60.0], 3.0)

    def test_means_over_arrays_are_the_scalar_calls_and_the_moments(self):
        # One library call for an array (splash_bed_means_n): each element as its scalar call, the count
        # the moments', the momenta of rebound and ejecta together the moments' momentum out.
        bed = splash.Model("dem2d-moist").bed(10.0, 0.01)
        fr = np.array([[20.0, 40.0], [60.0, 80.0]])
        table = bed.means(fr, radians(30))
        self.assertEqual(table["ejecta_energy"].shape, (2, 2))
        one = bed.means(60.0, radians(30))
        self.assertIsInstance(one["ejecta_energy"], float)
        self.assertEqual(table["ejecta_energy"][1, 0], one["ejecta_energy"])
        m = bed.moments(60.0, radians(30))
        self.assertAlmostEqual(one["ejecta_count"], m["ejecta_count_mean"], places=12)
        self.assertAlmostEqual(one["rebound_momentum_x"] + one["ejecta_momentum_x"], m["momentum_out_x"], places=10)
        self.assertAlmostEqual((one["rebound_energy"] + one["ejecta_energy"]) / one["impact_energy"], m["energy_ratio"],
                               places=12)
        with self.assertRaisesRegex(splash.SplashError, r"theta\[1\]"):
            bed.means([40.0, 40.0], [radians(30), 2.0])
        over = bed.means_over("exponential", 40.0, 0.0, radians(30))
        self.assertAlmostEqual(over["impact_energy"], 1600.0, delta=1e-3)  # E[Fr^2] / 2 = mean^2

    def test_a_means_table_is_the_beds_means_at_its_nodes_and_refuses_points_outside(self):
        bed = splash.Model("dem2d-moist").bed(10.0, 0.01)
        table = splash.MeansTable(bed, 20.0, 80.0, 7, radians(10), radians(50), 5)
        direct = bed.means(40.0, radians(30))  # a node
        looked_up = table(40.0, radians(30))
        self.assertAlmostEqual(looked_up["ejecta_energy"], direct["ejecta_energy"], delta=1e-12 * direct["ejecta_energy"])
        grid = table(np.array([[25.0, 45.0], [65.0, 75.0]]), radians(33))
        self.assertEqual(grid["rebound_momentum_x"].shape, (2, 2))
        self.assertAlmostEqual(grid["ejecta_count"][1, 0], bed.means(65.0, radians(33))["ejecta_count"],
                               delta=0.01 * direct["ejecta_count"])  # between nodes: within 1 % of the scale
        with self.assertRaisesRegex(splash.SplashError, r"Fr\[1\] = 90 is invalid: the table covers \[20, 80\]"):
            table([40.0, 90.0], radians(30))
        with self.assertRaisesRegex(splash.SplashError, r"at least 2 points"):
            splash.MeansTable(bed, 20.0, 80.0, 1, radians(10), radians(50), 5)

    def test_version_and_reprs_name_what_they_are(self):
        self.assertRegex(splash.__version__, r"^[0-9]+\.[0-9]+\.[0-9]+$")
        self.assertEqual(splash.__version__, splash.version())
        self.assertEqual(repr(splash.Model("dem2d-moist")), "splash.Model('dem2d-moist')")
        self.assertEqual(repr(splash.Model("dem2d-moist").bed(100, 0.01)), "splash.Bed('dem2d-moist', co=100, omega=0.01)")

    def test_scalars_give_floats_as_numpy_does(self):
        model = splash.Model()
        for value in (model.ejecta(60.0, radians(10)), model.ejecta(60.0, radians(10), 100.0, 0.01),
                      model.bed(100.0, 0.01).ejecta(60.0, radians(10)), *model.rebound(radians(10))):
            self.assertIs(type(value), float)
        self.assertEqual(model.rebound(np.radians([[10.0, 20.0]]))[0].shape, (1, 2))
        self.assertEqual(model.ejecta([60.0], radians(10)).shape, (1,))  # an array of one stays one
        self.assertEqual(model.ejecta(60.0, radians(10), np.array([1.0, 100.0]), 0.01).shape, (2,))

    def test_beds_thresholds_details_and_bands_broadcast_over_co_and_omega(self):
        # Each element is what the scalar call gives, bit for bit; the shape is the broadcast one.
        model = splash.Model("dem2d-moist")
        co, omega = np.array([[1.0], [100.0]]), np.array([0.005, 0.01, 0.05])
        beds = model.bed(co, omega)
        self.assertEqual(beds.shape, (2, 3))
        self.assertEqual(repr(beds[1, 2]), "splash.Bed('dem2d-moist', co=100, omega=0.05)")
        thresholds = model.threshold(co, omega)
        self.assertEqual(thresholds.shape, (2, 3))
        self.assertEqual(thresholds[1, 2], model.bed(100.0, 0.05).threshold)
        self.assertIs(type(model.threshold(100.0, 0.05)), float)
        self.assertGreater(thresholds[1, 1], thresholds[0, 1])  # Co = 100 holds the grains more than Co = 1 (Eq. 22)
        detail = model.ejecta_detail(40.0, radians(20), co, omega)
        self.assertEqual(detail["n_ej"].shape, (2, 3))
        self.assertEqual(detail["n_ej"][0, 2], model.ejecta(40.0, radians(20), 1.0, 0.05))
        self.assertEqual(str(detail["regime"][1, 0]), model.ejecta_detail(40.0, radians(20), 100.0, 0.005)["regime"])
        bands = model.uncertainty_bands([20.0, 40.0], radians(10), 100.0, 0.01)
        self.assertEqual(bands["n_ej_bed_sd"][1], model.uncertainty_bands(40.0, radians(10), 100.0, 0.01)["n_ej_bed_sd"])

    def test_a_wet_beds_rebound_loses_the_bonds_energy(self):
        # docs/theory.md, "Rebound on a wet bed": e^2 = e8^2 - c X / Fr^2, X = Co (Omega/Omega0)^(1/3) = 300.
        model = splash.Model("dem2d-moist", range_policy="extrapolate")
        e8, ez8 = model.rebound(radians(10))
        e, ez = model.bed(300.0, 0.01).rebound(20.0, radians(10))
        self.assertIs(type(e), float)
        self.assertAlmostEqual(e * e * 400.0 + 300.0 * shipped_model_file("dem2d-moist")["rebound"]["bond_energy"], e8 * e8 * 400.0, places=9)
        self.assertAlmostEqual(ez / ez8, e / e8, places=12)
        self.assertEqual(model.bed(0.0, 0.0).rebound(20.0, radians(10)), (e8, ez8))  # a dry bed: Eqs. 8-9
        es, ezs = model.bed(300.0, 0.01).rebound(np.array([[20.0, 40.0]]), radians(10))
        self.assertEqual(es.shape, (1, 2))
        self.assertEqual(es[0, 0], e)

    def test_the_public_api_is_typed_and_documented_with_units(self):
        import inspect, typing
        for function in (splash.Model.ejecta, splash.Model.rebound, splash.Model.bed, splash.Model.threshold,
                         splash.Model.uncertainty_bands, splash.Bed.ejecta, splash.Bed.sample, splash.Bed.moments,
                         splash.Bed.moments_over, splash.froude_number, splash.cohesion_number):
            hints = typing.get_type_hints(function)
            self.assertIn("return", hints, function.__qualname__)
            doc = inspect.getdoc(function)
            self.assertIn("Returns\n-------", doc, function.__qualname__)
            self.assertIn("Parameters\n----------", doc, function.__qualname__)
        self.assertIn("radians, in [1e-6, pi/2]", inspect.getdoc(splash.Model.ejecta))
        self.assertIn("m/s", inspect.getdoc(splash.froude_number))
        package = pathlib.Path(splash.__file__).parent
        self.assertTrue((package / "py.typed").exists(), "the package is typed (PEP 561)")

    def test_detail_of_one_impact(self):
        d = splash.Model().ejecta_detail(60, radians(10), co=100, omega=0.01)
        self.assertEqual(d["regime"], "cohesive")
        self.assertAlmostEqual(d["fr_c"], 12 * 20 ** 0.4, places=12)


class UncertaintyBands(unittest.TestCase):
    def test_the_clis_bands_and_a_model_without_them(self):
        model = splash.Model("dem2d-moist")
        self.assertTrue(model.has_uncertainty_bands)
        b = model.uncertainty_bands(40.0, radians(10), co=100, omega=0.01)
        (row,) = cli_table("--model", "dem2d-moist", "--fr", "40", "--theta", "10", "--co", "100", "--omega", "0.01",
                           "--uncertainty")
        for key, column in (("n_ej", "N_ej"), ("n_ej_mean_sd", "N_ej_mean_sd"), ("n_ej_bed_sd", "N_ej_bed_sd"),
                            ("e_bed_sd", "e_bed_sd")):
            self.assertEqual(b[key], float(row[column]), key)  # shortest text reads back to the same double
        self.assertFalse(splash.Model().has_uncertainty_bands)
        with self.assertRaises(splash.SplashError) as ctx:
            splash.Model().uncertainty_bands(40.0, radians(10))
        self.assertIn("states no uncertainty bands", str(ctx.exception))


class Errors(unittest.TestCase):
    def test_bad_input_raises_with_the_librarys_message(self):
        with self.assertRaises(splash.SplashError) as ctx:
            splash.Model().ejecta([20.0, -1.0], radians(40))
        self.assertEqual(ctx.exception.status, 1)
        self.assertIn("Fr[1] = -1", str(ctx.exception))
        with self.assertRaises(splash.SplashError) as ctx:
            splash.Model("ralaiarisoa2022", range_policy="error").ejecta(150.0, radians(40))
        self.assertEqual(ctx.exception.status, 2)
        with self.assertRaises(splash.SplashError) as ctx:
            splash.Model("no-such-model")
        self.assertEqual(ctx.exception.status, 4)
        with self.assertRaises(ValueError):
            splash.Model(range_policy="sometimes")

    def test_models_and_helpers(self):
        self.assertIn("ralaiarisoa2022", splash.models())
        self.assertIn("dem2d-dry", splash.models())
        self.assertAlmostEqual(splash.froude_number(2.0, 2.5e-4, 9.81), 2 / math.sqrt(9.81 * 2.5e-4), places=12)
        self.assertRegex(splash.version(), r"^\d+\.\d+\.\d+")


def cli_csv(command, *args):
    out = subprocess.run([SPLASH_CLI, command, *args], check=True, capture_output=True, text=True).stdout
    return csv_rows(io.StringIO(out))


class Events(unittest.TestCase):
    def test_the_same_events_as_the_cli_to_the_last_bit(self):
        # `splash sample` draws with the library's generator from the same seed: the same events.
        import tempfile, os
        with tempfile.TemporaryDirectory() as tmp:
            ejecta_csv = os.path.join(tmp, "ejecta.csv")
            rows = cli_csv("sample", "-n", "500", "--seed", "11", "--fr", "40", "--theta", "12", "--model", "dem2d-dry",
                           "--ejecta", ejecta_csv)
            with open(ejecta_csv) as f:
                grains = csv_rows(f)
        bed = splash.Model("dem2d-dry").bed(0, 0)
        ev = bed.sample(np.full(500, 40.0), radians(12), splash.Generator(11))
        self.assertEqual(len(ev), 500)
        np.testing.assert_array_equal(ev.rebound, [r["rebound"] == "1" for r in rows])
        np.testing.assert_array_equal(ev.rebound_vx, [float(r["rebound_vx"]) for r in rows])
        np.testing.assert_array_equal(ev.rebound_vz, [float(r["rebound_vz"]) for r in rows])
        np.testing.assert_array_equal(ev.ejecta_count, [int(r["n_ej"]) for r in rows])
        np.testing.assert_array_equal(ev.ejecta_vx, [float(g["vx"]) for g in grains])
        np.testing.assert_array_equal(ev.event, [int(g["event"]) for g in grains])

    def test_moments_are_the_clis_and_the_mean_count_is_eq10s(self):
        row = cli_csv("moments", "--fr", "40", "--theta", "30", "--model", "dem2d-dry", "--format", "csv")[0]
        bed = splash.Model("dem2d-dry").bed(0, 0)
        m = bed.moments(40.0, radians(30))
        self.assertEqual(m["ejecta_count_mean"], float(row["N_mean"]))
        self.assertEqual(m["e_var"], float(row["e_var"]))
        self.assertEqual(m["ejecta_count_mean"], bed.ejecta(40.0, radians(30)))
        over = bed.moments_over("lognormal", 3.4, 0.3, radians(30))
        self.assertGreater(over["energy_ratio"], 0.0)
        self.assertLess(over["energy_ratio"], 1.0)

    def test_generators_are_reproducible_and_split_streams_differ(self):
        bed = splash.Model("dem2d-dry").bed(0, 0)
        a = bed.sample(np.full(100, 30.0), radians(20), splash.Generator(3))
        b = bed.sample(np.full(100, 30.0), radians(20), splash.Generator(3))
        np.testing.assert_array_equal(a.ejecta_vz, b.ejecta_vz)
        g = splash.Generator(3)
        c = bed.sample(np.full(100, 30.0), radians(20), g.split())
        self.assertFalse(np.array_equal(a.rebound_vz, c.rebound_vz))

    def test_the_comsalt_set_samples_through_the_c_api(self):
        # kok2009's own families (ComsaltLaws): at Fr = 40 its count is 0 or 1, 0.02 Fr = 0.8 on average.
        model = splash.Model("kok2009")
        self.assertTrue(model.has_distributions)
        events = model.bed(0, 0).sample(np.full(20000, 40.0), radians(30), splash.Generator(5))
        counts = events.ejecta_count
        self.assertLessEqual(counts.max(), 1)
        self.assertAlmostEqual(counts.mean(), 0.8, delta=5 * np.sqrt(0.16 / 20000))

    def test_a_model_of_means_cannot_sample(self):
        model = splash.Model("beladjine2007")
        self.assertFalse(model.has_distributions)
        with self.assertRaises(splash.SplashError) as ctx:
            model.bed(0, 0).sample(20.0, radians(10), splash.Generator())
        self.assertIn("gives means only", str(ctx.exception))
        with self.assertRaises(splash.SplashError):
            splash.Model("dem2d-dry").bed(0, 0).moments_over("gamma", 3.0, 0.0, radians(10))


if __name__ == "__main__":
    SPLASH_CLI = sys.argv.pop(1)
    unittest.main(verbosity=1)
