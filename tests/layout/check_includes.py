#!/usr/bin/python3
"""The include boundaries of docs/architecture.md, checked over the source tree.

1. Nothing outside src/ includes a header of src/ except those of src/internal/ (the internal
   target): the runtime's other internals cannot be reached by accident.
2. No file under calibration/fit/ or calibration/results/ includes a header of the engine
   (calibration/dem/), the protocols or the campaign runner: the fit reads results files only.

usage: check_includes.py SOURCE_DIR   (prints each violation; exits 1 if there is one)
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.MULTILINE)
SOURCES = (".cpp", ".hpp", ".h", ".c", ".cpp.in")


def sources(root, folder):
    for dirpath, _, files in os.walk(os.path.join(root, folder)):
        for name in files:
            if name.endswith(SOURCES):
                yield os.path.join(dirpath, name)


def includes(path):
    with open(path, encoding="utf-8") as f:
        return INCLUDE.findall(f.read())


def main():
    root = os.path.abspath(sys.argv[1])
    src, internal = os.path.join(root, "src"), os.path.join(root, "src", "internal")
    private = set()  # src/ headers outside src/internal, by their path below src/ and their name
    for path in sources(root, "src"):
        if path.endswith((".hpp", ".h")) and not path.startswith(internal + os.sep):
            rel = os.path.relpath(path, src)
            private.update({rel, os.path.basename(rel)})
    public = {name for name in os.listdir(internal)}
    problems = []
    for folder in ("calibration", "tests", "examples"):
        for path in sources(root, folder):
            here = os.path.dirname(path)
            for inc in includes(path):
                if os.path.exists(os.path.join(here, inc)) or inc in public:
                    continue  # beside the file, or through the internal target
                if inc in private or os.path.basename(inc) in private or "src/" in inc:
                    problems.append(f"{os.path.relpath(path, root)}: includes src/ header \"{inc}\" (only src/internal/ is reachable)")
    engine = ("dem/", "protocol/", "campaign/")
    for folder in ("calibration/fit", "calibration/results", "calibration/report"):
        for path in sources(root, folder):
            for inc in includes(path):
                if inc.startswith(engine):
                    problems.append(f"{os.path.relpath(path, root)}: includes \"{inc}\" (the fit reads results files, never the engine)")
    for p in problems:
        print(p)
    print(f"{len(problems)} include boundary violations")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
