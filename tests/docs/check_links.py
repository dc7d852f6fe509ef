#!/usr/bin/env python3
"""Checks that every relative Markdown link resolves: README.md, docs/**/*.md and tests/**/*.md.

    python3 tests/docs/check_links.py [ROOT]      (ROOT: the repository, default this checkout)

A link is `[text](target)`, `![alt](target)`, a reference definition `[label]: target`, or an
HTML `href="..."` / `src="..."`, outside code spans and fenced code blocks. Links with a scheme
(`https:`, `mailto:`) are not checked. The path part must name a file or folder, relative to the
linking file (a leading `/` means the repository root); an `#anchor` into a Markdown file (or into
the linking file itself, `#anchor` alone) must be one of its headings' anchors as GitHub makes them:
the heading's text as rendered (code spans keep their text, emphasis marks and links' targets go),
lower-cased, every character that is not a letter, a digit, a mark, `_`, `-` or a space removed,
spaces turned into `-`, and `-1`, `-2`, ... appended to repeats; `<a name="...">` and `id="..."`
count too. Anchors into other kinds of file (`file.cpp#L10`) are not checked.

Prints `file:line: broken link 'target' (why)` for each one and exits 1 if there is any, else
prints how many links it checked and exits 0. Python 3 standard library only.
"""
import os
import re
import sys
import unicodedata
from urllib.parse import unquote

FENCE = re.compile(r"^\s{0,3}(`{3,}|~{3,})")
ATX = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
SETEXT = re.compile(r"^\s{0,3}(=+|-+)\s*$")
INLINE_LINK = re.compile(r"!?\[((?:[^\[\]]|\[[^\[\]]*\])*)\]\(\s*(<[^>]*>|[^\s()]*(?:\([^\s()]*\)[^\s()]*)*)"
                         r"(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REF_DEF = re.compile(r"^\s{0,3}\[([^\]]+)\]:\s*(<[^>]*>|\S+)")
HTML_ATTR = re.compile(r"""\b(?:href|src)\s*=\s*["']([^"']*)["']""", re.I)
HTML_ANCHOR = re.compile(r"""<a\s[^>]*\bname\s*=\s*["']([^"']+)["']|\bid\s*=\s*["']([^"']+)["']""", re.I)
CODE_SPAN = re.compile(r"(`+)(.+?)(?<!`)\1(?!`)")
SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def markdown_files(root):
    out = [os.path.join(root, "README.md")] if os.path.isfile(os.path.join(root, "README.md")) else []
    for top in ("docs", "tests"):
        for d, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = sorted(x for x in dirs if not x.startswith("."))
            out += [os.path.join(d, f) for f in sorted(files) if f.endswith(".md")]
    return out


def lines_outside_fences(text):
    """(line number, line) for every line outside fenced code blocks."""
    fence = None
    for n, line in enumerate(text.split("\n"), 1):
        m = FENCE.match(line)
        if fence:
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence) \
                    and not line.strip()[len(m.group(1)):].strip():
                fence = None
            continue
        if m:
            fence = m.group(1)
            continue
        yield n, line


def rendered_text(heading):
    """The text GitHub renders for a heading's Markdown: code spans verbatim, no emphasis marks,
    links and images by their text, no HTML tags."""
    pieces, pos = [], 0
    for m in CODE_SPAN.finditer(heading):
        pieces.append(("text", heading[pos:m.start()]))
        pieces.append(("code", m.group(2).strip() if m.group(2).strip() else m.group(2)))
        pos = m.end()
    pieces.append(("text", heading[pos:]))
    out = []
    for kind, s in pieces:
        if kind == "text":
            s = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", s)
            s = re.sub(r"<[^>]+>", "", s)
            s = s.replace("\\", "")
            s = re.sub(r"\*+", "", s)
            s = re.sub(r"(?<![A-Za-z0-9])_+|_+(?![A-Za-z0-9])", "", s)
        out.append(s)
    return "".join(out)


def slug(text):
    keep = []
    for ch in text.lower():
        cat = unicodedata.category(ch)
        if ch == " ":
            keep.append("-")
        elif ch == "-" or cat[0] in "LMN" or cat == "Pc":
            keep.append(ch)
    return "".join(keep)


def anchors_of(text):
    seen, out = {}, set()
    lines = list(lines_outside_fences(text))
    for i, (n, line) in enumerate(lines):
        title = None
        m = ATX.match(line)
        if m:
            title = m.group(2)
        elif i + 1 < len(lines) and lines[i + 1][0] == n + 1 and SETEXT.match(lines[i + 1][1]) \
                and line.strip() and not re.match(r"^\s{0,3}([#>|*+-]|\d+[.)]\s)", line):
            title = line.strip()
        if title is not None:
            base = slug(rendered_text(title))
            k = seen.get(base, 0)
            seen[base] = k + 1
            out.add(base if k == 0 else f"{base}-{k}")
        for m in HTML_ANCHOR.finditer(line):
            out.add(m.group(1) or m.group(2))
    return out


def links_of(text):
    """(line number, target) of every link outside code."""
    for n, line in lines_outside_fences(text):
        plain = CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)
        m = REF_DEF.match(plain)
        if m:
            yield n, m.group(2)
            continue
        for m in INLINE_LINK.finditer(plain):
            yield n, m.group(2)
        for m in HTML_ATTR.finditer(plain):
            yield n, m.group(1)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    anchor_cache = {}

    def anchors(path):
        if path not in anchor_cache:
            with open(path, encoding="utf-8") as f:
                anchor_cache[path] = anchors_of(f.read())
        return anchor_cache[path]

    broken, checked = [], 0
    for md in markdown_files(root):
        with open(md, encoding="utf-8") as f:
            text = f.read()
        rel = os.path.relpath(md, root)
        for n, target in links_of(text):
            target = target.strip()
            if target.startswith("<") and target.endswith(">"):
                target = target[1:-1]
            if not target or SCHEME.match(target) or target.startswith("//"):
                continue
            checked += 1
            path, _, anchor = target.partition("#")
            path = unquote(path)
            if not path:
                dest = md
            elif path.startswith("/"):
                dest = os.path.normpath(os.path.join(root, path.lstrip("/")))
            else:
                dest = os.path.normpath(os.path.join(os.path.dirname(md), path))
            if not os.path.exists(dest):
                broken.append(f"{rel}:{n}: broken link '{target}' (no such file: "
                              f"{os.path.relpath(dest, root)})")
                continue
            if anchor and dest.endswith(".md") and os.path.isfile(dest):
                if unquote(anchor) not in anchors(dest):
                    broken.append(f"{rel}:{n}: broken link '{target}' (no heading with the anchor "
                                  f"'#{anchor}' in {os.path.relpath(dest, root)})")
    for b in broken:
        print(b)
    if broken:
        print(f"{len(broken)} broken of {checked} relative links", file=sys.stderr)
        return 1
    print(f"{checked} relative links, all resolve")
    return 0


if __name__ == "__main__":
    sys.exit(main())
