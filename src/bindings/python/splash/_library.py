"""Finds and loads libsplash: $SPLASH_LIBRARY if set, else the copy installed with this package (the
relative path written at install time into _install.py), else the system's search path."""
import ctypes
import ctypes.util
import os


def _candidates():
    explicit = os.environ.get("SPLASH_LIBRARY")
    if explicit:
        yield explicit
        return
    try:
        from ._install import LIBRARY_FROM_PACKAGE  # written by `cmake --install`
        yield os.path.normpath(os.path.join(os.path.dirname(__file__), LIBRARY_FROM_PACKAGE))
    except ImportError:
        pass
    found = ctypes.util.find_library("splash")
    if found:
        yield found


def load_library():
    tried = []
    for path in _candidates():
        try:
            return ctypes.CDLL(path)
        except OSError as err:
            tried.append(f"{path} ({err})")
    raise ImportError("cannot load libsplash: " + ("; ".join(tried) if tried else "not found") +
                      ". Install the library, or set SPLASH_LIBRARY to the path of libsplash.so")
