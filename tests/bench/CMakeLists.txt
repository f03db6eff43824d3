# Benchmarks measure; they never fail a build and are not part of ctest. Run: build/release/tests/bench/bench_ejecta
find_package(benchmark CONFIG REQUIRED)
add_executable(bench_ejecta bench_ejecta.cpp)
target_link_libraries(bench_ejecta PRIVATE splash::splash benchmark::benchmark)

add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE splash_protocol benchmark::benchmark)

add_executable(bench_sampling bench_sampling.cpp)
target_link_libraries(bench_sampling PRIVATE splash::splash benchmark::benchmark)

add_executable(bench_events bench_events.cpp)
target_link_libraries(bench_events PRIVATE splash::splash benchmark::benchmark)
