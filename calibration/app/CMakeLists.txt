find_package(CLI11 CONFIG REQUIRED)
add_executable(splash_calibrate main.cpp fit_command.cpp)
target_link_libraries(splash_calibrate PRIVATE splash_fit splash_campaign splash::internal CLI11::CLI11)
set_target_properties(splash_calibrate PROPERTIES OUTPUT_NAME splash-calibrate)
install(TARGETS splash_calibrate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# The reports evaluate the fitted and the paper's laws with the runtime library itself, through the
# Python package over the shared library (src/python).
add_dependencies(splash_calibrate splash)
target_compile_definitions(splash_calibrate PRIVATE
  SPLASH_REPORT_DIR="${PROJECT_SOURCE_DIR}/calibration/report"
  SPLASH_PYTHON_DIR="${PROJECT_SOURCE_DIR}/src/python"
  SPLASH_SHARED_LIBRARY="$<TARGET_FILE:splash>")
