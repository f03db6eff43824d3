# A test program written in C (no C++ in it), linked against the shared library as a C host would be.
add_executable(test_capi test_capi.c)
target_link_libraries(test_capi PRIVATE splash::splash m)
set_target_properties(test_capi PROPERTIES C_STANDARD 99 C_EXTENSIONS ON)
add_test(NAME capi.c_program COMMAND test_capi "${PROJECT_SOURCE_DIR}/models")
set_property(DIRECTORY PROPERTY LABELS runtime)
