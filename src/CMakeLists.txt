# The runtime library (shared and static, from one set of objects) and the splash CLI.

find_path(SPLASH_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED
          DOC "toml++ headers (Debian: libtomlplusplus-dev), used header-only inside the library")

# ---- built-in models: every shipped model file, compiled in ----------------------------------------
file(GLOB SPLASH_MODEL_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.toml")
list(SORT SPLASH_MODEL_FILES)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPLASH_MODEL_FILES})
set(SPLASH_BUILTIN_MODEL_ENTRIES "")
foreach(model_file IN LISTS SPLASH_MODEL_FILES)
  get_filename_component(model_name "${model_file}" NAME_WE)
  file(READ "${model_file}" model_text)
  string(APPEND SPLASH_BUILTIN_MODEL_ENTRIES
         "    {\"${model_name}\", \"${model_name}.toml\", R\"splash_model(${model_text})splash_model\"},\n")
endforeach()
configure_file(model/builtin_models.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp" @ONLY)
configure_file("${PROJECT_SOURCE_DIR}/include/splash/version.hpp.in"
               "${PROJECT_BINARY_DIR}/include/splash/version.hpp" @ONLY)

# Boost.Math (distributions) is header-only: its headers are a private build dependency, never a link
# or an installed-interface dependency.
find_package(Boost 1.74 REQUIRED)

# ---- the library ------------------------------------------------------------------------------------
# One folder a concept: laws/ (the formulas and their checks), model/ (models and their files),
# distributions/ (the families and their draws), events/ (splash events: the sampler and the moments of
# each family kind), c_api/ (the C boundary); bindings/ over the C API, cli/ over the C++ API, and
# internal/, what the CLIs, the calibration and the tests may use (docs/architecture.md).
add_library(splash_objects OBJECT
  laws/errors.cpp
  laws/validate.cpp
  laws/laws.cpp
  laws/units.cpp
  distributions/distributions.cpp
  distributions/sampling.cpp
  events/event.cpp
  events/ejecta_draws.cpp
  events/moments.cpp
  events/means_table.cpp
  events/comsalt_moments.cpp
  events/comsalt_bound.cpp
  model/model_file.cpp
  model/model_writer.cpp
  model/toml_writer.cpp
  model/model.cpp
  model/uncertainty_bands.cpp
  c_api/c_api.cpp
  c_api/c_api_sampling.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp")
target_include_directories(splash_objects
  PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
    "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}"
    "${CMAKE_CURRENT_SOURCE_DIR}/internal"
    ${Boost_INCLUDE_DIRS}
    "${SPLASH_TOMLPP_INCLUDE_DIR}")
target_compile_definitions(splash_objects PRIVATE SPLASH_BUILDING_SHARED)
# The batched evaluators and the ejecta's draws are written to vectorise: `omp simd` loops (no OpenMP
# runtime is linked), and no FP trap semantics inside the loops, which they never rely on (the C API
# masks traps around every call anyway). Limited to the files that hold those loops.
# No FMA contraction, so the AVX clones of the hot loops give the same bits as the scalar path.
set_source_files_properties(model/model.cpp events/ejecta_draws.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-fno-trapping-math;-ffp-contract=off")

foreach(kind IN ITEMS shared static)
  if(kind STREQUAL "shared")
    set(target splash)
    add_library(${target} SHARED $<TARGET_OBJECTS:splash_objects>)
    set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  else()
    set(target splash_static)
    add_library(${target} STATIC $<TARGET_OBJECTS:splash_objects>)
    target_compile_definitions(${target} INTERFACE SPLASH_STATIC)
    # The archive holds C++: a program linked by a C or Fortran compiler needs libstdc++ named.
    target_link_libraries(${target} INTERFACE "$<$<NOT:$<LINK_LANGUAGE:CXX>>:stdc++>")
  endif()
  set_target_properties(${target} PROPERTIES OUTPUT_NAME splash EXPORT_NAME ${target})
  target_include_directories(${target} PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
    "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_compile_features(${target} INTERFACE cxx_std_17)
  target_link_libraries(${target} PRIVATE m)
  add_library(splash::${target} ALIAS ${target})
endforeach()

# ---- the internal interface ------------------------------------------------------------------------
# What the CLIs, the calibration and the tests may use of the library's internals: the headers in
# src/internal/ and nothing else of src/. The toml++ reader is compiled header-only wherever it is
# included. Its users link splash_static (or the shared library, for header-only helpers).
add_library(splash_internal INTERFACE)
target_include_directories(splash_internal INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/internal"
  "${PROJECT_SOURCE_DIR}/include"
  "${PROJECT_BINARY_DIR}/include"
  ${Boost_INCLUDE_DIRS}
  "${SPLASH_TOMLPP_INCLUDE_DIR}")
add_library(splash::internal ALIAS splash_internal)

# ---- the Fortran module -------------------------------------------------------------------------------
if(SPLASH_FORTRAN)
  add_subdirectory(bindings/fortran)
endif()

# ---- the Python package --------------------------------------------------------------------------------
if(SPLASH_PYTHON)
  add_subdirectory(bindings/python)
endif()

# ---- the CLI ----------------------------------------------------------------------------------------
# The commit the CLIs are built from, for their --version: rewritten at every build, only when it changed.
add_custom_target(splash_build_id
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUTPUT=${SPLASH_BUILD_ID_DIR}/splash_build_id.hpp"
          -P "${PROJECT_SOURCE_DIR}/cmake/SplashBuildId.cmake"
  BYPRODUCTS "${SPLASH_BUILD_ID_DIR}/splash_build_id.hpp"
  COMMENT "The source tree's commit, for --version")
find_package(CLI11 CONFIG REQUIRED)
# The parsers of the CLI's value flags (sweeps, speed distributions): a library of their own so that
# the fuzzing harness (tests/fuzz) drives exactly what the CLI runs.
add_library(splash_cli_values STATIC cli/sweep.cpp cli/speed_distribution.cpp)
target_link_libraries(splash_cli_values PUBLIC splash::splash_static splash::internal)
add_executable(splash_cli
  cli/main.cpp
  cli/table_writer.cpp
  cli/impact_options.cpp
  cli/eval_command.cpp
  cli/models_command.cpp
  cli/sample_command.cpp
  cli/moments_command.cpp)
target_link_libraries(splash_cli PRIVATE splash_cli_values splash::splash_static splash::internal CLI11::CLI11)
set_target_properties(splash_cli PROPERTIES OUTPUT_NAME splash)
add_dependencies(splash_cli splash_build_id)
target_include_directories(splash_cli PRIVATE "${SPLASH_BUILD_ID_DIR}")
