#!/usr/bin/env python3
"""check_docs.py SOURCE [EGGSHADE]: the documentation's links, citations and counts hold.

- Every relative link and image of README.md and docs/*.md resolves: the file exists in the
  repository, an #anchor is a heading of the page it points to (GitHub's anchors), and the
  target is something the install puts beside the pages (a page, a figure, LICENSE), so that
  the installed documentation reads whole offline (cmake/Install.cmake).
- Every file or folder of the repository that a page names in a code span (`src/core/egg.hpp`,
  `src/platform/browser_page.*`) exists, so the pages follow a move.
- Every citation of a page in the tree's code and scripts names a page that exists and, where it
  quotes a section (`docs/robustness.md "Outputs"`, `README "Install"`), a heading of that page.
- The counts the prose states (the lights, the subdivisions, the lessons, the difference gain, a
  light's distance, the scene corpus, the fuzz targets) are the code's constants: a constant changed without its page fails here.
Exit 1 with one line per problem. EGGSHADE, when given, is asked for what only the program knows
(`view --help`: the lessons).
"""
import glob
import os
import re
import subprocess
import sys

SOURCE = os.path.abspath(sys.argv[1])
EGGSHADE = sys.argv[2] if len(sys.argv) > 2 else None
problems = []


def fail(message):
    problems.append(message)


def read(path):
    with open(os.path.join(SOURCE, path), encoding="utf-8") as f:
        return f.read()


def pages():
    return ["README.md"] + sorted(os.path.relpath(p, SOURCE) for p in glob.glob(os.path.join(SOURCE, "docs", "*.md")))


def prose(text):
    """The text outside fenced code blocks (a code block's # lines are no headings, its brackets
    no links); inline code spans are blanked too."""
    out, fenced = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            out.append("")
            continue
        out.append("" if fenced else re.sub(r"`[^`\n]*`", lambda m: " " * len(m.group(0)), line))
    return "\n".join(out)


def heading_texts(text):
    texts, fenced = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        elif not fenced:
            m = re.match(r"#{1,6} +(.*?) *#* *$", line)
            if m:
                texts.append(m.group(1))
    return texts


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*_]", "", heading).strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -")
    return text.replace(" ", "-")


def anchors(text):
    seen, result = {}, set()
    for h in heading_texts(text):
        s = slug(h)
        n = seen.get(s, 0)
        seen[s] = n + 1
        result.add(s if n == 0 else f"{s}-{n}")
    return result


def plain_headings(text):
    return {re.sub(r"`", "", h) for h in heading_texts(text)}


PAGES = pages()
TEXTS = {p: read(p) for p in PAGES}
INSTALLED_EXTRA = {"LICENSE"}  # installed beside README.md (cmake/Install.cmake)

# --- links and anchors between the pages ---------------------------------------------------------
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
for page in PAGES:
    body = prose(TEXTS[page])
    for number, line in enumerate(body.split("\n"), 1):
        for m in LINK.finditer(line):
            target = m.group(1)
            where = f"{page}:{number}: {target}"
            if re.match(r"[a-z][a-z0-9+.-]*:", target):
                continue  # http:, https:, mailto: are not the repository's
            path, _, anchor = target.partition("#")
            resolved = page if not path else os.path.normpath(os.path.join(os.path.dirname(page), path))
            if resolved.startswith(".."):
                fail(f"{where}: points outside the repository")
                continue
            full = os.path.join(SOURCE, resolved)
            if not os.path.exists(full):
                fail(f"{where}: no such file {resolved}")
                continue
            if not (resolved in TEXTS or resolved in INSTALLED_EXTRA or re.search(r"\.(png|gif|svg|jpg)$", resolved)):
                fail(f"{where}: {resolved} is not installed with the docs (name it as `code`, or link a page)")
            if anchor:
                if resolved not in TEXTS:
                    fail(f"{where}: an anchor into a file that is not a page")
                elif anchor not in anchors(TEXTS[resolved]):
                    fail(f"{where}: {resolved} has no heading with the anchor #{anchor}")
        if re.search(r"\]\([^)]*$", line) and not LINK.search(line):
            fail(f"{page}:{number}: a link broken over two lines")

# --- the repository's paths the pages name in code spans exist -------------------------------------
TREE_PATH = re.compile(r"(?:src|tests|tools|cmake|bench|docs|assets|shaders|third_party)/[A-Za-z0-9_./*+-]*")
for page in PAGES:
    fenced = False
    for number, line in enumerate(TEXTS[page].split("\n"), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        spans = re.findall(r"`([^`\n]+)`", line) if not fenced else []
        for span in spans:
            for word in span.split():
                m = TREE_PATH.fullmatch(word.rstrip(".,:;)"))
                if not m or "{" in word:
                    continue
                named = os.path.join(SOURCE, m.group(0))
                if not glob.glob(named) and not glob.glob(named + ".*"):  # a module: its .hpp, .cpp
                    fail(f"{page}:{number}: names {m.group(0)}, which is not in the tree")

# --- citations of the pages in the tree ----------------------------------------------------------
CITED = re.compile(r"\b(README(?:\.md)?|docs/[a-z0-9-]+\.md)\b(?:,)?(?: +\"([^\"\n]+)\")?")
for folder in ["src", "tests", "tools", "cmake", "docs", "bench", "shaders", ".ci"]:
    for dirpath, _, filenames in os.walk(os.path.join(SOURCE, folder)):
        for name in filenames:
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, SOURCE)
            if rel.startswith("bench/results/") or rel == "tests/docs/check_docs.py":
                continue
            try:
                text = open(path, encoding="utf-8").read()
            except (UnicodeDecodeError, OSError):
                continue
            lines = text.split("\n")
            for number, line in enumerate(lines, 1):
                if re.search(r"\b(README(?:\.md)?|docs/[a-z0-9-]+\.md),? +\"[^\"]*$", line):
                    fail(f"{rel}:{number}: a citation's section broken over two lines (keep the quoted name on one)")
                # A section quoted at the start of the next comment line belongs to the citation.
                if number < len(lines) and re.search(r"\b(README(?:\.md)?|docs/[a-z0-9-]+\.md),?\s*$", line):
                    following = re.sub(r"^\s*(?://|#|\*|<!--)?\s*", "", lines[number])
                    if following.startswith('"'):
                        line = line.rstrip() + " " + following
                for m in CITED.finditer(line):
                    page, section = m.group(1), m.group(2)
                    if page.startswith("README"):
                        if line[m.end(1):m.end(1) + 1] == "/" or "third_party/" in line[max(0, m.start(1) - 12):m.start(1)] \
                                or "bench/" in line[max(0, m.start(1) - 6):m.start(1)]:
                            continue  # bench/README.md, third_party/README.md: their own pages
                        page = "README.md"
                    if page not in TEXTS:
                        fail(f"{rel}:{number}: cites {page}, which does not exist")
                    elif section and section not in plain_headings(TEXTS[page]):
                        fail(f"{rel}:{number}: cites {page} \"{section}\", which is no heading of it")

# --- counts in the prose against the code's constants --------------------------------------------


def constant(path, pattern):
    m = re.search(pattern, read(path))
    if not m:
        fail(f"{path}: no match for {pattern} (the test reads the constant from there)")
        return None
    return m.group(1)


WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
         "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "sixteen": 16}


def number(text):
    text = text.lower()
    return WORDS[text] if text in WORDS else float(text)


max_lights = constant("src/core/scene.hpp", r"kMaxLights = (\d+);")
min_subdivisions = constant("src/core/egg.hpp", r"kMinSubdivisions = (\d+);")
max_subdivisions = constant("src/core/egg.hpp", r"kMaxSubdivisions = (\d+);")
max_gain = constant("src/core/frame_plan.hpp", r"kMaxDiffGain = (\d+)")
min_gain = constant("src/core/frame_plan.hpp", r"kMinDiffGain = (\d+)")
max_light_distance = constant("src/core/scene_rules.hpp", r"kLightDistance\{\s*0,\s*([0-9.e+]+),")
corpus = str(len(os.listdir(os.path.join(SOURCE, "tests/corpus/scenes"))))
fuzz_targets = constant("tools/check-deep", r"--target ((?:fuzz_\w+ ?)+)")
fuzz_targets = str(len(fuzz_targets.split())) if fuzz_targets else None
lessons = None
if EGGSHADE:
    help_text = subprocess.run([EGGSHADE, "view", "--help"], capture_output=True, text=True).stdout
    m = re.search(r"--lesson\b.*?\(1-(\d+)\)", help_text)
    if m:
        lessons = m.group(1)
    else:
        fail("eggshade view --help: no '--lesson ... (1-N)' to count the lessons by")

# (what, pattern over the pages' prose with code spans kept, the constants its groups must equal)
CLAIMS = [
    ("the most lights", r"up to (\w+)(?= lights|\))", [max_lights]),
    ("the most lights", r"\b0 to (\d+) lights", [max_lights]),
    ("the most lights", r"sum\s+of\s+(\w+)\s+lights", [max_lights]),
    ("the most lights", r"`MAX_LIGHTS` \((\d+)", [max_lights]),
    ("the most lights", r"Shift\+1[–-](\d+)", [max_lights]),
    ("the subdivisions", r"even(?: integer)?,?\s+(\d+)[–-](\d+)", [min_subdivisions, max_subdivisions]),
    ("the difference's gain", r"--diff-gain G +the difference view's gain, (\d+)-(\d+)", [min_gain, max_gain]),
    ("the difference's gain", r"times the gain \(×(\d+) to ×(\d+)\)", [min_gain, max_gain]),
    ("a light's distance", r"`lights\[i\]\.distance` \| > 0 and at most ([0-9.e+]+)", [max_light_distance]),
    ("a light's distance", r"a light at most ([0-9.e+]+) away", [max_light_distance]),
    ("the scene corpus (tests/corpus/scenes)", r"(\d+) malformed or hostile scene files", [corpus]),
    ("the fuzz targets (tools/check-deep)", r"runs (\w+) libFuzzer targets", [fuzz_targets]),
]
if EGGSHADE:
    CLAIMS += [("the lessons", r"--lesson K \(1-(\d+)\)", [lessons]),
               ("the lessons", r"has (\w+) short lessons", [lessons])]
# The manual page states the same counts; its groff escapes read as the characters they print.
MAN = "docs/eggshade.1.in"
COUNTED = dict(TEXTS)
COUNTED[MAN] = read(MAN).replace("\\(en", "–").replace("\\-", "-")
CLAIMS += [("the lessons", r"\(1–(\d+)\): each lesson", [lessons])] if EGGSHADE else []
for what, pattern, values in CLAIMS:
    found = 0
    for page in COUNTED:
        for m in re.finditer(pattern, COUNTED[page]):
            found += 1
            stated = [number(g) for g in m.groups()]
            expected = [float(v) for v in values if v is not None]
            if len(expected) == len(stated) and stated != expected:
                line = COUNTED[page].count("\n", 0, m.start()) + 1
                fail(f"{page}:{line}: {m.group(0)!r} states {what} as {stated}, the code says {expected}")
    if found == 0:
        fail(f"no page says {what} as /{pattern}/ any more: reword the check in tests/docs/check_docs.py with the prose")

for p in problems:
    print("check_docs:", p)
print(f"check_docs: {len(PAGES)} pages, {len(problems)} problem(s)")
sys.exit(1 if problems else 0)
