#!/usr/bin/env python3
"""check_labels.py CTEST BUILD_DIR: every CTest test has exactly one label of what it needs to
run, unit (CPU only), gl (a headless GL context), window (Xvfb) or web (headless Chromium), so
that `ctest -L unit` and the others together are the whole suite. Exit 1 with one line per test
that has none or several (a gtest executable not built yet shows as its *_NOT_BUILT test)."""
import json
import subprocess
import sys

KINDS = {"unit", "gl", "window", "web"}

ctest, build = sys.argv[1], sys.argv[2]
listing = json.loads(subprocess.run([ctest, "--test-dir", build, "--show-only=json-v1"], check=True,
                                    capture_output=True, text=True).stdout)
problems = []
for test in listing["tests"]:
    labels = set()
    for prop in test.get("properties", []):
        if prop["name"] == "LABELS":
            labels.update(prop["value"])
    kinds = labels & KINDS
    if len(kinds) != 1:
        problems.append("%s: labels %s, want exactly one of %s" %
                        (test["name"], sorted(labels) or "none", ", ".join(sorted(KINDS))))
if len(listing["tests"]) < 100:
    problems.append("only %d tests listed in %s" % (len(listing["tests"]), build))
for line in problems:
    print(line)
sys.exit(1 if problems else 0)
