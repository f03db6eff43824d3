add_executable(test_dem
  main.cpp
  test_binary_collision.cpp
  test_conservation.cpp
  test_capillary.cpp
  test_statics.cpp
  test_safety.cpp)
target_link_libraries(test_dem PRIVATE splash_dem GTest::gtest)
gtest_discover_tests(test_dem DISCOVERY_TIMEOUT 30)
set_property(DIRECTORY PROPERTY LABELS dem)
