#!/usr/bin/env python3
"""check_layers.py SOURCE: every #include in src/ keeps the layer rules of docs/architecture.md.

The rules are read from the page itself (its "Layers and rooms" block of `folder -> allowed`
lines), so the page and this check cannot disagree. Fails, one line each, when
- a file includes a header of eggshade's from a folder its own folder may not use;
- a file includes a third-party library (GL, EGL, GLFW, Dear ImGui, the browser, CLI11, X11,
  fontconfig) that its folder may not use;
- the rules have a cycle between folders, or the files' includes have a cycle between files;
- a folder of src/ holding code is in no rule (a new room must say what it may use);
- a file of src/ or shaders/ is longer than MAX_LINES (docs/development.md: a longer file is
  two files, split by what its parts are about).
The build holds the eggshade part too (each library's headers are on the include path of what
links it alone: eggshade_publish_headers in CMakeLists.txt); this check also covers the
third-party headers on the system's path and the cycles, which no include path can refuse.
"""
import os
import re
import sys

SOURCE = os.path.abspath(sys.argv[1])
SRC = os.path.join(SOURCE, "src")
PAGE = os.path.join(SOURCE, "docs", "architecture.md")

# Third-party headers by library: the first path component (or the name) of an #include <...>.
LIBRARIES = {
    "GL": re.compile(r"^(glad/|GL/|GLES2/|GLES3/|KHR/)"),
    "EGL": re.compile(r"^EGL/"),
    "GLFW": re.compile(r"^GLFW/"),
    "ImGui": re.compile(r"^imgui"),
    "browser": re.compile(r"^emscripten"),
    "CLI11": re.compile(r"^CLI/"),
    "X11": re.compile(r"^X11/"),
    "fontconfig": re.compile(r"^fontconfig/"),
}
MAX_LINES = 450
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def rules():
    """{folder: set of allowed folders, single headers and libraries} from the page's block."""
    text = open(PAGE, encoding="utf-8").read()
    block = re.search(r"<!-- layer rules -->\n```\n(.*?)```", text, re.S)
    if not block:
        sys.exit("%s: no '<!-- layer rules -->' block of `folder -> allowed` lines" % PAGE)
    table = {}
    for line in block.group(1).splitlines():
        if not line.strip():
            continue
        folder, _, allowed = line.partition("->")
        names = [n.strip() for n in allowed.replace("(nothing)", "").split(",") if n.strip()]
        table[folder.strip()] = set(names)
    return table


def folder_of(path):
    """The rule's folder of a file under src/: the longest folder of the table that holds it."""
    rel = os.path.relpath(path, SRC)
    parts = rel.split(os.sep)
    if len(parts) == 1:
        return parts[0]  # main.cpp
    if parts[0] == "app" and len(parts) > 2:
        return "app/" + parts[1]
    return parts[0]


def sources():
    for root, _, files in os.walk(SRC):
        for name in sorted(files):
            if name.endswith((".cpp", ".hpp", ".cpp.in", ".h")):
                yield os.path.join(root, name)


def allowed_header(header, allowed, own):
    """Whether eggshade header `header` (relative to src/) is one a folder with `allowed` may use."""
    if header.startswith(own + "/"):
        return True
    return any(header == a or header.startswith(a + "/") for a in allowed if a not in LIBRARIES)


def cycle(graph):
    """One cycle of `graph` ({node: set of nodes}) as a list, or None."""
    state = {}
    stack = []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def main():
    table = rules()
    problems = []
    files = {}
    for path in sources():
        rel = os.path.relpath(path, SRC)
        folder = folder_of(path)
        includes = []
        number = 0
        for number, line in enumerate(open(path, encoding="utf-8"), 1):
            match = INCLUDE.match(line)
            if match:
                includes.append((number, match.group(1), match.group(2)))
        files[rel] = (folder, includes)
        if number > MAX_LINES:
            problems.append("src/%s: %d lines, more than %d" % (rel, number, MAX_LINES))
    for rel, (folder, includes) in sorted(files.items()):
        if folder not in table:
            problems.append("src/%s: its folder %s is in no rule of %s" % (rel, folder, PAGE))
            continue
        allowed = table[folder]
        for number, kind, header in includes:
            if kind == '"':
                if header not in files:
                    continue  # a generated header, or one of a third party in quotes
                if not allowed_header(header, allowed, folder):
                    problems.append("src/%s:%d: includes %s, but %s may use only %s" %
                                    (rel, number, header, folder, ", ".join(sorted(allowed)) or "itself"))
            else:
                for library, pattern in LIBRARIES.items():
                    if pattern.match(header) and library not in allowed:
                        problems.append("src/%s:%d: includes <%s> (%s), which %s may not use" %
                                        (rel, number, header, library, folder))
    def layer(name):
        parts = name.split("/")
        return "/".join(parts[:2]) if parts[0] == "app" else parts[0]

    folders = {f: {layer(a) for a in allowed if a not in LIBRARIES} - {f} for f, allowed in table.items()}
    found = cycle(folders)
    if found:
        problems.append("the rules have a cycle between folders: " + " -> ".join(found))
    graph = {rel: {h for _, kind, h in includes if kind == '"' and h in files}
             for rel, (_, includes) in files.items()}
    found = cycle(graph)
    if found:
        problems.append("an include cycle between files: " + " -> ".join(found))
    for root, _, names in os.walk(os.path.join(SOURCE, "shaders")):
        for name in sorted(names):
            path = os.path.join(root, name)
            count = sum(1 for _ in open(path, encoding="utf-8"))
            if count > MAX_LINES:
                problems.append("%s: %d lines, more than %d" % (os.path.relpath(path, SOURCE), count, MAX_LINES))
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
