# Fits of the laws to campaign results: GSL (GPL) behind a small interface, Eigen for the vectors.
# It reads the results files (splash_results) and links no engine (cmake/SplashBoundaries.cmake checks it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # fit.json, the report's input
add_library(splash_fit STATIC
  least_squares.cpp
  impact_fits.cpp
  dry_fit.cpp
  broken_power_law.cpp
  family_fit.cpp
  maximum_likelihood.cpp
  event_fit.cpp
  cohesive_fit.cpp
  fitted_model.cpp
  calibration.cpp
  packing_spread.cpp
  cross_validation.cpp
  summary.cpp)
# The rise cut's integrals are the runtime's own (src/internal), shared with its moments; a fitted model
# is the runtime's model file contents (src/internal/model_contents.hpp), which its writer writes.
target_link_libraries(splash_fit PUBLIC splash_results splash::splash_static splash::internal Eigen3::Eigen
                                 nlohmann_json::nlohmann_json PRIVATE PkgConfig::GSL)
target_include_directories(splash_fit PUBLIC "${PROJECT_SOURCE_DIR}/calibration")
