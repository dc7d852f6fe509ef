#!/usr/bin/env python3
"""The floors of the source tree, checked: every #include "..." of a project header must point at
the including file's own floor or one below it. Prints each include that runs upward or sideways
as file:line and exits 1; exits 0 when there are none.

    tests/layers/check_layers.py ROOT
    tests/layers/check_layers.py --self-test   (the check finds what it should, in a made-up tree)

The floors, from the bottom (CMakeLists.txt builds one static library per core floor, each
linking only the floors below it, so a call that runs upward also fails to link):

    core          the files directly in core/ (the mutants of the mutation tests)
    core/math, core/poly, core/expr, core/solvers, core/model, core/shapes, core/build, core/render
    system                 (running POV-Ray and Slurm, files written whole)
    importers, exporters   (side by side: neither includes the other)
    validate
    cli

Inside a folder, the files can have floors of their own (INNER): the POV-Ray reader's classes
each derive from the one below (TokenStream, ExprReader, TextureReader, ObjectReader, Parser),
and a file may include only the files of its own floor or below.
"""
import pathlib
import re
import sys

# Each floor's folders; a floor may include its own folders and those of every floor before it.
FLOORS = [
    ["core"], ["core/math"], ["core/poly"], ["core/expr"], ["core/solvers"], ["core/model"],
    ["core/shapes"], ["core/build"], ["core/render"], ["system"],
    ["importers", "exporters"], ["validate"], ["cli"],
]
# Floors inside a folder, from the bottom: file names without their extension.
INNER = {
    "importers/pov": ["pov_importer", "sdl_lexer", "sdl_function", "sdl_value", "sdl_stream",
                      "sdl_expr", "sdl_texture", "sdl_object", "sdl_parser"],
}
TOPS = ("core", "system", "importers", "exporters", "validate", "cli")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(path):
    """The floor folder that holds `path` (relative, with /), or None outside the floors."""
    parts = path.split("/")
    if parts[0] == "core":
        if len(parts) == 2:
            return "core"
        return "core/" + parts[1]
    return parts[0] if parts[0] in TOPS[1:] else None


def floor_index(folder):
    for i, floor in enumerate(FLOORS):
        if folder in floor:
            return i
    return None


def check_inner(rel, n, target):
    """The include of `target` at line n of `rel`, against the floors inside rel's folder."""
    folder, _, name = rel.rpartition("/")
    floors = INNER.get(folder)
    tfolder, _, tname = target.rpartition("/")
    if floors is None or tfolder != folder:
        return []
    mine, theirs = name.rsplit(".", 1)[0], tname.rsplit(".", 1)[0]
    if mine not in floors or theirs not in floors:
        return [f"{rel}:{n}: {mine if mine not in floors else theirs} is in no floor of {folder} "
                f"(INNER in tests/layers/check_layers.py)"]
    if floors.index(theirs) > floors.index(mine):
        return [f"{rel}:{n}: includes {target}, a floor above {name} in {folder}"]
    return []


def check(root):
    problems = []
    for top in TOPS:
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in (".h", ".cpp") or not path.is_file():
                continue
            rel = path.relative_to(root).as_posix()
            here = folder_of(rel)
            mine = floor_index(here)
            if mine is None:
                problems.append(f"{rel}:1: {here} is in no floor (tests/layers/check_layers.py)")
                continue
            for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m or not (root / m.group(1)).is_file():
                    continue  # a system header, or one found beside the file
                problems += check_inner(rel, n, m.group(1))
                there = folder_of(m.group(1))
                theirs = floor_index(there)
                if theirs is None:
                    continue
                if theirs > mine:
                    problems.append(f"{rel}:{n}: includes {m.group(1)}, from {there}, a floor "
                                    f"above {here}")
                elif theirs == mine and there != here and here != "core" and there != "core" \
                        and len(FLOORS[mine]) > 1:
                    problems.append(f"{rel}:{n}: includes {m.group(1)}: {there} and {here} "
                                    f"sit side by side")
    return problems


def self_test():
    """A small tree with one include of each kind; the check must name exactly the bad ones."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        files = {
            "core/mutation.h": "",
            "core/math/vecmath.h": '#include "core/mutation.h"\n',
            "core/model/scene.h": '#include "core/math/vecmath.h"\n#include <vector>\n',
            "core/shapes/torus.h": '#include "core/model/scene.h"\n',
            "core/shapes/blob.h": '#include "core/build/build.h"\n',         # upward
            "core/build/build.h": '#include "core/shapes/torus.h"\n',
            "core/render/render.cpp": '#include "importers/scene_file.h"\n',  # upward
            "importers/scene_file.h": '#include "core/build/build.h"\n',
            "importers/pov/reader.cpp": '#include "exporters/pov/writer.h"\n',  # sideways
            "exporters/pov/writer.h": '#include "core/model/scene.h"\n',
            "importers/pov/sdl_expr.h": '#include "importers/pov/sdl_stream.h"\n',
            "importers/pov/sdl_stream.h": '#include "importers/pov/sdl_object.h"\n',  # upward
            "importers/pov/sdl_object.h": "",
            "validate/compare.cpp": '#include "importers/scene_file.h"\n#include "cli/x.h"\n',
            "cli/x.h": '#include "validate/compare.h"\n',  # a file that does not exist
        }
        for name, text in files.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        got = [p.split(": ")[0] for p in check(root)]
        want = ["core/render/render.cpp:1", "core/shapes/blob.h:1", "importers/pov/reader.cpp:1",
                "importers/pov/sdl_stream.h:1", "validate/compare.cpp:2"]
        if sorted(got) != sorted(want):
            print(f"self-test: expected problems at {want}, got {check(root)}")
            return 1
        (root / "core/scene").mkdir()
        (root / "core/scene/x.h").write_text("")
        if not any("in no floor" in p for p in check(root)):
            print("self-test: a folder outside the floors was not reported")
            return 1
        (root / "importers/pov/sdl_extra.cpp").write_text('#include "importers/pov/sdl_expr.h"\n')
        if not any("sdl_extra is in no floor" in p for p in check(root)):
            print("self-test: a file outside a folder's inner floors was not reported")
            return 1
    print("self-test: the check reports upward, sideways and unknown-folder includes")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1]).resolve()
    problems = check(root)
    for p in problems:
        print(p)
    files = sum(1 for top in TOPS for p in (root / top).rglob("*") if p.suffix in (".h", ".cpp"))
    print(f"{len(problems)} includes against the floors in {files} files")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
