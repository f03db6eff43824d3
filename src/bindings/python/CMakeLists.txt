# The Python package `splash` (ctypes over the C API): installed into
# PREFIX/lib/python3/dist-packages/splash, with the relative path from the package to the installed
# libsplash written into _install.py so that the installed copy finds its own library (relocatable).
set(SPLASH_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where the Python package is installed, relative to the prefix")
install(FILES splash/__init__.py splash/_capi.py splash/_events.py splash/_library.py splash/py.typed DESTINATION "${SPLASH_PYTHON_DIR}/splash")
install(CODE "
  file(RELATIVE_PATH rel \"\${CMAKE_INSTALL_PREFIX}/${SPLASH_PYTHON_DIR}/splash\"
       \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/libsplash.so.${PROJECT_VERSION_MAJOR}\")
  file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${SPLASH_PYTHON_DIR}/splash/_install.py\"
       \"# Written by cmake --install: where libsplash is, relative to this package.\\nLIBRARY_FROM_PACKAGE = '\${rel}'\\n\")
")
