# The Fortran module under floating-point traps (issue: Hosts).
add_executable(test_splash_fortran test_splash_fortran.f90)
target_link_libraries(test_splash_fortran PRIVATE splash::splash_fortran)
# Exact comparisons are the point: batched and scalar calls must agree to the bit.
target_compile_options(test_splash_fortran PRIVATE -ffpe-trap=invalid,zero,overflow -Wno-compare-reals)
add_test(NAME fortran.module_under_fp_traps COMMAND test_splash_fortran)
set_property(DIRECTORY PROPERTY LABELS hosts)
