#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# The layer check (ctest -L lint): every #include and every link against the tables of docs/architecture.md.
"""Fails when a source file includes, or a library links, what its layer may not use.

The tables are read from the architecture document:
  | folder | libraries | may use |           (the layer table)
  | library | headers | included only in |   (external libraries)
A file belongs to the longest folder of the layer table its path starts with; it may include
its own folder's headers and those of the folders (or single headers) its row lists. Files
under tests/ may include anything. With --links (the build's layer_links.txt), every library
of a folder may link only the libraries of the folders its row lists, and the table's library
column must name exactly the libraries the build defines there.
"""
import argparse
import fnmatch
import os
import re
import subprocess
import sys

FREE = "tests"  # the tests may use anything


def cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def ticked(cell):
    return re.findall(r"`([^`]+)`", cell)


def read_table(lines, header):
    """Rows (lists of cells) of the first table whose header row starts with `header`."""
    rows = []
    for i, line in enumerate(lines):
        if line.startswith("|") and [c.lower() for c in cells(line)][: len(header)] == header:
            for row in lines[i + 2 :]:
                if not row.startswith("|"):
                    break
                rows.append(cells(row))
            break
    return rows


class Layers:
    def __init__(self, doc):
        with open(doc, encoding="utf-8") as f:
            lines = f.read().splitlines()
        self.uses = {}  # folder -> set of folders and single headers it may use
        self.libraries = {}  # folder -> set of library names
        for row in read_table(lines, ["folder", "libraries", "may use"]):
            folder = ticked(row[0])[0]
            self.libraries[folder] = set(ticked(row[1]))
            self.uses[folder] = set(ticked(row[2]))
        self.external = []  # (header patterns, places)
        for row in read_table(lines, ["library", "headers", "included only in"]):
            self.external.append((ticked(row[1]), ticked(row[2])))
        if not self.uses:
            sys.exit(f"layers: {doc}: no table with the columns | folder | libraries | may use |")

    def folder_of(self, path):
        best = None
        for folder in self.uses:
            if path == folder or path.startswith(folder + "/"):
                if best is None or len(folder) > len(best):
                    best = folder
        return best

    def may_include(self, folder, header):
        """None when `folder` may include the project header `header`, else why not."""
        target = self.folder_of(header)
        if target is None:
            return f"{header} is in no folder of the layer table"
        if target == folder or target in self.uses[folder] or header in self.uses[folder]:
            return None
        allowed = ", ".join(sorted(self.uses[folder])) or "nothing else"
        return f"{folder} may use {allowed}"

    def may_include_external(self, path, header):
        for patterns, places in self.external:
            if any(header == p or (p.endswith("/") and header.startswith(p)) for p in patterns):
                if not any(matches(path, place) for place in places):
                    where = ", ".join(places) or "no product source"
                    return f"<{header}> is included only in {where}"
        return None


def matches(path, place):
    if any(c in place for c in "*?["):
        return fnmatch.fnmatchcase(path, place)
    return path == place or path.startswith(place.rstrip("/") + "/")


def source_files(root):
    try:
        out = subprocess.run(
            ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            cwd=root, check=True, capture_output=True).stdout.decode()
        files = [f for f in out.split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = [os.path.relpath(os.path.join(d, n), root)
                 for d, _, names in os.walk(root) for n in names]
    return sorted(f for f in files if f.endswith((".h", ".cpp")) and
                  os.path.isfile(os.path.join(root, f)))


INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def check_includes(layers, root):
    problems = []
    for path in source_files(root):
        folder = layers.folder_of(path)
        if folder == FREE:
            continue
        if folder is None:
            problems.append(f"{path}: in no folder of the layer table")
            continue
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                kind, header = m.groups()
                why = (layers.may_include(folder, header) if kind == '"'
                       else layers.may_include_external(path, header))
                if why:
                    problems.append(f"{path}:{number}: includes {header}: {why}")
    return problems


def read_links(path):
    """target -> (folder, exposed headers or None, linked names) from layer_links.txt."""
    targets = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            head, _, links = line.rstrip("\n").partition(": ")
            target, folder = head.split(" ", 1)
            headers = None
            if "[" in folder:
                folder, _, rest = folder.partition("[")
                headers = [folder + "/" + h for h in rest.rstrip("]").split(",") if h]
            targets[target] = (folder, headers, [l for l in links.split(" ") if l])
    return targets


def check_links(layers, links):
    problems = []
    defined = {}
    for target, (folder, _, _) in links.items():
        defined.setdefault(folder, set()).add(target)
    for folder, names in sorted(defined.items()):
        if folder == FREE:
            continue
        if folder not in layers.uses:
            problems.append(f"{folder}: defines {', '.join(sorted(names))} but is not in the table")
        elif names != layers.libraries[folder]:
            problems.append(f"{folder}: the build defines {', '.join(sorted(names))}; the table "
                            f"says {', '.join(sorted(layers.libraries[folder])) or 'none'}")
    for target, (folder, _, linked) in sorted(links.items()):
        if folder == FREE or folder not in layers.uses:
            continue
        for name in linked:
            if name not in links:
                continue  # a system or imported library: the external table governs its headers
            other, headers, _ = links[name]
            uses = layers.uses[folder]
            exposed = headers if headers else [other]
            if other == folder or other in uses or all(h in uses for h in exposed):
                continue
            problems.append(f"{target} ({folder}) links {name} ({other}): {folder} may use "
                            f"{', '.join(sorted(uses)) or 'nothing else'}")
    return problems


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")))
    parser.add_argument("--doc", help="the architecture document (default ROOT/docs/architecture.md)")
    parser.add_argument("--links", help="the build's layer_links.txt")
    args = parser.parse_args()
    doc = args.doc or os.path.join(args.root, "docs", "architecture.md")
    layers = Layers(doc)
    problems = check_includes(layers, args.root)
    if args.links:
        problems += check_links(layers, read_links(args.links))
    for p in problems:
        print(f"layers: {p}", file=sys.stderr)
    if problems:
        print(f"layers: {len(problems)} crossing(s) of the layer table in {doc}", file=sys.stderr)
        return 1
    print(f"layers: every include{' and link' if args.links else ''} keeps to {doc}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
