# Writes OUTPUT, a header defining SPLASH_BUILD_COMMIT: the source tree's commit (git describe, with
# "-dirty" for uncommitted changes), or "unknown" outside a git checkout. Run at every build
# (src/CMakeLists.txt, target splash_build_id), it rewrites the file only when the commit changed,
# so nothing recompiles otherwise.
#   cmake -DSOURCE_DIR=... -DOUTPUT=... -P SplashBuildId.cmake
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(text "// Generated at build time by cmake/SplashBuildId.cmake: the commit the CLIs were built from.\n#define SPLASH_BUILD_COMMIT \"${commit}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
