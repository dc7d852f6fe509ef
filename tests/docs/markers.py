"""The generated tables' place in a Markdown page: the text between its <!-- NAME:begin --> and
<!-- NAME:end --> lines, which the table scripts (tests/bench/race.py, tests/cross/agreement_table.py)
replace."""
import sys


def replace_between_markers(path, name, text):
    """Puts text between path's <!-- NAME:begin --> and <!-- NAME:end --> lines."""
    with open(path) as f:
        old = f.read()
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    if begin not in old or end not in old:
        sys.exit(f"{path}: no {begin} ... {end} markers")
    pre, rest = old.split(begin, 1)
    post = rest.split(end, 1)[1]
    with open(path, "w") as f:
        f.write(pre + begin + "\n" + text + end + post)
