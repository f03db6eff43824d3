add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE
  SPLASH_CLI="$<TARGET_FILE:splash_cli>"
  SPLASH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
add_dependencies(test_cli splash_cli)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 30)
set_property(DIRECTORY PROPERTY LABELS runtime)
# The bash completion of both CLIs (src/cli/completion/splash.bash) against the programs it completes.
add_test(NAME cli.bash_completion
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_completion.sh" "$<TARGET_FILE:splash_cli>"
                 "$<TARGET_FILE:splash_calibrate>" "${PROJECT_SOURCE_DIR}/src/cli/completion/splash.bash")
