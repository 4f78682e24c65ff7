#!/usr/bin/python3
"""The page's font subsets (cmake/FontSubset.cmake, assets/fonts/page-glyphs.txt) hold every
character the interface can draw: fails when a string literal in src/ (C++, the panel's English
and Polish alike) or a string in an example scene (assets/scenes/, names the panel shows) has a
character that a subset's cmap lacks; Dear ImGui's own fallback '?' and ellipsis '…' too.
usage: page_glyphs.py SRC_DIR SCENES_DIR FONT.ttf..."""
import json
import pathlib
import re
import sys

from fontTools.ttLib import TTFont  # python3-fonttools (make deps)

IMGUI_OWN = '?\u2026'  # ImFont's FallbackChar and EllipsisChar


def literals(text):
    """The C++ string and character literals of `text` (comments skipped), escapes as written."""
    pattern = re.compile(r'//[^\n]*|/\*.*?\*/|(?<![A-Za-z0-9_])(?:u8|u|U|L)?R"([^(\s]*)\((.*?)\)\1"|'
                         r'"((?:[^"\\\n]|\\.)*)"|\'((?:[^\'\\\n]|\\.)*)\'', re.S)
    for match in pattern.finditer(text):
        raw, quoted, char = match.group(2), match.group(3), match.group(4)
        if raw is not None:
            yield raw, False
        elif quoted is not None:
            yield quoted, True
        elif char is not None:
            yield char, True


def characters(literal, escaped):
    """The characters a literal stands for, its escapes decoded; bytes that are not UTF-8 (a PNG
    signature) are not text and are left out."""
    if not escaped:
        return literal
    data = bytearray()
    for match in re.finditer(r'\\(?:u([0-9a-fA-F]{4})|U([0-9a-fA-F]{8})|x([0-9a-fA-F]+)|([0-7]{1,3})|(.))|(.)', literal, re.S):
        code, hex_byte, octal_byte, _, plain = match.group(1) or match.group(2), *match.group(3, 4, 5, 6)
        if code:
            data += chr(int(code, 16)).encode('utf-8')
        elif hex_byte or octal_byte:
            data.append(int(hex_byte, 16) & 0xFF if hex_byte else int(octal_byte, 8) & 0xFF)
        elif plain:
            data += plain.encode('utf-8')
        # a simple escape (\n, \", \\) stands for ASCII, which the subsets hold anyway
    return data.decode('utf-8', errors='ignore')


def json_strings(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield key
            yield from json_strings(item)
    elif isinstance(value, list):
        for item in value:
            yield from json_strings(item)


def main():
    src, scenes, fonts = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3:]
    problems, needed, count = [], {ch: "Dear ImGui's own" for ch in IMGUI_OWN}, 0
    for path in sorted(p for p in src.rglob('*') if p.suffix in ('.cpp', '.hpp')):
        for literal, escaped in literals(path.read_text(encoding='utf-8')):
            count += 1
            for ch in characters(literal, escaped):
                needed.setdefault(ch, '%s: "%s"' % (path, literal[:60]))
    scene_files = sorted(scenes.glob('*.json'))
    for path in scene_files:
        for text in json_strings(json.loads(path.read_text(encoding='utf-8'))):
            for ch in text:
                needed.setdefault(ch, '%s: "%s"' % (path, text[:60]))
    needed = {ch: where for ch, where in needed.items() if ord(ch) >= 0x20}
    # The scan itself: it must see the interface's strings, the Polish ones among them.
    if count < 1000 or 'ł' not in needed or not scene_files:
        problems.append('the scan found %d literals under %s (Polish: %s) and %d scenes in %s: not the interface'
                        % (count, src, 'ł' in needed, len(scene_files), scenes))
    for font in fonts:
        cmap = TTFont(font).getBestCmap()
        for ch, where in sorted(needed.items()):
            if ord(ch) not in cmap:
                problems.append('%s has no glyph for U+%04X %s, which %s uses: add it to assets/fonts/page-glyphs.txt'
                                % (font, ord(ch), ch, where))
    for line in problems:
        print(line)
    if not problems:
        print('%d characters of %d literals and %d scenes are in %s' % (len(needed), count, len(scene_files),
                                                                       ', '.join(fonts)))
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
