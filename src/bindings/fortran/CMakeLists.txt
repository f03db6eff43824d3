# The Fortran modules `splash` (splash.f90: models, means) and `splash_events` (splash_events.f90:
# generators, sampling, moments), over the C API, as a small library libsplash_fortran. Their
# .mod files are compiler-specific: they are installed for the compiler that built them, and the sources beside
# them so that a host with another Fortran compiler can compile the modules itself.
add_library(splash_fortran SHARED splash.f90 splash_events.f90)
set_target_properties(splash_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/modules"
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME splash_fortran
  # Installed beside libsplash: it finds it there, wherever the prefix is, without LD_LIBRARY_PATH.
  INSTALL_RPATH "$ORIGIN")
target_include_directories(splash_fortran PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/modules>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/splash/fortran>")
target_link_libraries(splash_fortran PUBLIC splash)
add_library(splash::splash_fortran ALIAS splash_fortran)
