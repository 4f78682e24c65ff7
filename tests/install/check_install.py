#!/usr/bin/env python3
"""The install tree (docs/install.md): `cmake --install` into a temporary prefix, then checks.

- the tree holds exactly the files it should, with the right modes, and the binary no RPATH;
- the binary runs when the tree is moved elsewhere, from any directory, finds its example scenes
  beside itself (and renders each of them), and falls back to XDG_DATA_DIRS when copied away;
- the desktop entry is valid (desktop-file-validate, no hints either) and names installed things;
- the icons are PNGs of their directory's size and the SVG is an SVG;
- the manual page renders without warnings and documents every subcommand and every option
  that `eggshade --help` and each subcommand's --help list, each in its subcommand's section or
  among the common options, with the values of options that take a fixed set; and names no
  option the help does not know;
- bash completion loads, with and without bash-completion, and completes exactly the
  subcommands, each subcommand's options and each option's values that the help lists, and
  files of the right kind.
Every failure is reported (not just the first); the exit status is 1 if there was any.
"""
import argparse
import base64
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def check(condition, message):
    if not condition:
        fail(message)
    return condition


def run(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, timeout=120, **kw)


# --- what the help says ---------------------------------------------------------------------

def parse_help(text):
    """CLI11's help: {'options': {name: set(values)}, 'defaults': {name: text}, 'aliases':
    {short: long}, 'subcommands': [names]}. An option's line is "  -o,--output TYPE  text", its
    text may go on in lines indented further; "{a,b}" in TYPE lists its values, "(default X)" in
    its text gives its default."""
    options, defaults, aliases, subcommands = {}, {}, {}, []
    section, current = None, None
    for line in text.splitlines():
        if re.match(r"^\S.*:$", line):
            section, current = line[:-1], None
            continue
        if section == "Options":
            m = re.match(r"^  (-\S+)(?:\s+(\S+))?(.*)$", line)
            if m:
                names = m.group(1).split(",")
                values = set()
                v = re.search(r"\{([^}]*)\}", m.group(2) or "")
                if v:
                    values = set(v.group(1).split(","))
                longs = [n for n in names if n.startswith("--")]
                for n in names:
                    if not n.startswith("--") and longs:
                        aliases[n] = longs[0]
                for n in longs:
                    options[n] = values
                current = longs[0] if longs else None
                description = m.group(3)
            elif current and re.match(r"^\s{8,}\S", line):
                description = line
            else:
                current = None
                continue
            d = re.search(r"\(default ([^),]+)", description)
            if current and d:
                defaults[current] = d.group(1).strip()
        elif section == "Subcommands":
            m = re.match(r"^  (\w+)\s", line)
            if m:
                subcommands.append(m.group(1))
    return {"options": options, "defaults": defaults, "aliases": aliases, "subcommands": subcommands}


# --- the manual page --------------------------------------------------------------------------

def man_sections(source):
    """The roff source split into {'SH NAME': text, 'SS name': text}, escapes removed."""
    text = source.replace("\\-", "-").replace("\\&", "")
    text = re.sub(r"\\f[BIRP]|\\f\(..|\\\(..", " ", text)
    sections, key = {}, None
    for line in text.splitlines():
        m = re.match(r"^\.(SH|SS)\s+\"?([^\"]*)\"?\s*$", line)
        if m:
            key = m.group(1) + " " + m.group(2).strip()
            sections.setdefault(key, "")
            continue
        if key and not line.startswith('.\\"'):
            sections[key] += line + "\n"
    return sections


def mentions(text, word):
    return re.search(r"(?<![\w-])" + re.escape(word) + r"(?![\w-])", text) is not None


def tagged_paragraphs(section):
    """The .TP paragraphs of a section: [(tag line, whole paragraph)]."""
    paragraphs = []
    for chunk in re.split(r"(?m)^\.TP\s*$", section)[1:]:
        chunk = re.split(r"(?m)^\.(?:PP|SH|SS)\b", chunk)[0]
        lines = chunk.strip("\n").splitlines()
        paragraphs.append((lines[0] if lines else "", chunk))
    return paragraphs


def paragraph_of(section, option):
    """The paragraph whose tag names `option` (or the whole section when none does)."""
    for tag, paragraph in tagged_paragraphs(section):
        if mentions(tag, option):
            return paragraph
    return section


def check_man_page(man_path, helps, project_version):
    """Each subcommand has a SYNOPSIS line and a '.SS NAME' in COMMANDS. Each option of a
    subcommand's --help is documented in that subcommand's section or in an '... OPTIONS'
    section whose first sentence names the subcommand; -h/--help and the program's own options
    in any OPTIONS section. Where documented, the option's paragraph names its fixed values and
    its default. Every option an OPTIONS section documents is in the help of each subcommand it
    names, and every option the page names is in some --help."""
    source = open(man_path, encoding="utf-8").read()
    # Renders without a single warning (groff -ww: all of them), tables (tbl) included.
    r = run(["groff", "-t", "-man", "-Tutf8", "-ww", "-z", man_path])
    check(r.returncode == 0 and not r.stderr.strip(), f"groff warns about {man_path}: {r.stderr.strip()}")
    th = re.search(r'^\.TH EGGSHADE 1 "[^"]*" "eggshade ([^"]+)"', source, re.M)
    check(th and th.group(1) == project_version,
          f"man page .TH names version {th.group(1) if th else None}, the project is {project_version}")
    sections = man_sections(source)
    synopsis = sections.get("SH SYNOPSIS", "")
    top = helps[""]
    subs = top["subcommands"]
    check(len(subs) >= 6, f"--help lists only {subs} as subcommands")
    option_sections = {k: v for k, v in sections.items() if k.startswith("SH ") and k.endswith("OPTIONS")}
    check(len(option_sections) >= 2, f"man page has OPTIONS sections {sorted(option_sections)}")
    takers = {}  # OPTIONS section -> the subcommands its first sentence names
    for key, text in option_sections.items():
        intro = re.split(r"(?m)^\.TP\s*$", text)[0]
        takers[key] = {s for s in subs if re.search(r"(?m)^\.BR?\s+" + re.escape(s) + r"\b", intro)}

    def documented(option, values, default, sub, where_sub):
        places = [(k, option_sections[k]) for k in option_sections if sub is None or sub in takers[k]]
        if where_sub is not None:
            places.insert(0, (f"'.SS {sub}'", where_sub))
        for where, text in places:
            if mentions(text, option):
                paragraph = paragraph_of(text, option)
                for value in sorted(values):
                    check(mentions(paragraph, value), f"man page: {where}: {option} lacks its value {value}")
                if default is not None:
                    check(mentions(paragraph, default), f"man page: {where}: {option} lacks its default {default}")
                return True
        return False

    for option in sorted(top["options"]):
        check(documented(option, top["options"][option], top["defaults"].get(option), None, None),
              f"man page: no OPTIONS section documents {option} (eggshade --help)")
    for sub in subs:
        section = sections.get("SS " + sub)
        if not check(section is not None, f"man page: no '.SS {sub}' for the subcommand {sub}"):
            continue
        check(re.search(r"(?m)^\.B\s+" + re.escape(sub) + r"\s*$", synopsis),
              f"man page: SYNOPSIS lacks eggshade {sub}")
        h = helps[sub]
        for option, values in sorted(h["options"].items()):
            if option == "--help":
                ok = documented(option, values, None, None, None)
            else:
                ok = documented(option, values, h["defaults"].get(option), sub, section)
            check(ok, f"man page: neither '.SS {sub}' nor an OPTIONS section naming {sub} documents "
                      f"{option} (eggshade {sub} --help)")
        for short, long in sorted(h["aliases"].items()):
            if long != "--help":
                check(mentions(section, short) or any(mentions(option_sections[k], short)
                                                      for k in option_sections if sub in takers[k]),
                      f"man page: {sub} lacks {short} (= {long})")
    for key, subs_named in sorted(takers.items()):
        for tag, _ in tagged_paragraphs(option_sections[key]):
            for option in re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", tag):
                for sub in sorted(subs_named):
                    check(option in helps[sub]["options"],
                          f"man page: {key[3:]} says {sub} takes {option}, which eggshade {sub} --help lacks")
    for key in sections:
        if key.startswith("SS ") and key[3:] not in subs and key[3:].isidentifier():
            fail(f"man page: '.{key}' is not a subcommand that --help lists")
    # And nothing the help does not know.
    known = set(top["options"]).union(*(set(helps[s]["options"]) for s in subs))
    for option in sorted(set(re.findall(r"(?<![\w-])--[a-z][a-z0-9-]*", "\n".join(sections.values())))):
        check(option in known, f"man page names {option}, which no --help lists")


# --- bash completion --------------------------------------------------------------------------

COMPLETE = r'''
[[ -n $WITH_BASH_COMPLETION ]] && source /usr/share/bash-completion/bash_completion
source "$COMPLETION" || exit 3
complete -p eggshade >/dev/null || exit 4
while IFS= read -r line; do
  read -ra COMP_WORDS <<<"$line"
  [[ $line == *' ' ]] && COMP_WORDS+=("")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMP_LINE=$line
  COMP_POINT=${#line}
  COMPREPLY=()
  _eggshade eggshade "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
  printf '%s\t' "${COMPREPLY[@]}"
  printf '\n'
done
'''


def complete(completion, lines, cwd, with_bash_completion):
    env = dict(os.environ, COMPLETION=completion)
    env.pop("WITH_BASH_COMPLETION", None)
    if with_bash_completion:
        env["WITH_BASH_COMPLETION"] = "1"
    r = subprocess.run(["bash", "--norc", "--noprofile", "-c", COMPLETE], input="\n".join(lines) + "\n",
                       capture_output=True, text=True, cwd=cwd, env=env, timeout=60)
    if r.returncode != 0:
        fail(f"bash completion did not load (exit {r.returncode}): {r.stderr.strip()}")
        return None
    out = r.stdout.split("\n")[: len(lines)]
    return [set(x for x in o.split("\t") if x) for o in out]


def check_completion(completion, helps, work):
    top = helps[""]
    files = os.path.join(work, "completion-files")
    os.makedirs(os.path.join(files, "subdir"), exist_ok=True)
    for name in ("scene.json", "image.png", "loop.gif", "mesh.obj", "notes.txt"):
        open(os.path.join(files, name), "w").close()
    # A first word is a subcommand or a scene file to open (eggshade FILE.json), or a folder on the way.
    cases = [("eggshade ", set(top["subcommands"]) | {"scene.json", "subdir"}), ("eggshade --", set(top["options"]))]
    for sub in top["subcommands"]:
        h = helps[sub]
        cases.append((f"eggshade {sub} --", set(h["options"])))
        for option, values in h["options"].items():
            if values:
                cases.append((f"eggshade {sub} {option} ", values))
    dirs = {"subdir"}
    if "--scene" in helps["render"]["options"]:
        cases.append(("eggshade render --scene ", {"scene.json"} | dirs))
    # render writes a PNG, or with --animate a GIF or an APNG
    cases += [("eggshade render --output ", {"image.png", "loop.gif"} | dirs),
              ("eggshade render -o ", {"image.png", "loop.gif"} | dirs), ("eggshade slice -o ", {"image.png"} | dirs),
              ("eggshade view --screenshot ", {"image.png"} | dirs), ("eggshade mesh --output ", {"mesh.obj"} | dirs),
              ("eggshade view --shaders ", dirs), ("eggshade re", {"render"}),
              ("eggshade render --shad", {"--shading", "--shaders"})]
    for with_bc in (False, True):
        got = complete(completion, [c[0] for c in cases], files, with_bc)
        if got is None:
            continue
        label = "with bash-completion" if with_bc else "alone"
        for (line, expected), actual in zip(cases, got):
            # bash-completion's _filedir marks directories with a trailing slash in some modes
            actual = {a.rstrip("/") for a in actual}
            check(actual == expected, f"completion ({label}) of '{line}': {sorted(actual)}, expected {sorted(expected)}")


# --- files ------------------------------------------------------------------------------------

def png_info(path):
    """(width, height, colour type) of a PNG, or None."""
    with open(path, "rb") as f:
        head = f.read(33)
    if len(head) < 33 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    width, height = struct.unpack(">II", head[16:24])
    return width, height, head[25]


def doc_pages(source):
    """The manual's pages beside the front page (docs/*.md), as the install puts them."""
    return sorted("docs/" + n for n in os.listdir(os.path.join(source, "docs")) if n.endswith(".md"))


def doc_figures(source):
    """The figures README.md and the manual's pages show, relative to the source tree."""
    figures = set()
    for page in ["README.md"] + doc_pages(source):
        text = open(os.path.join(source, page), encoding="utf-8").read()
        for p in re.findall(r"!\[[^\]]*\]\(([^)]+\.(?:png|gif))\)", text):
            if ":" not in p:
                figures.add(os.path.normpath(os.path.join(os.path.dirname(page), p)))
    return sorted(figures)


def expected_tree(source):
    files = {"bin/eggshade": 0o755, "share/applications/eggshade.desktop": 0o644,
             "share/man/man1/eggshade.1": 0o644, "share/bash-completion/completions/eggshade": 0o644,
             "share/icons/hicolor/scalable/apps/eggshade.svg": 0o644}
    for size in (16, 22, 24, 32, 48, 64, 128, 256, 512):
        files[f"share/icons/hicolor/{size}x{size}/apps/eggshade.png"] = 0o644
    for name in sorted(os.listdir(os.path.join(source, "assets/scenes"))):
        if name.endswith(".json"):
            files["share/eggshade/scenes/" + name] = 0o644
    for name in ["README.md", "LICENSE", "copyright"] + doc_pages(source) + doc_figures(source):
        files["share/doc/eggshade/" + name] = 0o644
    return files


def check_tree(prefix, source):
    expected = expected_tree(source)
    actual = {}
    for dirpath, dirnames, filenames in os.walk(prefix):
        for d in dirnames:
            mode = os.stat(os.path.join(dirpath, d)).st_mode & 0o7777
            check(mode == 0o755, f"directory {os.path.relpath(os.path.join(dirpath, d), prefix)} has mode {mode:o}")
        for f in filenames:
            p = os.path.join(dirpath, f)
            actual[os.path.relpath(p, prefix)] = os.lstat(p).st_mode
    for path in sorted(set(expected) - set(actual)):
        fail(f"not installed: {path}")
    for path in sorted(set(actual) - set(expected)):
        fail(f"installed but not expected: {path}")
    for path in sorted(set(expected) & set(actual)):
        mode = actual[path] & 0o7777
        check(mode == expected[path] and (actual[path] & 0o170000) == 0o100000,
              f"{path}: mode {mode:o}, expected a regular file of mode {expected[path]:o}")
    r = run(["readelf", "-d", os.path.join(prefix, "bin/eggshade")])
    check(r.returncode == 0 and "RPATH" not in r.stdout and "RUNPATH" not in r.stdout,
          "the installed binary has an RPATH/RUNPATH (it should need none): " + r.stdout[:300])


def check_binary(prefix, build, work, source):
    eggshade = os.path.join(prefix, "bin/eggshade")
    env = dict(os.environ, XDG_DATA_DIRS="/nonexistent")
    built = run([os.path.join(build, "eggshade"), "--version"]).stdout.strip()
    r = run([eggshade, "--version"], env=env)
    check(r.returncode == 0 and re.fullmatch(r"eggshade \d+\.\d+\.\d+( \(commit [0-9a-f]{12}, \d{4}-\d\d-\d\d\))?",
                                             r.stdout.strip()), f"--version printed {r.stdout!r}")
    check(r.stdout.strip() == built, f"installed --version {r.stdout.strip()!r} differs from the build's {built!r}")
    r = run([eggshade, "--help"], env=env)
    scenes = os.path.join(prefix, "share/eggshade/scenes")
    check(r.returncode == 0 and f"Example scenes: {scenes}\n" in r.stdout,
          f"the installed --help does not name {scenes} as the examples: {r.stdout[-300:]}")
    # From an empty directory elsewhere: each example scene renders, nothing else is written.
    cwd = tempfile.mkdtemp(dir=work, prefix="cwd-")
    r = run([eggshade, "render", "--width", "64", "--height", "48", "--output", "default.png"], cwd=cwd, env=env)
    check(r.returncode == 0 and png_info(os.path.join(cwd, "default.png"))[:2] == (64, 48),
          f"render of the default scene from {cwd} failed: {r.stderr.strip()}")
    names = sorted(n for n in os.listdir(scenes) if n.endswith(".json"))
    check(len(names) >= 5, f"only {names} in {scenes}")
    for name in names:
        out = name.replace(".json", ".png")
        r = run([eggshade, "render", "--scene", os.path.join(scenes, name), "--width", "64", "--height", "48",
                 "--output", out], cwd=cwd, env=env)
        check(r.returncode == 0 and png_info(os.path.join(cwd, out)) is not None,
              f"render --scene {name} failed: {r.stderr.strip()}")
    left = sorted(os.listdir(cwd))
    check(left == sorted(["default.png"] + [n.replace(".json", ".png") for n in names]),
          f"render left other files in the working directory: {left}")
    # A copy away from its tree finds the scenes through XDG_DATA_DIRS, or says there are none.
    lone = os.path.join(work, "lone")
    os.makedirs(lone, exist_ok=True)
    shutil.copy(eggshade, lone)
    r = run([os.path.join(lone, "eggshade"), "--help"], env=dict(os.environ, XDG_DATA_DIRS=os.path.join(prefix, "share")))
    check(f"Example scenes: {scenes}\n" in r.stdout, "a copied binary does not find the scenes through XDG_DATA_DIRS")
    r = run([os.path.join(lone, "eggshade"), "--help"], env=env)
    check("Example scenes: none found" in r.stdout, "a copied binary without XDG_DATA_DIRS claims to find scenes")
    # The build tree's binary finds the source's examples through build/share/eggshade/scenes.
    r = run([os.path.join(build, "eggshade"), "--help"], env=env)
    check(f"Example scenes: {os.path.join(build, 'share/eggshade/scenes')}\n" in r.stdout,
          "build/eggshade does not find the examples of the source tree")


def check_desktop_and_icons(prefix, work):
    desktop = os.path.join(prefix, "share/applications/eggshade.desktop")
    r = run(["desktop-file-validate", desktop])
    check(r.returncode == 0 and not (r.stdout + r.stderr).strip(),
          f"desktop-file-validate: {(r.stdout + r.stderr).strip()}")
    entries = dict(re.findall(r"(?m)^([A-Za-z]+)=(.*)$", open(desktop, encoding="utf-8").read()))
    exec_program = entries.get("Exec", "").split()[0] if entries.get("Exec") else ""
    check(os.path.exists(os.path.join(prefix, "bin", exec_program)), f"Exec={entries.get('Exec')} is not installed")
    check(entries.get("Icon") == "eggshade", f"Icon={entries.get('Icon')}")
    check(entries.get("StartupWMClass") == "eggshade", "StartupWMClass is not the viewer's window class, eggshade")
    for size in (16, 22, 24, 32, 48, 64, 128, 256, 512):
        p = os.path.join(prefix, f"share/icons/hicolor/{size}x{size}/apps/eggshade.png")
        if os.path.exists(p):
            check(png_info(p) == (size, size, 6), f"{p}: {png_info(p)}, expected an RGBA PNG {size}x{size}")
    svg = os.path.join(prefix, "share/icons/hicolor/scalable/apps/eggshade.svg")
    if os.path.exists(svg):
        root = ET.parse(svg).getroot()
        check(root.tag == "{http://www.w3.org/2000/svg}svg", f"{svg}: root element {root.tag}")
        images = [e.get("{http://www.w3.org/1999/xlink}href", "") for e in root.iter("{http://www.w3.org/2000/svg}image")]
        ok = False
        if images and images[0].startswith("data:image/png;base64,"):
            data = base64.b64decode(images[0].split(",", 1)[1])
            path = os.path.join(tempfile.mkdtemp(dir=work), "embedded.png")
            open(path, "wb").write(data)
            ok = png_info(path) == (512, 512, 6)
        check(ok, f"{svg} does not embed the 512x512 RGBA render")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--project-version", required=True)
    a = ap.parse_args()
    build, source = os.path.abspath(a.build), os.path.abspath(a.source)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    work = os.path.abspath(a.work)

    staged = os.path.join(work, "prefix")
    r = run(["cmake", "--install", build, "--prefix", staged])
    if r.returncode != 0:
        fail(f"cmake --install failed: {r.stdout[-1000:]}{r.stderr[-1000:]}")
        return 1
    check_tree(staged, source)
    # The tree moved as a whole, as a user may do with an unpacked prefix.
    prefix = os.path.join(work, "moved", "elsewhere")
    os.makedirs(os.path.dirname(prefix))
    os.rename(staged, prefix)
    check_binary(prefix, build, work, source)
    check_desktop_and_icons(prefix, work)

    eggshade = os.path.join(prefix, "bin/eggshade")
    helps = {"": parse_help(run([eggshade, "--help"]).stdout)}
    for sub in helps[""]["subcommands"]:
        helps[sub] = parse_help(run([eggshade, sub, "--help"]).stdout)
        check(helps[sub]["options"], f"eggshade {sub} --help lists no options")
    check_man_page(os.path.join(prefix, "share/man/man1/eggshade.1"), helps, a.project_version)
    check_completion(os.path.join(prefix, "share/bash-completion/completions/eggshade"), helps, work)

    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print(f"install tree OK ({prefix})")
    shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
