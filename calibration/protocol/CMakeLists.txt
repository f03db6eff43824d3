# Protocols that drive the DEM: packing, cohesion activation, packing files (impacts come with campaigns).
add_library(splash_protocol STATIC
  packing.cpp
  packing_file.cpp
  impact.cpp)
# Its impacts report in the plain records of the results (calibration/results/records.hpp).
target_link_libraries(splash_protocol PUBLIC splash_dem splash_results)
