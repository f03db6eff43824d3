# splash_results: the plain records of a campaign and the files that carry them from run to fit
# (impacts.csv, ejecta.csv, run.toml). No engine: the fit links this, never the DEM.
add_library(splash_results STATIC
  tables.cpp
  run_manifest.cpp)
target_include_directories(splash_results PUBLIC "${PROJECT_SOURCE_DIR}/calibration")
target_compile_features(splash_results PUBLIC cxx_std_20)
# The strict TOML reader (src/internal) reads run.toml as it reads model and campaign files.
target_link_libraries(splash_results PRIVATE splash::internal splash::splash_static)
