add_executable(test_runtime
  test_laws.cpp
  test_smooth_laws.cpp
  test_wet_rebound.cpp
  test_uncertainty_bands.cpp
  test_model.cpp
  test_model_file.cpp
  test_units.cpp
  test_kernels.cpp
  test_distributions.cpp
  test_sampling.cpp
  test_event.cpp
  test_means_table.cpp
  test_comsalt.cpp)
# test_kernels.cpp and test_event.cpp check internal header-only kernels (src/internal).
target_link_libraries(test_runtime PRIVATE splash::splash splash::internal GTest::gtest_main)
target_compile_definitions(test_runtime PRIVATE SPLASH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(test_runtime DISCOVERY_TIMEOUT 30)

# The model writer against the reader: internal functions, so the static library.
add_executable(test_model_writer test_model_writer.cpp)
target_link_libraries(test_model_writer PRIVATE splash::splash_static splash::internal GTest::gtest_main)
target_compile_definitions(test_model_writer PRIVATE SPLASH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(test_model_writer DISCOVERY_TIMEOUT 30)
# ctest -L runtime: the library and its CLI, in seconds.
set_property(DIRECTORY PROPERTY LABELS runtime)
