# splash-calibrate's MPI runs, when the build has them (calibration/cluster).
if(TARGET splash_cluster)
  add_test(NAME cluster.mpi_run COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_run.sh"
                                        "$<TARGET_FILE:splash_calibrate>" "${MPIEXEC_EXECUTABLE}")
  set_tests_properties(cluster.mpi_run PROPERTIES TIMEOUT 300 LABELS cluster)
endif()
