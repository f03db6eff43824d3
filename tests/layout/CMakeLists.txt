# The code's boundaries (docs/architecture.md): the include rules here; the link rules are checked at
# configure time (cmake/SplashBoundaries.cmake).
add_test(NAME layout.includes COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py" "${PROJECT_SOURCE_DIR}")
set_property(DIRECTORY PROPERTY LABELS layout)
