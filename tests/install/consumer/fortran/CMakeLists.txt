# A Fortran project through the CMake package (docs/hosts/fortran.md): the example, linked to
# splash::splash_fortran, which must find libsplash at run time without LD_LIBRARY_PATH.
cmake_minimum_required(VERSION 3.25)
project(splash_consumer_fortran LANGUAGES Fortran)
find_package(splash 0.1 CONFIG REQUIRED)
add_executable(stream_fortran "${EXAMPLES_DIR}/fortran/stream.f90")
target_link_libraries(stream_fortran PRIVATE splash::splash_fortran)
