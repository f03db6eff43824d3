add_executable(test_runtime
  test_laws.cpp
  test_model.cpp
  test_model_file.cpp
  test_units.cpp
  test_kernels.cpp
  test_distributions.cpp
  test_sampling.cpp
  test_event.cpp
  test_comsalt.cpp)
target_link_libraries(test_runtime PRIVATE splash::splash GTest::gtest_main)
# test_kernels.cpp checks an internal header-only kernel.
target_include_directories(test_runtime PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_compile_definitions(test_runtime PRIVATE SPLASH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
gtest_discover_tests(test_runtime DISCOVERY_TIMEOUT 30)
