#!/usr/bin/env python3
"""The project's C++ layout, checked: every source and header under core/, system/, importers/,
exporters/, validate/, cli/ and tests/ must be as clang-format 16 writes it with .clang-format
(Google style, 4-space indent, 100 columns). Prints each file that is not, and exits 1; exits 0
when all are; exits 77 (the test is skipped) when clang-format-16 is not installed
(.ci/setup.sh installs it).

    tests/style/check_format.py ROOT
    tests/style/check_format.py --self-test

To fix a file: clang-format-16 -i FILE (or git clang-format-16 for the lines a change wrote).
"""
import pathlib
import shutil
import subprocess
import sys
import tempfile

TOPS = ("core", "system", "importers", "exporters", "validate", "cli", "tests")
SKIP = ("tests/fuzz/corpus", "tests/fuzz/regressions")  # inputs, not code
TOOL = "clang-format-16"


def sources(root):
    for top in TOPS:
        for path in sorted((root / top).rglob("*")):
            rel = path.relative_to(root).as_posix()
            if path.suffix in (".h", ".cpp") and path.is_file() and not rel.startswith(SKIP):
                yield path


def unformatted(root, tool):
    """The files under root that clang-format would change (it reads root/.clang-format)."""
    files = list(sources(root))
    bad = []
    for i in range(0, len(files), 50):
        chunk = files[i:i + 50]
        r = subprocess.run([tool, "--dry-run", "--style=file", *map(str, chunk)],
                           capture_output=True, text=True)
        for line in r.stderr.splitlines():
            # "path:line:col: warning: code should be clang-formatted [-Wclang-format-violations]"
            if "clang-format-violations" in line:
                path = line.split(":", 1)[0]
                rel = pathlib.Path(path).resolve().relative_to(root.resolve()).as_posix()
                if rel not in bad:
                    bad.append(rel)
    return bad, len(files)


def self_test(tool):
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        (root / ".clang-format").write_text(
            "BasedOnStyle: Google\nIndentWidth: 4\nColumnLimit: 100\nAccessModifierOffset: -2\n")
        (root / "core").mkdir()
        (root / "core/good.cpp").write_text("int F(int x) { return x + 1; }\n")
        (root / "core/bad.cpp").write_text("int  F(int x){return x+1;}\n")
        (root / "tests/fuzz/corpus").mkdir(parents=True)
        (root / "tests/fuzz/corpus/input.cpp").write_text("int  skipped ;\n")
        bad, files = unformatted(root, tool)
        if bad != ["core/bad.cpp"] or files != 2:
            print(f"self-test: expected only core/bad.cpp of 2 files, got {bad} of {files}")
            return 1
    print("self-test: the check reports the unformatted file and only it")
    return 0


def main():
    tool = shutil.which(TOOL)
    if tool is None:
        print(f"{TOOL} is not installed: skipped (.ci/setup.sh installs it)")
        return 77
    if sys.argv[1:] == ["--self-test"]:
        return self_test(tool)
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[6].strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1])
    bad, files = unformatted(root, tool)
    for rel in bad:
        print(f"{rel}: not as {TOOL} writes it (run: {TOOL} -i {rel})")
    print(f"{len(bad)} of {files} files not formatted")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
