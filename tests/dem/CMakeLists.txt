add_executable(test_dem
  main.cpp
  test_binary_collision.cpp
  test_conservation.cpp
  test_capillary.cpp
  test_statics.cpp
  test_safety.cpp
  test_vector_passes.cpp)
target_link_libraries(test_dem PRIVATE splash_dem GTest::gtest)
# The scalar references of the vectorised passes must stay the plain formulas (no FMA contraction).
set_source_files_properties(test_vector_passes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
gtest_discover_tests(test_dem DISCOVERY_TIMEOUT 30)
set_property(DIRECTORY PROPERTY LABELS dem)
