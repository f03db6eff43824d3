# A C-only project linking the static library through the CMake package: CMake links it with the C
# compiler, so the package must name libstdc++ itself.
cmake_minimum_required(VERSION 3.25)
project(splash_consumer_c_static LANGUAGES C)
find_package(splash 0.1 CONFIG REQUIRED)
add_executable(consumer_c_static ../consumer.c)
target_link_libraries(consumer_c_static PRIVATE splash::splash_static)
