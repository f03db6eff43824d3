# splash_report: a calibration's report, drawn by the Python scripts beside this file. They evaluate the
# fitted and the paper's laws with the runtime library itself, through the Python package over the
# shared library (src/bindings/python).
add_library(splash_report STATIC report.cpp)
target_link_libraries(splash_report PUBLIC splash_fit)
add_dependencies(splash_report splash)
target_compile_definitions(splash_report PRIVATE
  SPLASH_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SPLASH_PYTHON_DIR="${PROJECT_SOURCE_DIR}/src/bindings/python"
  SPLASH_SHARED_LIBRARY="$<TARGET_FILE:splash>")
