# Campaigns: campaign files and the parallel resumable runner, which writes the results files.
find_package(Threads REQUIRED)
add_library(splash_campaign STATIC
  spec.cpp
  execution.cpp
  runner.cpp)
target_link_libraries(splash_campaign PUBLIC splash_protocol splash_results splash::splash_static Threads::Threads)
# The strict TOML table reader is shared with the runtime library's model files (src/internal).
target_link_libraries(splash_campaign PRIVATE splash::internal)
