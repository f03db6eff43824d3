# splash-calibrate: parses the command line and calls the campaign, fit and report libraries, one file
# per subcommand.
find_package(CLI11 CONFIG REQUIRED)
add_executable(splash_calibrate main.cpp run_command.cpp merge_command.cpp fit_command.cpp)
target_link_libraries(splash_calibrate PRIVATE splash_campaign splash_report splash::internal CLI11::CLI11)
if(TARGET splash_cluster)
  target_link_libraries(splash_calibrate PRIVATE splash_cluster)
  target_compile_definitions(splash_calibrate PRIVATE SPLASH_HAVE_MPI=1)
endif()
set_target_properties(splash_calibrate PROPERTIES OUTPUT_NAME splash-calibrate)
add_dependencies(splash_calibrate splash_build_id)
target_include_directories(splash_calibrate PRIVATE "${SPLASH_BUILD_ID_DIR}")
install(TARGETS splash_calibrate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES "${PROJECT_SOURCE_DIR}/src/cli/completion/splash.bash"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/bash-completion/completions" RENAME splash-calibrate)
