# The Python package `splash` (ctypes over the C API), installed where the installing interpreter
# (SPLASH_PYTHON_INTERPRETER) looks under the install prefix, decided at install time because the
# prefix is (install_dir.py; SPLASH_PYTHON_DIR overrides it), with the relative path from the package to
# the installed libsplash written into _install.py so that the installed copy finds its own library
# (the prefix can be moved).
set(package_files "${CMAKE_CURRENT_SOURCE_DIR}/splash/__init__.py" "${CMAKE_CURRENT_SOURCE_DIR}/splash/_capi.py"
    "${CMAKE_CURRENT_SOURCE_DIR}/splash/_events.py" "${CMAKE_CURRENT_SOURCE_DIR}/splash/_library.py"
    "${CMAKE_CURRENT_SOURCE_DIR}/splash/py.typed")
install(CODE "
  set(python_dir \"${SPLASH_PYTHON_DIR}\")
  if(python_dir STREQUAL \"\")
    execute_process(COMMAND \"${SPLASH_PYTHON_INTERPRETER}\" \"${CMAKE_CURRENT_SOURCE_DIR}/install_dir.py\"
                            \"\${CMAKE_INSTALL_PREFIX}\" \"${SPLASH_PYTHON_FALLBACK_DIR}\"
                    OUTPUT_VARIABLE python_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
    if(failed OR python_dir STREQUAL \"\")
      set(python_dir \"${SPLASH_PYTHON_FALLBACK_DIR}\")
    endif()
  endif()
  set(package \"\${CMAKE_INSTALL_PREFIX}/\${python_dir}/splash\")
  file(INSTALL ${package_files} DESTINATION \"\${package}\")
  file(RELATIVE_PATH rel \"\${package}\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/libsplash.so.${PROJECT_VERSION_MAJOR}\")
  file(WRITE \"\$ENV{DESTDIR}\${package}/_install.py\"
       \"# Written by cmake --install: where libsplash is, relative to this package.\\nLIBRARY_FROM_PACKAGE = '\${rel}'\\n\")
")
