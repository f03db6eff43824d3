# splash_dem: the embedded 2D DEM engine. It knows nothing of splash, files or command lines.
add_library(splash_dem STATIC
  world.cpp
  pair_geometry.cpp
  integration.cpp
  vtk_writer.cpp)
target_include_directories(splash_dem PUBLIC "${PROJECT_SOURCE_DIR}/calibration")
target_compile_features(splash_dem PUBLIC cxx_std_20)
# The vectorised passes (vector_clones.hpp) vectorise only when FP traps need not be kept and sqrt
# need not set errno; without FMA contraction their clones give the bits of scalar code.
set_source_files_properties(pair_geometry.cpp integration.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno;-ffp-contract=off")
