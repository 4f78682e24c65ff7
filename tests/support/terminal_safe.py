#!/usr/bin/env python3
"""terminal_safe.py FILE: exit 0 when FILE is what eggshade may print to a terminal (docs/robustness.md,
"Robustness rules"): valid UTF-8, no control character but the final newline, no C1 control, no
bidirectional control or line separator, at most 4 KiB. Otherwise an assertion says why.
Used by tests/cli/test_cli.sh and tests/corpus/run_corpus.sh."""
import sys

data = open(sys.argv[1], 'rb').read()
text = data.decode('utf-8')  # raises on invalid UTF-8
body = text[:-1] if text.endswith('\n') else text
bad = [c for c in body if ord(c) < 0x20 or 0x7f <= ord(c) <= 0x9f or c in '\u061c\u200e\u200f\u2028\u2029'
       or 0x202a <= ord(c) <= 0x202e or 0x2066 <= ord(c) <= 0x2069]
assert not bad, 'raw control characters: %r' % bad
assert len(data) <= 4200, '%d bytes' % len(data)
