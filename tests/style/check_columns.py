#!/usr/bin/env python3
"""The project's column limit (100, .clang-format's ColumnLimit), checked: prints every line of a
C++ source or header under core/, system/, importers/, exporters/, validate/, cli/ and tests/
that is longer, as file:line: N columns, and exits 1; exits 0 when there is none. Columns are
characters, so a line of UTF-8 mathematics counts as it shows.

    tests/style/check_columns.py ROOT
    tests/style/check_columns.py --self-test

check_format.py holds the whole layout to clang-format 16's; this check needs no tool and names
the line.
"""
import pathlib
import sys
import tempfile

LIMIT = 100
TOPS = ("core", "system", "importers", "exporters", "validate", "cli", "tests")
SKIP = ("tests/fuzz/corpus", "tests/fuzz/regressions")  # inputs, not code


def check(root):
    problems, files = [], 0
    for top in TOPS:
        for path in sorted((root / top).rglob("*")):
            rel = path.relative_to(root).as_posix()
            if path.suffix not in (".h", ".cpp") or not path.is_file() or rel.startswith(SKIP):
                continue
            files += 1
            text = path.read_text(encoding="utf-8", errors="replace")
            for n, line in enumerate(text.split("\n"), 1):
                if len(line) > LIMIT:
                    problems.append(f"{rel}:{n}: {len(line)} columns (the limit is {LIMIT})")
    return problems, files


def self_test():
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        (root / "core").mkdir()
        (root / "core/ok.h").write_text("// " + "é" * (LIMIT - 3) + "\n")  # 100 characters
        (root / "core/long.cpp").write_text("int x;\n" + "x" * (LIMIT + 1) + "\n")
        (root / "tests/fuzz/corpus").mkdir(parents=True)
        (root / "tests/fuzz/corpus/input.cpp").write_text("y" * 500)
        problems, _ = check(root)
        if [p.split(": ")[0] for p in problems] != ["core/long.cpp:2"]:
            print(f"self-test: expected one line over the limit, core/long.cpp:2; got {problems}")
            return 1
    print("self-test: the check finds the long line and nothing else")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print("usage: check_columns.py ROOT | --self-test", file=sys.stderr)
        return 2
    problems, files = check(pathlib.Path(sys.argv[1]).resolve())
    for p in problems:
        print(p)
    print(f"{len(problems)} lines over {LIMIT} columns in {files} files")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
