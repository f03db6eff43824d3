# Installs the project into a temporary prefix, then builds and runs small consumers against that
# prefix only: a C++ program through find_package(splash CONFIG), a C program through pkg-config, the four
# examples (C, C++, Fortran, Python) printing the same numbers, and the Python package's tests.
add_test(NAME install.find_package_and_pkg_config
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh" "${PROJECT_BINARY_DIR}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/consumer")
set_tests_properties(install.find_package_and_pkg_config PROPERTIES TIMEOUT 300)
# pip install of the source tree into a fresh virtual environment (pyproject.toml, setup.py), then an import
# from outside the tree.
add_test(NAME install.pip_install COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_pip_install.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(install.pip_install PROPERTIES TIMEOUT 600 RESOURCE_LOCK source_tree_build)

# Every C, C++, Fortran and Python snippet in README.md, docs/ and examples/ built against an installed copy
# and run as written, with no warning (check_doc_snippets.py says how a fragment gets its context).
add_test(NAME install.doc_snippets
         COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_doc_snippets.py" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(install.doc_snippets PROPERTIES TIMEOUT 300)
set_property(DIRECTORY PROPERTY LABELS hosts)
