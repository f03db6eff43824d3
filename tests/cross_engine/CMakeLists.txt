# The cross-engine check against LAMMPS (tests/cross_engine/lammps_impacts.cpp). Registered as a test
# when Debian's `lmp` is installed (scripts/setup installs it): six impacts on a small poured bed.
find_package(CLI11 CONFIG REQUIRED)
add_executable(lammps_impacts lammps_impacts.cpp)
target_link_libraries(lammps_impacts PRIVATE splash_protocol splash_results CLI11::CLI11)
find_program(SPLASH_LMP lmp)
if(SPLASH_LMP)
  add_test(NAME calibration.cross_engine_lammps
           COMMAND lammps_impacts "${SPLASH_LMP}" "${CMAKE_CURRENT_SOURCE_DIR}/in.impact" "${CMAKE_CURRENT_BINARY_DIR}/work")
  set_tests_properties(calibration.cross_engine_lammps PROPERTIES LABELS "calibration;slow")
  # Bring your own DEM: LAMMPS's impacts at four Fr and two angles written as a results folder, fitted by
  # splash-calibrate fit into a model the splash CLI evaluates.
  add_test(NAME calibration.fit_lammps_impacts
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_fit_lammps.sh" "$<TARGET_FILE:lammps_impacts>" "${SPLASH_LMP}"
                   "${CMAKE_CURRENT_SOURCE_DIR}/in.impact" "$<TARGET_FILE:splash_calibrate>" "$<TARGET_FILE:splash_cli>")
  set_tests_properties(calibration.fit_lammps_impacts PROPERTIES TIMEOUT 600 LABELS "calibration;slow")
endif()
