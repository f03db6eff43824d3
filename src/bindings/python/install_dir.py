"""install_dir.py PREFIX FALLBACK: the folder, relative to PREFIX, where this interpreter looks for
packages under PREFIX (Debian's python3: lib/python3.11/dist-packages for /usr/local,
lib/python3/dist-packages for /usr), or FALLBACK when it searches none there. Run by `cmake --install`
(src/bindings/python/CMakeLists.txt) with the interpreter that will import the package."""
import os
import sys

prefix, fallback = os.path.realpath(sys.argv[1]), sys.argv[2]
for entry in sys.path:
    if entry.endswith(("dist-packages", "site-packages")):
        real = os.path.realpath(entry)
        if real.startswith(prefix + os.sep):
            print(os.path.relpath(real, prefix))
            break
else:
    print(fallback)
