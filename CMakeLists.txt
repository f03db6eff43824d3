cmake_minimum_required(VERSION 3.25)
project(splash VERSION 0.1.0
        DESCRIPTION "Splash functions for aeolian transport models: rebound and ejecta laws for dry and moist granular beds"
        LANGUAGES C CXX)

# Public headers compile as C++17 (what hosts may have); the implementation uses C++20.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only symbols marked SPLASH_API leave the shared library: toml++ and the internals stay private.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPLASH_BUILD_TESTS "Build the test suite" ON)
option(SPLASH_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
# Consumers built against an install of a sanitized build would need the sanitizer flags too.
option(SPLASH_FORTRAN "Build and install the Fortran module (needs a Fortran compiler: gfortran)" ON)
option(SPLASH_PYTHON "Install the Python package (ctypes over the C API; needs python3-numpy to use)" ON)
option(SPLASH_TEST_INSTALL "Test the installed copy with find_package and pkg-config consumers" ON)
# splash-calibrate's MPI runs (docs/cluster.md); the runtime library never links MPI.
set(SPLASH_MPI AUTO CACHE STRING "Build splash-calibrate's MPI runs: AUTO (when MPI is found: libopenmpi-dev), ON, OFF")
set_property(CACHE SPLASH_MPI PROPERTY STRINGS AUTO ON OFF)
option(SPLASH_FUZZ "Link tests/fuzz with libFuzzer (clang; tests/fuzz/fuzz.sh sets this up with ASan and UBSan)" OFF)

if(SPLASH_FORTRAN)
  enable_language(Fortran)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Python: the interpreter that installs the package and runs the calibration reports (Debian's, which
# has python3-numpy and python3-matplotlib, rather than whichever python3 comes first on PATH; the
# environment variable SPLASH_PYTHON overrides it when a report runs), and where the package goes.
set(SPLASH_PYTHON_INTERPRETER "/usr/bin/python3" CACHE FILEPATH "Python 3 (with numpy, matplotlib) for the package and the reports")
set(SPLASH_PYTHON_DIR "" CACHE STRING
    "The Python package's folder relative to the install prefix; empty: the installing interpreter's own folder under the prefix")
# Where the package goes when the interpreter searches no folder under the prefix (then PYTHONPATH names it).
set(SPLASH_PYTHON_FALLBACK_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")

add_compile_options(-Wall -Wextra -Wpedantic)

# Where the build writes splash_build_id.hpp (the commit, for the CLIs' --version; src/CMakeLists.txt).
set(SPLASH_BUILD_ID_DIR "${PROJECT_BINARY_DIR}/build_id")
add_subdirectory(src)
add_subdirectory(calibration/results)
add_subdirectory(calibration/dem)
add_subdirectory(calibration/protocol)
add_subdirectory(calibration/campaign)
add_subdirectory(calibration/fit)
add_subdirectory(calibration/report)
add_subdirectory(calibration/cluster)
add_subdirectory(calibration/app)

if(SPLASH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(SplashInstall)
include(SplashBoundaries)
