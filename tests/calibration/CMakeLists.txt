add_executable(test_packing test_packing.cpp)
target_link_libraries(test_packing PRIVATE splash_protocol GTest::gtest_main)
# One process for the whole file, so that the 40 d packing (about 1,600 grains poured and relaxed,
# some 40 s on one core) is built once and shared by the tests that measure it.
add_test(NAME calibration.packing COMMAND test_packing)
set_tests_properties(calibration.packing PROPERTIES TIMEOUT 900 LABELS slow)

add_executable(test_campaign test_campaign.cpp)
target_link_libraries(test_campaign PRIVATE splash_campaign GTest::gtest_main)
target_compile_definitions(test_campaign PRIVATE SPLASH_CAMPAIGNS_DIR="${PROJECT_SOURCE_DIR}/calibration/campaigns")
# One process: the tiny bed is poured once (cached in the temporary folder) and shared.
add_test(NAME calibration.campaign COMMAND test_campaign)
set_tests_properties(calibration.campaign PROPERTIES TIMEOUT 600)

add_executable(test_fit test_fit.cpp)
target_link_libraries(test_fit PRIVATE splash_fit GTest::gtest_main)
target_compile_definitions(test_fit PRIVATE SPLASH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_fit DISCOVERY_TIMEOUT 30)

add_test(NAME calibration.cli COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_calibrate_cli.sh"
                                      "$<TARGET_FILE:splash_calibrate>" "$<TARGET_FILE:splash_cli>"
                                      "${PROJECT_SOURCE_DIR}")
set_tests_properties(calibration.cli PROPERTIES TIMEOUT 300 LABELS slow)

add_test(NAME calibration.refit_shipped COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_refit_shipped.sh"
                                               "$<TARGET_FILE:splash_calibrate>" "${PROJECT_SOURCE_DIR}")
# dem2d-moist's refit with its 200 bootstrap refits and cross-validation takes 5.5 min of a core on a
# quiet machine and went past 10 min on a shared one: the timeout leaves it room.
set_tests_properties(calibration.refit_shipped PROPERTIES TIMEOUT 1500 LABELS slow)

add_executable(test_impact test_impact.cpp)
target_link_libraries(test_impact PRIVATE splash_protocol GTest::gtest_main)
add_test(NAME calibration.impact COMMAND test_impact)
set_tests_properties(calibration.impact PROPERTIES TIMEOUT 300)

add_executable(test_calibration test_calibration.cpp)
target_link_libraries(test_calibration PRIVATE splash_fit GTest::gtest_main)
target_compile_definitions(test_calibration PRIVATE SPLASH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_calibration DISCOVERY_TIMEOUT 30)

add_executable(test_cross_validation test_cross_validation.cpp)
target_link_libraries(test_cross_validation PRIVATE splash_fit GTest::gtest_main)
gtest_discover_tests(test_cross_validation DISCOVERY_TIMEOUT 30)

add_executable(test_broken_power_law test_broken_power_law.cpp)
target_link_libraries(test_broken_power_law PRIVATE splash_fit GTest::gtest_main)
gtest_discover_tests(test_broken_power_law DISCOVERY_TIMEOUT 30)

add_executable(test_cohesive_fit test_cohesive_fit.cpp)
target_link_libraries(test_cohesive_fit PRIVATE splash_fit GTest::gtest_main)
target_compile_definitions(test_cohesive_fit PRIVATE SPLASH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_cohesive_fit DISCOVERY_TIMEOUT 30)

add_executable(test_maximum_likelihood test_maximum_likelihood.cpp)
target_link_libraries(test_maximum_likelihood PRIVATE splash_fit GTest::gtest_main)
gtest_discover_tests(test_maximum_likelihood DISCOVERY_TIMEOUT 30)

add_executable(test_family_fit test_family_fit.cpp)
target_link_libraries(test_family_fit PRIVATE splash_fit GTest::gtest_main)
gtest_discover_tests(test_family_fit DISCOVERY_TIMEOUT 30)

add_executable(test_event_fit test_event_fit.cpp)
target_link_libraries(test_event_fit PRIVATE splash_fit GTest::gtest_main)
gtest_discover_tests(test_event_fit DISCOVERY_TIMEOUT 30)
# Every test here is labelled calibration; the three that take most of a minute are also slow
# (ctest -LE slow leaves them out).
set_property(DIRECTORY PROPERTY LABELS calibration)
