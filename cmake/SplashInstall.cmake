# Install rules: the library (shared and static), headers, CLI, models, an exported CMake package
# (find_package(splash CONFIG) -> splash::splash, splash::splash_static) and a pkg-config file.
include(CMakePackageConfigHelpers)

set(SPLASH_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/splash")

install(TARGETS splash splash_static EXPORT splashTargets
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS splash_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# Bash completion, where bash-completion looks for it by the program's name (one script serves both CLIs).
install(FILES "${PROJECT_SOURCE_DIR}/src/cli/completion/splash.bash" DESTINATION "${CMAKE_INSTALL_DATADIR}/bash-completion/completions" RENAME splash)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/splash" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(FILES "${PROJECT_BINARY_DIR}/include/splash/version.hpp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/splash")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/models/" DESTINATION "${CMAKE_INSTALL_DATADIR}/splash/models"
        FILES_MATCHING PATTERN "*.toml")

install(EXPORT splashTargets NAMESPACE splash:: DESTINATION "${SPLASH_CMAKE_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/splashConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/splashConfig.cmake"
                              INSTALL_DESTINATION "${SPLASH_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/splashConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/splashConfig.cmake" "${PROJECT_BINARY_DIR}/splashConfigVersion.cmake"
        DESTINATION "${SPLASH_CMAKE_DIR}")

file(RELATIVE_PATH SPLASH_PC_TO_PREFIX "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
configure_file("${PROJECT_SOURCE_DIR}/cmake/splash.pc.in" "${PROJECT_BINARY_DIR}/splash.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/splash.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")

# The Fortran module (src/bindings/fortran): its library, module file, source and pkg-config file.
if(SPLASH_FORTRAN)
  install(TARGETS splash_fortran EXPORT splashTargets
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(FILES "${PROJECT_BINARY_DIR}/src/bindings/fortran/modules/splash.mod"
                "${PROJECT_BINARY_DIR}/src/bindings/fortran/modules/splash_events.mod"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/splash/fortran")
  install(FILES "${PROJECT_SOURCE_DIR}/src/bindings/fortran/splash.f90" "${PROJECT_SOURCE_DIR}/src/bindings/fortran/splash_events.f90"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/splash/fortran")
  configure_file("${PROJECT_SOURCE_DIR}/cmake/splash-fortran.pc.in" "${PROJECT_BINARY_DIR}/splash-fortran.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/splash-fortran.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
endif()
