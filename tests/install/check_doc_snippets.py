#!/usr/bin/env python3
"""Compile and run every C, C++, Fortran and Python snippet of the docs against an installed copy.

check_doc_snippets.py BUILD_DIR REPO_ROOT: installs BUILD_DIR into a temporary prefix, then builds each
snippet against that prefix alone (pkg-config) and runs it with LD_LIBRARY_PATH unset.

A snippet is a fenced block tagged c, cpp, fortran or python in README.md, docs/ or examples/. It is
taken as written: the docs' text is the code that runs. What a fragment leaves undeclared (the arrays
a host already has, a bed opened in an earlier snippet) comes from an HTML comment just above the
block, invisible on the rendered page:

    <!-- snippet-context
    double fr[3] = {20.0, 40.0, 60.0};
    -->

The context runs first; the snippet runs inside a block of its own after it (C and C++ braces, a
Fortran BLOCK construct), so that it may declare what it uses. `#include` lines move to the top of
the file. A snippet fails when it does not compile without warnings (unused variables aside: a
snippet shows a result without using it), exits with a status other than 0, or writes to stderr (a
range warning, a message).
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

LANGUAGES = ("c", "cpp", "fortran", "python")
FENCE = re.compile(r"^```(\w*)\s*$")
WARNINGS_ALLOWED = ["-Wno-unused-variable", "-Wno-unused-but-set-variable"]


def snippets(path):
    """(line, language, context, code) of each tagged block in a markdown file."""
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening or not opening.group(1):
            i += 1
            continue
        language, start = opening.group(1), i
        i += 1
        while i < len(lines) and not FENCE.match(lines[i]):
            i += 1
        code = "\n".join(lines[start + 1:i]) + "\n"
        i += 1
        if language not in LANGUAGES:
            continue
        yield start + 1, language, context_above(lines, start), code


def context_above(lines, fence):
    """The body of a snippet-context comment that ends on the line just above the fence, or ""."""
    if fence == 0 or lines[fence - 1].strip() != "-->":
        return ""
    opening = fence - 1
    while opening > 0 and lines[opening].strip() != "<!-- snippet-context":
        opening -= 1
    if lines[opening].strip() != "<!-- snippet-context":
        return ""
    return "\n".join(lines[opening + 1:fence - 1])


def split_includes(text):
    lines = text.splitlines()
    includes = [line for line in lines if line.lstrip().startswith("#include")]
    rest = [line for line in lines if not line.lstrip().startswith("#include")]
    return includes, "\n".join(rest)


def c_family_program(context, code):
    context_includes, context_body = split_includes(context)
    code_includes, code_body = split_includes(code)
    includes = list(dict.fromkeys(context_includes + code_includes))
    return "\n".join(includes) + f"\nint main(void) {{\n{context_body}\n{{\n{code_body}\n}}\nreturn 0;\n}}\n"


def fortran_program(context, code):
    return ("program snippet\nuse, intrinsic :: iso_c_binding\nuse splash\nuse splash_events\nimplicit none\n"
            f"{context}\nblock\n{code}\nend block\nend program snippet\n")


def pkg_config(package, prefix):
    env = dict(os.environ, PKG_CONFIG_PATH=f"{prefix}/lib/pkgconfig")
    out = subprocess.run(["pkg-config", "--cflags", "--libs", package], env=env, check=True,
                         capture_output=True, text=True)
    return out.stdout.split()


def build_command(language, source, binary, prefix):
    if language == "c":
        return ["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", *WARNINGS_ALLOWED, str(source),
                *pkg_config("splash", prefix), "-lm", "-o", str(binary)]
    if language == "cpp":
        return ["c++", "-std=c++17", "-Wall", "-Wextra", "-Werror", *WARNINGS_ALLOWED, str(source),
                *pkg_config("splash", prefix), "-o", str(binary)]
    return ["gfortran", "-std=f2008", "-Wall", "-Werror", "-Wno-unused-variable", "-Wno-unused-dummy-argument",
            str(source), *pkg_config("splash-fortran", prefix), "-o", str(binary)]


def run_snippet(language, context, code, prefix, work):
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "PYTHONPATH")}
    if language == "python":
        source = work / "snippet.py"
        source.write_text(f"{context}\n{code}")
        env["PYTHONPATH"] = f"{prefix}/lib/python3/dist-packages"
        command = ["/usr/bin/python3", str(source)]
    else:
        suffix = {"c": ".c", "cpp": ".cpp", "fortran": ".f90"}[language]
        source = work / f"snippet{suffix}"
        program = fortran_program(context, code) if language == "fortran" else c_family_program(context, code)
        source.write_text(program)
        binary = work / "snippet"
        built = subprocess.run(build_command(language, source, binary, prefix), capture_output=True, text=True,
                               cwd=work)
        if built.returncode != 0 or built.stderr:
            return f"does not build without warnings:\n{built.stderr}{built.stdout}\n--- as compiled:\n{program}"
        command = [str(binary)]
    ran = subprocess.run(command, capture_output=True, text=True, env=env, cwd=work, timeout=60)
    if ran.returncode != 0 or ran.stderr:
        return f"exit status {ran.returncode}, stderr:\n{ran.stderr}"
    return None


def main():
    build, root = sys.argv[1], pathlib.Path(sys.argv[2])
    with tempfile.TemporaryDirectory() as prefix:
        subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
        return check_pages(pathlib.Path(prefix), root)


def check_pages(prefix, root):
    pages = [root / "README.md", *sorted((root / "docs").rglob("*.md")), *sorted((root / "examples").rglob("*.md"))]
    failures, counts = [], {language: 0 for language in LANGUAGES}
    fortran = (prefix / "lib/pkgconfig/splash-fortran.pc").exists()
    for page in pages:
        for line, language, context, code in snippets(page):
            if language == "fortran" and not fortran:
                continue
            counts[language] += 1
            with tempfile.TemporaryDirectory() as work:
                problem = run_snippet(language, context, code, prefix, pathlib.Path(work))
            if problem:
                failures.append(f"{page.relative_to(root)}:{line} ({language}) {problem}")
    summary = ", ".join(f"{count} {language}" for language, count in counts.items())
    if failures:
        print("\n\n".join(failures))
        print(f"doc snippets: {len(failures)} of ({summary}) fail")
        return 1
    if sum(counts.values()) == 0:
        print("doc snippets: none found")
        return 1
    print(f"doc snippets: all of {summary} build and run without a warning")
    return 0


if __name__ == "__main__":
    sys.exit(main())
