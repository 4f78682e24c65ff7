#!/bin/bash
# Makes assets/web-page.png, docs/browser.md's screenshot of the page in the browser, with the browser
# test's driver (tests/web/browser_test.py figure): the page built by `make web`, served on
# 127.0.0.1, in headless Chromium on SwiftShader, side by side with the panel at 1280x800.
# Usage: docs/make-web-figure.sh   (needs `make build web` first)
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 tests/web/browser_test.py figure --site build-web --test-pages build-web/cmake/test-pages \
  --eggshade build/eggshade --image-check build/tests/web/web_image_check --chromium chromium --work "$work"
cp "$work/web-page.png" assets/web-page.png
echo "assets/web-page.png"
