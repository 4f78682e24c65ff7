#!/usr/bin/env python3
"""The interface's strings go through the message table (src/app/state/messages.hpp): fails when panel
code hands Dear ImGui a literal with words in it (a label, a text, a tooltip) instead of tr("..."),
and when a tr("...") anywhere in the app has no Polish entry (also those shown only on hover, which
the window test's Polish run cannot reach). Usage: panel_strings.py SRC_APP_DIR"""
import pathlib
import re
import sys

# ImGui calls whose first argument is shown text (or a label shown beside its widget).
CALLS = ('Text|TextWrapped|TextDisabled|TextUnformatted|TextColored|BulletText|LabelText|Button|SmallButton|'
         'Checkbox|RadioButton|Selectable|MenuItem|BeginMenu|CollapsingHeader|TreeNode|TreeNodeEx|Combo|'
         'BeginCombo|SetTooltip|SliderFloat|SliderInt|DragFloat|InputText|InputTextWithHint|ColorEdit3|'
         'PlotLines|BeginPopupModal|Begin|ProgressBar')
# The shown text starts at the first argument, or after an id (TreeNodeEx, TextColored).
LITERAL = re.compile(r'ImGui::(%s)\((?:[^,()"]+,\s*)?"((?:[^"\\]|\\.)*)"' % CALLS)


# Literals that are ids or names, not words: the panel's window (its title is the program's name),
# the light nodes' id (their shown text is the format after it), OpenGL's own names.
ALLOWED = {('Begin', 'eggshade'), ('TreeNodeEx', 'light'), ('TextWrapped', 'GL_RENDERER: %s'),
           ('TextWrapped', 'GL_VERSION: %s%s')}


def shown(literal):
    """The part of a label ImGui shows: up to "##"; formats and punctuation are not words."""
    text = literal.split('##')[0]
    text = re.sub(r'%[-+ #0]*\d*(?:\.\d+)?[a-z]+', '', text)
    return re.search(r'[A-Za-z]{2,}', text) is not None


# tr("..."), trId("..."), withShortcut("...", ...), withKey("...", ...): one literal, on one line.
TRANSLATED = re.compile(r'\b(?:tr|trId|withShortcut|withKey)\("((?:[^"\\]|\\.)*)"\s*[,)]')


def polish_keys(root):
    """The English keys of the Polish table, as the C++ literals are written."""
    text = ''.join(p.read_text(encoding='utf-8') for p in sorted(root.glob('state/messages_pl*.cpp')))
    # Adjacent literals ("a " "b") are one string in C++.
    text = re.sub(r'"\s*\n\s*"', '', text)
    return set(re.findall(r'\{"((?:[^"\\]|\\.)*)",', text))


def main():
    root = pathlib.Path(sys.argv[1])
    files = sorted(root.glob('*/panel_*.cpp')) + [root / 'panel' / 'viewer_panel.cpp']
    found = []
    for path in files:
        for number, line in enumerate(path.read_text(encoding='utf-8').splitlines(), 1):
            for match in LITERAL.finditer(line):
                if shown(match.group(2)) and (match.group(1), match.group(2)) not in ALLOWED:
                    found.append('%s:%d: ImGui::%s("%s") shows a literal: write tr("...") and add its '
                                 'Polish to src/app/state/messages_pl.cpp' % (path, number, match.group(1), match.group(2)))
    keys = polish_keys(root)
    for path in sorted(root.rglob('*.cpp')):
        # Adjacent literals ("a " "b", on two lines) are one string, as in polish_keys().
        text = re.sub(r'"\s*\n\s*"', '', path.read_text(encoding='utf-8'))
        for match in TRANSLATED.finditer(text):
            english = match.group(1).split('##')[0]
            if english and english not in keys:
                number = text.count('\n', 0, match.start()) + 1
                found.append('%s:%d: "%s" has no Polish entry in src/app/state/messages_pl*.cpp' % (path, number, english))
    if len(keys) < 100:
        found.append('only %d Polish entries found under %s' % (len(keys), root))
    if len(files) < 5:
        found.append('only %d panel files found under %s' % (len(files), root))
    for line in found:
        print(line)
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
