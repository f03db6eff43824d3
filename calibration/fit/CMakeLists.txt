# Fits of the laws to campaign results: GSL (GPL) behind a small interface, Eigen for the vectors.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
find_package(Eigen3 CONFIG REQUIRED)
add_library(splash_fit STATIC
  least_squares.cpp
  impact_fits.cpp
  dry_fit.cpp
  broken_power_law.cpp
  family_fit.cpp
  maximum_likelihood.cpp
  event_fit.cpp
  cohesive_fit.cpp
  model_writer.cpp)
target_link_libraries(splash_fit PUBLIC splash_campaign Eigen3::Eigen PRIVATE PkgConfig::GSL)
target_include_directories(splash_fit PUBLIC "${PROJECT_SOURCE_DIR}/calibration"
                                      PRIVATE "${PROJECT_SOURCE_DIR}/include" "${PROJECT_BINARY_DIR}/include"
                                              # the rise cut's integrals, shared with the runtime's moments
                                              "${PROJECT_SOURCE_DIR}/src")
