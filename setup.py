"""pip's build of the Python package (pyproject.toml): the package's sources, and libsplash built by
CMake from this tree (the runtime library alone) and placed inside the package, with the _install.py
that tells the package where its library is. The version is the CMake project's."""
import pathlib
import re
import shutil
import subprocess

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = pathlib.Path(__file__).parent.resolve()
VERSION = re.search(r"project\(splash VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)
SONAME = "libsplash.so." + VERSION.split(".")[0]


class BuildWithLibrary(build_py):
    """build_py, then the shared library: configured with the tests, benchmarks and bindings off."""

    def run(self):
        super().run()
        cmake_dir = pathlib.Path(self.get_finalized_command("build").build_temp).resolve() / "cmake"
        off = ["SPLASH_BUILD_TESTS", "SPLASH_BUILD_BENCHMARKS", "SPLASH_FORTRAN", "SPLASH_PYTHON", "SPLASH_TEST_INSTALL"]
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(cmake_dir), "-DCMAKE_BUILD_TYPE=Release",
                        *(f"-D{option}=OFF" for option in off)], check=True)
        subprocess.run(["cmake", "--build", str(cmake_dir), "--target", "splash", "--parallel"], check=True)
        package = pathlib.Path(self.build_lib) / "splash"
        shutil.copy2(cmake_dir / "src" / SONAME, package / SONAME)
        (package / "_install.py").write_text(
            f"# Written by setup.py: the library this package carries, beside it.\nLIBRARY_FROM_PACKAGE = '{SONAME}'\n")


class BinaryDistribution(Distribution):
    """The wheel carries a compiled library: it is for this platform, not pure Python."""

    def has_ext_modules(self):
        return True


setup(version=VERSION, cmdclass={"build_py": BuildWithLibrary}, distclass=BinaryDistribution)
