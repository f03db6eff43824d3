# splash_report: a calibration's report, drawn by the Python scripts beside this file. They evaluate the
# fitted and the paper's laws with the runtime library itself, through the Python package over the
# shared library (src/bindings/python).
add_library(splash_report STATIC report.cpp)
target_link_libraries(splash_report PUBLIC splash_fit)
add_dependencies(splash_report splash)
# The interpreter the scripts run under: SPLASH_PYTHON_INTERPRETER (CMakeLists.txt).
# Installed, the scripts go to PREFIX/share/splash/report and splash-calibrate finds them from where it
# is itself (PREFIX/bin); in the build tree it uses the source tree's.
set(SPLASH_INSTALLED_REPORT_DIR "${CMAKE_INSTALL_DATADIR}/splash/report")
# The installed package, for the scripts: in the interpreter's own folder they import it as they are;
# otherwise it is in SPLASH_PYTHON_DIR or the fallback, which splash-calibrate puts on PYTHONPATH.
if(SPLASH_PYTHON_DIR STREQUAL "")
  set(installed_python_dir "${SPLASH_PYTHON_FALLBACK_DIR}")
else()
  set(installed_python_dir "${SPLASH_PYTHON_DIR}")
endif()
file(RELATIVE_PATH SPLASH_BIN_TO_PREFIX "/root/${CMAKE_INSTALL_BINDIR}" "/root")
target_compile_definitions(splash_report PRIVATE
  SPLASH_REPORT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SPLASH_PYTHON_DIR="${PROJECT_SOURCE_DIR}/src/bindings/python"
  SPLASH_SHARED_LIBRARY="$<TARGET_FILE:splash>"
  SPLASH_PYTHON_INTERPRETER="${SPLASH_PYTHON_INTERPRETER}"
  SPLASH_BIN_TO_PREFIX="${SPLASH_BIN_TO_PREFIX}"
  SPLASH_INSTALLED_REPORT_DIR="${SPLASH_INSTALLED_REPORT_DIR}"
  SPLASH_INSTALLED_PYTHON_DIR="${installed_python_dir}")
file(GLOB report_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.py")
install(FILES ${report_scripts} DESTINATION "${SPLASH_INSTALLED_REPORT_DIR}")
