#!/usr/bin/python3
"""The browser tests of eggshade's web page (docs/browser.md; tests/web/CMakeLists.txt).

Headless Chromium renders WebGL 2 on SwiftShader (software Vulkan under ANGLE); the tests drive it
through the DevTools protocol: they serve the page on 127.0.0.1, wait for its title, read its
console, press real keys (Input.dispatchKeyEvent) and take screenshots, which are compared with
`eggshade render` of the same scene and size by web_image_check. Debian's python3 with
python3-websocket; nothing else.

usage: browser_test.py CASE --site DIR --test-pages DIR --eggshade BIN --image-check BIN
                       --chromium BIN --work DIR
CASE is a test (ready, matches_render, keys, compare, panel, files, page_shortcuts, page_menus,
page_language, context_loss, link, address, phone, scene_hash, bad_values,
glsl330, shaders, analytic_side, lobe, slice, progressive, weight), frame_time, a measurement (make bench-web), which asserts nothing, or figure,
docs/browser.md's picture of the page (docs/make-web-figure.sh).
"""
import argparse
import base64
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
import zlib

import websocket

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'tools'))
from web_server import PrecompressedHandler  # noqa: E402 (make serve-web's server: tools/web_server.py)

# Tolerances of a page's egg against `eggshade render` (llvmpipe) over the egg's interior,
# the silhouette eroded by 2 pixels: both evaluate the same GLSL in 32-bit floats, so only
# rounding differs. Differences in 8-bit steps, the largest channel's per pixel.
INTERIOR_ERODE = 2
MAX_MEAN = 2.0        # the issue's bound
MAX_MAX = 8           # no pixel of the interior off by more than this
OVER_THRESHOLD = 4    # ...and at most MAX_SHARE_OVER of them by more than 4
MAX_SHARE_OVER = 0.001
# Two shadings at N = 12 differ visibly: at least this share of the interior by more than 16.
MIN_SHARE_CHANGED = 0.05
FLAT_EDGE_STEP = 8    # Flat: pixels next to a step over 8 in the reference are facet edges
READY_TIMEOUT_S = 60
PAGE_BUDGET_BYTES = 1000000  # a cold load's whole transfer (issue 22: 1.0 MB compressed)


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


# --- The page's files on 127.0.0.1 ------------------------------------------------------------

class SiteHandler(PrecompressedHandler):
    """build-web/ at /, the build tree's test pages at /test-pages/, sent as make serve-web sends them."""
    site = test_pages = None

    def translate_path(self, path):
        path = path.split('?', 1)[0].split('#', 1)[0]
        if path.startswith('/test-pages/'):
            return os.path.join(self.test_pages, os.path.basename(path))
        return os.path.join(self.site, os.path.basename(path) or 'index.html')

    def end_headers(self):
        self.send_header('Cache-Control', 'no-store')
        super().end_headers()

    def log_message(self, *args):
        pass


def serve(site, test_pages):
    handler = type('Handler', (SiteHandler,), {'site': site, 'test_pages': test_pages})
    server = http.server.ThreadingHTTPServer(('127.0.0.1', 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


# --- Chromium and the DevTools protocol -------------------------------------------------------

class Browser:
    """One headless Chromium with a fresh profile, and its one page over the DevTools protocol."""

    FLAGS = ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
             '--disable-background-networking', '--disable-component-update', '--disable-default-apps',
             '--disable-sync', '--disable-extensions', '--disable-client-side-phishing-detection',
             '--no-first-run', '--no-default-browser-check', '--metrics-recording-only', '--mute-audio',
             '--password-store=basic', '--window-size=1400,1000', '--remote-debugging-port=0']

    def __init__(self, chromium):
        self.profile = tempfile.mkdtemp(prefix='eggshade-chromium-')
        self.process = subprocess.Popen([chromium, *self.FLAGS, '--user-data-dir=' + self.profile, 'about:blank'],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.profile, 'DevToolsActivePort')
        deadline = time.time() + 30
        while not (os.path.exists(port_file) and open(port_file).read().count('\n') >= 1):
            check(self.process.poll() is None, 'chromium exited at start (status %s)' % self.process.returncode)
            check(time.time() < deadline, 'chromium did not open its DevTools port in 30 s')
            time.sleep(0.1)
        port = int(open(port_file).read().split('\n')[0])
        targets = json.load(urllib.request.urlopen('http://127.0.0.1:%d/json/list' % port))
        page = next(t for t in targets if t['type'] == 'page')
        self.socket = websocket.create_connection(page['webSocketDebuggerUrl'], timeout=60, suppress_origin=True)
        self.next_id = 0
        self.console = []  # (level, text) since the last open()
        for domain in ('Page', 'Runtime', 'Log'):
            self.call(domain + '.enable')
        self.call('Emulation.setFocusEmulationEnabled', enabled=True)  # key events without a focused window
        self.downloads = os.path.join(self.profile, 'downloads')
        os.makedirs(self.downloads)
        self.call('Browser.setDownloadBehavior', behavior='allow', downloadPath=self.downloads)
        self.file_chooser = None  # the backend node of the last file input whose chooser opened
        self.dialogs = []  # the types of the JavaScript dialogs the pages opened (beforeunload…)
        self.network = []  # (method, params) of the Network events, once Network.enable is called
        self.downloads_begun = []  # the suggested name of each download the page began

    def close(self):
        try:
            self.socket.close()
        finally:
            self.process.terminate()
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
            shutil.rmtree(self.profile, ignore_errors=True)

    def call(self, method, **params):
        self.next_id += 1
        self.socket.send(json.dumps({'id': self.next_id, 'method': method, 'params': params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get('id') == self.next_id:
                if 'error' in message:
                    raise Failure('%s: %s' % (method, message['error']))
                return message.get('result', {})
            self.event(message)

    def event(self, message):
        method, params = message.get('method'), message.get('params', {})
        if method is None:
            return  # the reply to a call nobody waits for (a dialog's answer)
        if method == 'Runtime.consoleAPICalled':
            text = ' '.join(str(a.get('value', a.get('description', ''))) for a in params.get('args', []))
            self.console.append((params['type'], text))
        elif method == 'Runtime.exceptionThrown':
            details = params['exceptionDetails']
            frames = details.get('stackTrace', {}).get('callFrames', [])
            self.console.append(('exception', details.get('exception', {}).get('description', details['text']) +
                                 ''.join(' at %s' % f['functionName'] for f in frames[:4])))
        elif method == 'Log.entryAdded':
            self.console.append((params['entry']['level'], params['entry']['text']))
        elif method.startswith('Network.'):
            self.network.append((method, params))
        elif method == 'Page.fileChooserOpened':
            self.file_chooser = params['backendNodeId']
        elif method == 'Page.javascriptDialogOpening':
            # A page with unsaved edits asks before it is left (beforeunload): the tests leave it.
            # Answered without waiting for the reply, which may come inside another call's loop.
            self.dialogs.append(params['type'])
            self.socket.send(json.dumps({'id': 10 ** 9 + len(self.dialogs), 'method': 'Page.handleJavaScriptDialog',
                                         'params': {'accept': True}}))
        elif method == 'Page.downloadWillBegin':
            self.downloads_begun.append(params['suggestedFilename'])

    def evaluate(self, expression, await_promise=False):
        result = self.call('Runtime.evaluate', expression=expression, returnByValue=True, awaitPromise=await_promise)
        if 'exceptionDetails' in result:
            raise Failure('%s: %s' % (expression, result['exceptionDetails']))
        return result['result'].get('value')

    def open(self, url):
        """Loads `url` afresh and waits for its title: 'eggshade' (ready) or 'eggshade: error: …'."""
        self.call('Page.navigate', url='about:blank')  # so that a change of the #fragment alone reloads
        self.wait_title('about:blank', lambda title: True, 'location.href == "about:blank" && ')
        self.console = []
        self.call('Page.navigate', url=url)
        return self.wait_title(url, self.settled, 'location.href != "about:blank" && ')

    @staticmethod
    def settled(title):
        return title == 'eggshade' or title.startswith('eggshade: error:')

    def set_hash(self, fragment):
        """Changes location.hash on the open page, which loads itself again; returns the new title."""
        self.console = []
        self.evaluate('window.eggshadeTestMark = 1; location.hash = %s' % json.dumps(fragment))
        return self.wait_title('the page with ' + fragment[:20], self.settled, 'window.eggshadeTestMark === undefined && ')

    def wait_title(self, what, done, condition=''):
        deadline = time.time() + READY_TIMEOUT_S
        while True:
            try:
                title = self.evaluate('%sdocument.readyState == "complete" ? document.title : null' % condition)
            except Failure as e:
                # The page loads itself again (a new #scene, a navigation): an evaluation the old
                # document had begun is dropped with this error; the new document answers the next.
                if 'Inspected target navigated or closed' not in str(e):
                    raise
                title = None
            if title is not None and done(title):
                return title
            check(time.time() < deadline, '%s: no title after %d s (title %r, console %s)'
                  % (what, READY_TIMEOUT_S, title, self.console))
            time.sleep(0.1)

    def next_frames(self, count=2):
        self.evaluate('new Promise(done => { let n = %d; const step = () => --n ? requestAnimationFrame(step)'
                      ' : done(); requestAnimationFrame(step); })' % count, await_promise=True)

    def stats(self):
        return json.loads(self.evaluate('Module.ccall("eggshade_frame_stats", "string", [], [])'))

    def screenshot(self, path, width, height):
        self.next_frames()
        shot = self.call('Page.captureScreenshot', format='png', fromSurface=True,
                         clip={'x': 0, 'y': 0, 'width': width, 'height': height, 'scale': 1})
        with open(path, 'wb') as f:
            f.write(base64.b64decode(shot['data']))
        return path

    def press(self, key):
        """A real key press: keyDown with its text (so keydown and keypress fire), then keyUp."""
        code = ord(key.upper())
        common = {'key': key, 'code': 'Key' + key.upper(), 'windowsVirtualKeyCode': code, 'nativeVirtualKeyCode': code}
        self.call('Input.dispatchKeyEvent', type='keyDown', text=key, unmodifiedText=key, **common)
        self.call('Input.dispatchKeyEvent', type='keyUp', **common)

    def mouse(self, kind, x, y, button='none', buttons=0, modifiers=0, **extra):
        self.call('Input.dispatchMouseEvent', type=kind, x=x, y=y, button=button, buttons=buttons,
                  modifiers=modifiers, clickCount=1 if kind in ('mousePressed', 'mouseReleased') else 0, **extra)

    def click(self, x, y, modifiers=0):
        """A real left click at (x, y) CSS pixels: the pointer moves there, presses, and releases
        after a display frame (so that the viewer's frames see the press and then the release)."""
        self.mouse('mouseMoved', x, y, modifiers=modifiers)
        self.next_frames(1)
        self.mouse('mousePressed', x, y, 'left', 1, modifiers)
        self.next_frames(2)
        self.mouse('mouseReleased', x, y, 'left', 0, modifiers)
        self.next_frames(2)

    def wheel(self, x, y, delta_y):
        """A wheel notch (delta_y > 0: down, Chromium's 100 pixels a notch) with the pointer at (x, y)
        first, as a user's: the panel scrolls only under the pointer."""
        self.mouse('mouseMoved', x, y)
        self.next_frames(1)
        self.mouse('mouseWheel', x, y, deltaX=0, deltaY=delta_y)
        self.next_frames(2)

    def items(self):
        """The panel's widgets in the last frame (eggshade_panel_items), in CSS pixels."""
        ratio = self.evaluate('devicePixelRatio')
        items = json.loads(self.evaluate('Module.ccall("eggshade_panel_items", "string", [], [])'))
        for item in items:
            for key in ('x', 'y', 'width', 'height'):
                item[key] /= ratio
        return items

    def item(self, label):
        found = [i for i in self.items() if i['label'] == label]
        check(found, 'the panel has no %r (it has %s)' % (label, sorted({i['label'] for i in self.items()})))
        return found[0]

    def click_item(self, label, window='eggshade'):
        """Clicks the panel's widget `label`, scrolling the panel (wheel events over it) until it
        is in view. ImGui reports a widget scrolled out of view only when it is a header: one that
        is not listed is looked for downwards, then upwards once the panel's end is reached."""
        down, turned = True, False
        for _ in range(80):
            items = self.items()
            found = [i for i in items if i['label'] == label]
            if found and found[0]['visible']:
                item = found[0]
                self.click(item['x'] + min(item['width'] / 2, 40), item['y'] + item['height'] / 2)
                return
            shown = [i for i in items if i['window'] == window and i['visible']]
            check(shown, 'the %s window shows no widget' % window)
            if found:
                down = found[0]['y'] > shown[0]['y']
            # Three notches a step: less than the panel's height, so no widget is passed over unseen.
            self.wheel(shown[0]['x'] + 20, shown[0]['y'] + 5, 300 if down else -300)
            if not found and [(i['label'], i['y']) for i in self.items() if i['visible']] == \
                    [(i['label'], i['y']) for i in items if i['visible']]:
                check(not turned, 'the panel has no %r anywhere' % label)
                down, turned = not down, True  # the end: the other way
        raise Failure('%r did not scroll into view' % label)

    def download(self, name, timeout=30):
        """The path of the downloaded file `name` once complete."""
        path = os.path.join(self.downloads, name)
        deadline = time.time() + timeout
        while not os.path.exists(path):
            check(time.time() < deadline, 'no download %s (the downloads: %s)' % (name, os.listdir(self.downloads)))
            time.sleep(0.1)
        return path

    def problems(self):
        """Console errors and warnings (WebGL reports its errors as warnings)."""
        return [(level, text) for level, text in self.console if level in ('error', 'warning', 'exception', 'assert')]


# --- The cases --------------------------------------------------------------------------------

class Session:
    def __init__(self, args):
        self.args = args
        os.makedirs(args.work, exist_ok=True)
        self.server = serve(os.path.abspath(args.site), os.path.abspath(args.test_pages))
        self.base = 'http://127.0.0.1:%d/' % self.server.server_address[1]
        self.browser = Browser(args.chromium)

    def close(self):
        self.browser.close()
        self.server.shutdown()

    def path(self, name):
        return os.path.join(self.args.work, name)

    def render(self, name, *options):
        """`eggshade render` of the same scene: the reference image."""
        out = self.path(name)
        run = subprocess.run([self.args.eggshade, 'render', *options, '--output', out], capture_output=True, text=True)
        check(run.returncode == 0, 'eggshade render %s: %s' % (' '.join(options), run.stderr))
        return out

    def command_line_error(self, *args):
        """The one line `eggshade ARGS` writes on stderr (it must fail)."""
        run = subprocess.run([self.args.eggshade, *args], capture_output=True, text=True)
        check(run.returncode != 0 and run.stderr.count('\n') == 1, 'eggshade %s: expected one error line, got '
              'status %d and %r' % (' '.join(args), run.returncode, run.stderr))
        return run.stderr.rstrip('\n')

    def compare(self, reference, actual, label, threshold=OVER_THRESHOLD, steps=0, diff=None):
        diff = diff or actual.replace('.png', '-diff.png')
        run = subprocess.run([self.args.image_check, 'compare', reference, actual, str(INTERIOR_ERODE), str(steps),
                              str(threshold), diff], capture_output=True, text=True)
        check(run.returncode == 0, '%s: web_image_check: %s%s' % (label, run.stdout, run.stderr))
        return json.loads(run.stdout)

    def expect_match(self, reference, actual, label, shading='phong'):
        # Flat's facet edges are left out like the silhouette: where two facets meet, each
        # rasteriser's multisampling mixes them in its own proportions.
        steps = FLAT_EDGE_STEP if shading == 'flat' else 0
        d = self.compare(reference, actual, label, steps=steps)
        print('%s: page vs render over %d interior pixels%s: mean %.3f, max %d, over %d: %.4f %%'
              % (label, d['compared'], ' (facet edges left out)' if steps else '', d['mean'], d['max'],
                 OVER_THRESHOLD, 100 * d['share_over']))
        check(d['compared'] > 1000, '%s: the reference shows no egg' % label)
        check(d['mean'] <= MAX_MEAN and d['max'] <= MAX_MAX and d['share_over'] <= MAX_SHARE_OVER,
              '%s: the page differs from eggshade render (%s; allowed mean %.1f, max %d, share over %d %.3f %%); '
              'images: %s %s and the difference x8 %s' % (label, d, MAX_MEAN, MAX_MAX, OVER_THRESHOLD,
                                                          100 * MAX_SHARE_OVER, reference, actual,
                                                          actual.replace('.png', '-diff.png')))

    def expect_ready(self, url):
        title = self.browser.open(self.base + url)
        check(title == 'eggshade', '%s: the page failed: %s' % (url, title))
        check(not self.browser.problems(), '%s: console errors or warnings: %s' % (url, self.browser.problems()))

    def expect_error(self, url, expected):
        title = self.browser.open(self.base + url)
        print('%s -> %s' % (url, title))
        check(title == expected, '%s: title %r, expected the command line\'s %r' % (url, title, expected))
        # (The status line's first text; a link to the defaults may follow it.)
        status = self.browser.evaluate('document.getElementById("status").firstChild.nodeValue')
        check(status == expected, '%s: the page shows %r' % (url, status))
        check(any(expected in text for _, text in self.browser.console), '%s: %r is not on the console' % (url, expected))


def case_ready(s):
    # The whole viewer: the panel with its sections, beside the egg.
    s.expect_ready('?width=1280&height=800')
    check(s.browser.evaluate('[canvas.width, canvas.height]') == [1280, 800], 'the canvas is not 1280x800')
    # The page starts as the viewer does: Gouraud beside Phong (docs/browser.md).
    check(s.browser.stats()['layout'] == 'side', 'the page does not start side by side: %s' % s.browser.stats())
    check(s.browser.evaluate('document.getElementById("status").hidden'), 'the status line still shows')
    labels = {i['label'] for i in s.browser.items() if i['window'] == 'eggshade'}
    for section in ('Lessons', 'Shading', 'Comparison', 'Probe', 'Material', 'Lights', 'Camera', 'Scene', 'Stats'):
        check(section in labels, 'the panel has no %s section (it has %s)' % (section, sorted(labels)))
    s.browser.screenshot(s.path('ready-panel.png'), 1280, 800)
    # Without the panel (?panel=0) the canvas shows the egg alone.
    s.expect_ready('?width=640&height=400&panel=0')
    check(s.browser.items() == [], 'the panel shows with ?panel=0: %s' % s.browser.items())
    renderer = s.browser.evaluate('(() => { const gl = document.createElement("canvas").getContext("webgl2");'
                                  ' const info = gl.getExtension("WEBGL_debug_renderer_info");'
                                  ' return gl.getParameter(info.UNMASKED_RENDERER_WEBGL); })()')
    print('WebGL 2 renderer:', renderer)
    check('SwiftShader' in renderer, 'not SwiftShader: %s' % renderer)
    s.browser.screenshot(s.path('ready.png'), 640, 400)
    # Without a size the canvas fills the window, in device pixels.
    s.expect_ready('')
    size = s.browser.evaluate('[canvas.width, canvas.height, innerWidth * devicePixelRatio, innerHeight * devicePixelRatio]')
    check(size[0] == round(size[2]) and size[1] == round(size[3]), 'the canvas does not fill the window: %s' % size)


def case_matches_render(s):
    # The panel hidden (?panel=0), one egg (?layout=single): the egg is framed in the whole canvas,
    # as render frames it.
    for label, query, options in [('default', 'width=640&height=400', []),
                                  ('gouraud-n12', 'width=640&height=400&shading=gouraud&subdivisions=12',
                                   ['--shading', 'gouraud', '--subdivisions', '12']),
                                  ('specular-terms', 'width=480&height=300&terms=specular&specular=phong&samples=1',
                                   ['--terms', 'specular', '--specular', 'phong', '--samples', '1'])]:
        width, height = (640, 400) if 'width=640' in query else (480, 300)
        s.expect_ready('?panel=0&layout=single&' + query)
        actual = s.browser.screenshot(s.path(label + '-page.png'), width, height)
        reference = s.render(label + '-render.png', '--width', str(width), '--height', str(height), *options)
        s.expect_match(reference, actual, label)


def wait_stats(s, what, done, timeout=10):
    """Waits until done(stats) (the page's eggshade_frame_stats) after a new frame."""
    deadline = time.time() + timeout
    while True:
        stats = s.browser.stats()
        if done(stats):
            s.browser.next_frames(2)
            return stats
        check(time.time() < deadline, '%s: the page did not change (%s)' % (what, stats))
        time.sleep(0.05)


def case_keys(s):
    s.expect_ready('?panel=0&layout=single&width=640&height=400&subdivisions=12')
    shots = {'phong': s.browser.screenshot(s.path('keys-start.png'), 640, 400)}
    for key, shading in [('g', 'gouraud'), ('f', 'flat'), ('a', 'analytic'), ('p', 'phong')]:
        drawn = s.browser.stats()['drawn']
        s.browser.press(key)
        deadline = time.time() + 10
        while not (s.browser.stats()['shading'] == shading and s.browser.stats()['drawn'] > drawn):
            check(time.time() < deadline, 'key %s: the page did not switch to %s (%s)' % (key, shading, s.browser.stats()))
            time.sleep(0.05)
        shot = s.browser.screenshot(s.path('keys-%s.png' % shading), 640, 400)
        reference = s.render('keys-%s-render.png' % shading, '--width', '640', '--height', '400',
                             '--subdivisions', '12', '--shading', shading)
        s.expect_match(reference, shot, 'key %s' % key.upper(), shading)
        # Analytic is Phong with the exact normal: at N = 12 it differs from Phong only a little
        # (what the analytic shading is for), so only its match with `render` is asked.
        if shading not in ('phong', 'analytic'):
            changed = s.compare(shots['phong'], shot, 'key %s against the start' % key.upper(), threshold=16,
                                diff=s.path('keys-%s-vs-start-diff.png' % shading))
            print('key %s: %.1f %% of the interior changed by more than 16 from the start (Phong)'
                  % (key.upper(), 100 * changed['share_over']))
            check(changed['share_over'] >= MIN_SHARE_CHANGED, 'key %s did not change the egg enough: %s'
                  % (key.upper(), changed))
    # Back at Phong: that frame was drawn in parts (the egg's and the markers' boxes) over the
    # kept pixels, the first one whole; they are the same image, bit for bit (the page resolves the
    # whole multisampled image: docs/performance.md "Progressive frames").
    run = subprocess.run([s.args.image_check, 'identical', shots['phong'], shot], capture_output=True, text=True)
    check(run.returncode == 0, 'web_image_check: %s%s' % (run.stdout, run.stderr))
    same = json.loads(run.stdout)
    print('Phong again, drawn in parts, against the first frame, drawn whole: %s' % same)
    check(same['pixels'] == 0, 'the frame drawn in parts differs from the one drawn whole: %s (%s, %s)'
          % (same, shots['phong'], shot))
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def press_named(browser, key, code):
    """A real press of a named key (F11, PageDown...): keyDown (rawKeyDown, no text) and keyUp,
    with its Windows key code, which Emscripten's GLFW reads."""
    common = {'key': key, 'code': key, 'windowsVirtualKeyCode': code, 'nativeVirtualKeyCode': code}
    browser.call('Input.dispatchKeyEvent', type='rawKeyDown', **common)
    browser.call('Input.dispatchKeyEvent', type='keyUp', **common)


def case_presentation(s):
    """F11 asks the Fullscreen API on the key press (the page's whole document goes fullscreen),
    presentation mode is on, PgDn goes to the next lesson step, F11 again leaves both."""
    s.expect_ready('?layout=single&width=640&height=400&subdivisions=12')

    def wait_for(what, done, timeout=10):
        deadline = time.time() + timeout
        while not done():
            check(time.time() < deadline, 'the page never %s (stats %s, fullscreen element %s)'
                  % (what, s.browser.stats(), s.browser.evaluate('String(document.fullscreenElement)')))
            time.sleep(0.05)

    # The page keeps the browser's own F11 from toggling its fullscreen too: a listener added after
    # the page's sees the keydown's default prevented.
    s.browser.evaluate("window.addEventListener('keydown', e => { if (e.key == 'F11')"
                       " window.f11Prevented = e.defaultPrevented; })")
    press_named(s.browser, 'F11', 122)
    wait_for('prevented the browser\'s F11', lambda: s.browser.evaluate('window.f11Prevented === true'))
    wait_for('went fullscreen', lambda: s.browser.evaluate('document.fullscreenElement === document.documentElement'))
    wait_for('started presenting', lambda: s.browser.stats()['presenting'])
    press_named(s.browser, 'PageDown', 34)  # outside a lesson: lesson 1, its first step
    wait_for('started lesson 1', lambda: (s.browser.stats()['lesson'], s.browser.stats()['step']) == (0, 0))
    press_named(s.browser, 'PageDown', 34)
    wait_for('went to the next step', lambda: (s.browser.stats()['lesson'], s.browser.stats()['step']) == (0, 1))
    press_named(s.browser, 'PageUp', 33)
    wait_for('went back a step', lambda: s.browser.stats()['step'] == 0)
    press_named(s.browser, 'F11', 122)
    wait_for('left fullscreen', lambda: s.browser.evaluate('document.fullscreenElement === null'))
    wait_for('stopped presenting', lambda: not s.browser.stats()['presenting'])
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_compare(s):
    # The page starts with two eggs side by side, as `render --layout side` draws them; C: one egg;
    # C again: the two.
    s.expect_ready('?panel=0&width=640&height=400')
    check(s.browser.stats()['layout'] == 'side', 'the page does not start side by side: %s' % s.browser.stats())
    two = s.browser.screenshot(s.path('compare-side-page.png'), 640, 400)
    reference = s.render('compare-side-render.png', '--width', '640', '--height', '400', '--layout', 'side')
    s.expect_match(reference, two, 'the start (side by side)')
    s.browser.press('c')
    wait_stats(s, 'key C', lambda st: st['layout'] == 'single')
    one = s.browser.screenshot(s.path('compare-single.png'), 640, 400)
    s.expect_match(s.render('compare-single-render.png', '--width', '640', '--height', '400'), one, 'key C (one egg)')
    changed = s.compare(one, two, 'key C against two eggs', threshold=16, diff=s.path('compare-vs-single-diff.png'))
    print('key C: %.1f %% of the single egg changed by more than 16' % (100 * changed['share_over']))
    check(changed['share_over'] >= MIN_SHARE_CHANGED, 'key C did not change the picture: %s' % changed)
    s.browser.press('c')
    wait_stats(s, 'key C again', lambda st: st['layout'] == 'side')
    s.expect_match(reference, s.browser.screenshot(s.path('compare-back-page.png'), 640, 400),
                   'key C again (side by side)')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_panel(s):
    # The panel through real mouse events, as a user clicks it; each click must change the egg.
    # One egg: the Shading section's choice is the scene's (side by side it is greyed out).
    s.expect_ready('?layout=single&width=1280&height=800&subdivisions=12')
    shots = [s.browser.screenshot(s.path('panel-0-start.png'), 1280, 800)]

    def changed_since(label):
        shot = s.browser.screenshot(s.path('panel-%d-%s.png' % (len(shots), label.replace(' ', '-'))), 1280, 800)
        d = s.compare(shots[-1], shot, label, threshold=16, diff=shot.replace('.png', '-diff.png'))
        print('%s: %.1f %% of the egg changed by more than 16' % (label, 100 * d['share_over']))
        check(d['share_over'] >= MIN_SHARE_CHANGED, '%s did not change the egg: %s' % (label, d))
        shots.append(shot)

    s.browser.click_item('Gouraud')  # the Shading section's radio button
    wait_stats(s, 'the Gouraud radio button', lambda st: st['shading'] == 'gouraud')
    changed_since('Gouraud radio')
    s.browser.click_item('Comparison')  # a closed header opens
    check(s.browser.item('Comparison')['open'], 'the Comparison header did not open')
    s.browser.click_item('side by side (C)')
    wait_stats(s, 'the side by side radio button', lambda st: st['layout'] == 'side')
    changed_since('side by side radio')
    s.browser.click_item('single view')
    wait_stats(s, 'the single view radio button', lambda st: st['layout'] == 'single')
    shots.append(s.browser.screenshot(s.path('panel-single-again.png'), 1280, 800))
    # A lesson sets up its scene: 4, Gouraud's lost highlight, is a coarse Gouraud/Phong comparison.
    lesson = next(i['label'] for i in s.browser.items() if i['label'].startswith('4. '))
    s.browser.click_item(lesson)
    wait_stats(s, 'lesson 4', lambda st: st['layout'] != 'single' or st['subdivisions'] != 12)
    changed_since('lesson 4')
    s.browser.click_item('leave the lesson (the scene before it comes back)')
    wait_stats(s, 'leaving the lesson', lambda st: st['layout'] == 'single' and st['subdivisions'] == 12)
    # A left drag over the egg orbits the camera; one over the panel does not.
    before = s.browser.stats()['scene']['camera']
    panel = s.browser.item('Shading')
    s.browser.mouse('mouseMoved', panel['x'] + 150, panel['y'] + 60)
    s.browser.mouse('mousePressed', panel['x'] + 150, panel['y'] + 60, 'left', 1)
    s.browser.next_frames(2)
    s.browser.mouse('mouseMoved', panel['x'] + 250, panel['y'] + 70, 'left', 1)
    s.browser.mouse('mouseReleased', panel['x'] + 250, panel['y'] + 70, 'left', 0)
    s.browser.next_frames(3)
    check(s.browser.stats()['scene']['camera'] == before, 'a drag on the panel moved the camera')
    # The same with no frame between the move onto the panel, the press and the drag over the egg
    # (docs/robustness.md, who owns a press): the last frame saw the pointer over the egg.
    s.browser.mouse('mouseMoved', 800, 400)
    s.browser.next_frames(2)
    s.browser.mouse('mouseMoved', panel['x'] + 150, panel['y'] + 60)
    s.browser.mouse('mousePressed', panel['x'] + 150, panel['y'] + 60, 'left', 1)
    for x in (500, 700, 900):
        s.browser.mouse('mouseMoved', x, 400, 'left', 1)
    s.browser.mouse('mouseReleased', 900, 400, 'left', 0)
    s.browser.next_frames(3)
    check(s.browser.stats()['scene']['camera'] == before, 'a drag pressed on the panel at once moved the camera')
    s.browser.mouse('mouseMoved', 800, 400)
    s.browser.mouse('mousePressed', 800, 400, 'left', 1)
    s.browser.next_frames(2)
    for x in range(810, 900, 10):
        s.browser.mouse('mouseMoved', x, 400, 'left', 1)
        s.browser.next_frames(1)
    s.browser.mouse('mouseReleased', 900, 400, 'left', 0)
    after = wait_stats(s, 'a left drag over the egg', lambda st: st['scene']['camera'] != before)['scene']['camera']
    print('left drag over the egg: camera azimuth %s -> %s' % (before['azimuth'], after['azimuth']))
    changed_since('left drag')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_files(s):
    # Open through the panel's button and the browser's file chooser, as a user does.
    s.browser.call('Page.setInterceptFileChooserDialog', enabled=True)
    s.expect_ready('?width=1280&height=800&layout=single')  # G below sets the scene's own shading
    scene_file = s.path('gold.json')
    with open(scene_file, 'w') as f:
        json.dump(SCENE, f)

    def choose(path):
        s.browser.file_chooser = None
        if not s.browser.item('Scene')['open']:
            s.browser.click_item('Scene')
        s.browser.click_item('Open...')
        deadline = time.time() + 10
        while s.browser.file_chooser is None:
            check(time.time() < deadline, 'the open... button opened no file chooser')
            s.browser.evaluate('1')  # lets the protocol's events arrive
            time.sleep(0.05)
        s.browser.call('DOM.setFileInputFiles', files=[path], backendNodeId=s.browser.file_chooser)

    choose(scene_file)
    stats = wait_stats(s, 'opening gold.json', lambda st: st['scene_file'] == 'gold.json')
    check('opened gold.json' in stats['toasts'] and not stats['unsaved'], 'after the open: %s' % stats)
    check(stats['scene']['material']['shininess'] == SCENE['material']['shininess'], 'not the file\'s scene: %s' % stats)
    # A bad file: the command line's message (with the file's name), and the scene stays.
    bad = s.path('bad-range.json')
    with open(bad, 'w') as f:
        json.dump({"camera": {"elevation": 95}}, f)
    expected = s.command_line_error('render', '--scene', bad, '--output', s.path('never.png'))
    choose(bad)
    stats = wait_stats(s, 'opening bad-range.json', lambda st: any('bad-range.json' in t for t in st['toasts']))
    said = [t for t in stats['toasts'] if 'bad-range.json' in t][0]
    print('a bad file: %s' % said)
    check('eggshade: error: ' + said == expected.replace(bad, 'bad-range.json'),
          'the page says %r, the command line %r' % (said, expected))
    check(stats['scene_file'] == 'gold.json', 'the bad file replaced the scene: %s' % stats)
    # Save: the scene as a download, which the command line reads back as the same scene.
    # G changes the view's shading (saved with the scene, no unsaved mark: docs/viewer.md
    # "What counts as unsaved"); sRGB is an edit of the scene, which marks it.
    s.browser.press('g')
    wait_stats(s, 'key G', lambda st: st['scene']['shading'] == 'gouraud' and not st['unsaved'])
    s.browser.click_item('sRGB output')
    wait_stats(s, 'sRGB output', lambda st: st['unsaved'] and st['scene']['srgb'])
    # Over unsaved changes a chosen file waits for the unsaved-changes dialog, as the viewer's
    # Open does; Cancel keeps the scene and its changes.
    choose(scene_file)
    stats = wait_stats(s, 'the unsaved-changes dialog for a chosen file', lambda st: st['dialog'])
    check(stats['scene']['srgb'] and stats['unsaved'], 'the chosen file opened before the dialog: %s' % stats)
    s.browser.click_item('Cancel (Esc)', window='Unsaved changes###unsaved')
    stats = wait_stats(s, 'the dialog cancelled', lambda st: not st['dialog'])
    check(stats['scene']['srgb'] and stats['unsaved'], 'Cancel lost the changes: %s' % stats)
    s.browser.click_item('Save')
    saved = s.browser.download('gold.json')
    stats = wait_stats(s, 'save', lambda st: not st['unsaved'])
    out = subprocess.run([s.args.eggshade, 'render', '--scene', saved, '--output', s.path('saved.png'),
                          '--width', '64', '--height', '64'], capture_output=True, text=True)
    check(out.returncode == 0, 'the saved scene does not render: %s' % out.stderr)
    with open(saved) as f:
        check(json.load(f) == stats['scene'], 'the download is not the page\'s scene')
    check(stats['scene']['shading'] == 'gouraud' and stats['scene']['srgb'], 'the saved scene lost the changes')
    # The screenshot: a PNG download of what the canvas shows, panel included. Compared over the
    # scene area (right of the panel's widgets) with the canvas captured before the click: after
    # it the panel says "screenshot saved" and a toast shows, which the screenshot must not hold.
    # The save's own toast ("saved ...") first goes: it would fade while both images are taken.
    wait_stats(s, "the save's toast gone", lambda st: not st['toasts'], timeout=20)
    before = s.browser.screenshot(s.path('files-canvas-before.png'), 1280, 800)
    s.browser.click_item('screenshot (F12)')
    deadline = time.time() + 20
    while not [n for n in os.listdir(s.browser.downloads) if n.startswith('eggshade-') and n.endswith('.png')]:
        check(time.time() < deadline, 'no screenshot download: %s' % os.listdir(s.browser.downloads))
        time.sleep(0.1)
    time.sleep(0.5)
    name = [n for n in os.listdir(s.browser.downloads) if n.startswith('eggshade-') and n.endswith('.png')][0]
    s.browser.screenshot(s.path('files-canvas.png'), 1280, 800)  # for looking at
    panel_right = int(max(i['x'] + i['width'] for i in s.browser.items() if i['window'] == 'eggshade')) + 8
    scene_only = []
    for image, out in ((before, 'files-canvas-scene.png'), (s.browser.download(name), 'files-download-scene.png')):
        subprocess.run(['convert', image, '-crop', '%dx800+%d+0' % (1280 - panel_right, panel_right), '+repage',
                        s.path(out)], check=True)
        scene_only.append(s.path(out))
    d = s.compare(scene_only[0], scene_only[1], 'the screenshot download against the canvas', threshold=16,
                  diff=s.path('files-screenshot-diff.png'))
    print('screenshot download %s against the canvas: mean %.3f, over 16: %.3f %%' % (name, d['mean'], 100 * d['share_over']))
    check(d['mean'] <= MAX_MEAN and d['share_over'] <= 0.01, 'the downloaded screenshot is not the canvas: %s' % d)
    # A file dropped on the page opens the same way.
    other = dict(SCENE, egg={"subdivisions": 30})
    s.browser.evaluate('''(() => { const data = new DataTransfer();
        data.items.add(new File([%s], "dropped.json", {type: "application/json"}));
        canvas.dispatchEvent(new DragEvent("dragover", {dataTransfer: data, bubbles: true, cancelable: true}));
        canvas.dispatchEvent(new DragEvent("drop", {dataTransfer: data, bubbles: true, cancelable: true})); })()'''
                       % json.dumps(json.dumps(other)))
    stats = wait_stats(s, 'a dropped file', lambda st: os.path.basename(st['scene_file']) == 'dropped.json')
    check(stats['subdivisions'] == 30, 'the dropped scene did not open: %s' % stats)
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


MODIFIER_KEYS = {'ctrl': ('Control', 'ControlLeft', 17, 2), 'shift': ('Shift', 'ShiftLeft', 16, 8)}


def press_chord(browser, key, code, key_code, *modifiers):
    """A real press of `key` with `modifiers` ('ctrl', 'shift') held, as a user's: they go down
    first (Emscripten's GLFW reads them from its own key state), then the key, then all come up.
    rawKeyDown: no text, as a chord types none."""
    held = [MODIFIER_KEYS[m] for m in modifiers]
    bits = sum(m[3] for m in held)

    def send(kind, name, name_code, vk):
        browser.call('Input.dispatchKeyEvent', type=kind, key=name, code=name_code, windowsVirtualKeyCode=vk,
                     nativeVirtualKeyCode=vk, modifiers=bits if kind == 'rawKeyDown' or name == key else 0)
    for name, name_code, vk, _ in held:
        send('rawKeyDown', name, name_code, vk)
    send('rawKeyDown', key, code, key_code)
    send('keyUp', key, code, key_code)
    for name, name_code, vk, _ in reversed(held):
        send('keyUp', name, name_code, vk)


def wait_for(s, what, done, timeout=10):
    deadline = time.time() + timeout
    while not done():
        check(time.time() < deadline, 'the page never %s (stats %s)' % (what, s.browser.stats()))
        s.browser.evaluate('1')  # lets the protocol's events arrive
        time.sleep(0.05)


def watch_prevented(s):
    """A keydown listener added after the page's: what it saw of each key's defaultPrevented."""
    s.browser.evaluate("window.prevented = {}; window.addEventListener('keydown', e => { window.prevented["
                       "(e.ctrlKey ? 'Ctrl+' : '') + (e.shiftKey ? 'Shift+' : '') + e.key] = e.defaultPrevented; })")


def downloads_since(s, count, what, timeout=20):
    """The suggested names of the downloads the page began (Page.downloadWillBegin) after the
    first `count`, once there are some."""
    wait_for(s, 'began a download on ' + what, lambda: len(s.browser.downloads_begun) > count, timeout)
    return s.browser.downloads_begun[count:]


def only_the_panel(s, what):
    """No dialog, popup or in-canvas file browser is open: every widget is the panel's."""
    windows = {i['window'] for i in s.browser.items()}
    check(windows == {'eggshade'} and not s.browser.stats()['dialog'], '%s: a window opened: %s' % (what, windows))


def case_page_shortcuts(s):
    """The viewer's shortcuts that a browser binds too are the page's alone: the browser sees
    their keydown's default prevented (it would save the page, open a file, zoom, open DevTools),
    and they do what the viewer's do: Ctrl+S and Ctrl+Shift+S download the scene at once, Ctrl+O
    opens the browser's file chooser, F12 downloads a screenshot, Ctrl+= / Ctrl+- / Ctrl+0 scale
    the panel."""
    s.browser.call('Page.setInterceptFileChooserDialog', enabled=True)
    s.expect_ready('?width=1280&height=800&layout=single')
    watch_prevented(s)
    for modifiers, shown in ((('ctrl',), 'Ctrl+s'), (('ctrl', 'shift'), 'Ctrl+Shift+S')):
        began = len(s.browser.downloads_begun)
        press_chord(s.browser, shown[-1], 'KeyS', 83, *modifiers)
        got = downloads_since(s, began, shown)
        print('%s: downloaded %s' % (shown, got))
        check(got == ['scene.json'], '%s downloaded %s, not the scene as scene.json' % (shown, got))
        only_the_panel(s, shown)
    with open(s.browser.download('scene.json')) as f:
        check(json.load(f) == s.browser.stats()['scene'], 'the download is not the page\'s scene')
    s.browser.file_chooser = None
    press_chord(s.browser, 'o', 'KeyO', 79, 'ctrl')
    wait_for(s, 'opened the browser\'s file chooser on Ctrl+O', lambda: s.browser.file_chooser is not None)
    only_the_panel(s, 'Ctrl+O')
    scene_file = s.path('shortcut-gold.json')
    with open(scene_file, 'w') as f:
        json.dump(SCENE, f)
    s.browser.call('DOM.setFileInputFiles', files=[scene_file], backendNodeId=s.browser.file_chooser)
    wait_stats(s, 'opening the chosen file', lambda st: st['scene_file'] == 'shortcut-gold.json')
    began = len(s.browser.downloads_begun)
    press_named(s.browser, 'F12', 123)
    got = downloads_since(s, began, 'F12')
    check(all(n.startswith('eggshade-') and n.endswith('.png') for n in got), 'F12 downloaded %s' % got)
    # The UI scale: the Shading header grows with Ctrl+=, shrinks with Ctrl+- (twice: below its
    # size at 100 %), and Ctrl+0 brings that size back.
    start = s.browser.item('Shading')['height']
    for shown, key, code, key_code, compare in (('Ctrl+=', '=', 'Equal', 187, lambda h: h > start),
                                                ('Ctrl+-', '-', 'Minus', 189, lambda h: h == start),
                                                ('Ctrl+-', '-', 'Minus', 189, lambda h: h < start),
                                                ('Ctrl+0', '0', 'Digit0', 48, lambda h: h == start)):
        press_chord(s.browser, key, code, key_code, 'ctrl')
        wait_for(s, 'scaled the panel on ' + shown, lambda: compare(s.browser.item('Shading')['height']))
    prevented = s.browser.evaluate('window.prevented')
    print('defaultPrevented as a later listener saw it: %s' % prevented)
    for shown in ('Ctrl+s', 'Ctrl+Shift+S', 'Ctrl+o', 'F12', 'Ctrl+=', 'Ctrl+-', 'Ctrl+0'):
        check(prevented.get(shown) is True, '%s reached the browser: defaultPrevented %s' % (shown, prevented.get(shown)))
    # A key the viewer does not bind with Ctrl stays the browser's.
    press_chord(s.browser, 'j', 'KeyJ', 74, 'ctrl')
    check(s.browser.evaluate('window.prevented["Ctrl+j"]') is False, 'Ctrl+J, not the viewer\'s, was prevented')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_page_menus(s):
    """The page's File menu has what a page can do: Open... opens the browser's file chooser,
    Export animation... its dialog (web_export); no Open Recent, no Open a path..., no Quit. Esc
    closes the menu, and the unsaved-changes dialog as its Cancel (Esc) says; with nothing open it
    never stops the page."""
    s.browser.call('Page.setInterceptFileChooserDialog', enabled=True)
    s.expect_ready('?width=1280&height=800&layout=single')

    def menu_items():
        return [i['label'] for i in s.browser.items() if i['window'] != 'eggshade']

    s.browser.click_item('File')
    wait_for(s, 'opened the File menu', lambda: menu_items())
    items = menu_items()
    print('the page\'s File menu: %s' % items)
    for label in ('Open...', 'Save', 'Save As...', 'Screenshot', 'Export animation...'):
        check(label in items, 'the File menu has no %r: %s' % (label, items))
    for label in ('Open Recent', 'Open a path...', 'Quit'):
        check(label not in items, 'the page\'s File menu has %r: %s' % (label, items))
    press_named(s.browser, 'Escape', 27)
    wait_for(s, 'closed the File menu on Esc', lambda: not menu_items())
    # File > Open...: the browser's chooser, no window in the canvas.
    s.browser.click_item('File')
    wait_for(s, 'opened the File menu again', lambda: 'Open...' in menu_items())
    s.browser.file_chooser = None
    item = [i for i in s.browser.items() if i['label'] == 'Open...' and i['window'] != 'eggshade'][0]
    s.browser.click(item['x'] + 20, item['y'] + item['height'] / 2)
    wait_for(s, 'opened the browser\'s file chooser from File > Open...', lambda: s.browser.file_chooser is not None)
    only_the_panel(s, 'File > Open...')
    # Over an unsaved edit a chosen file asks first; Esc is the dialog's Cancel.
    s.browser.click_item('sRGB output')
    wait_stats(s, 'sRGB output', lambda st: st['unsaved'] and st['scene']['srgb'])
    scene_file = s.path('menus-gold.json')
    with open(scene_file, 'w') as f:
        json.dump(SCENE, f)
    s.browser.call('DOM.setFileInputFiles', files=[scene_file], backendNodeId=s.browser.file_chooser)
    wait_stats(s, 'the unsaved-changes dialog', lambda st: st['dialog'])
    press_named(s.browser, 'Escape', 27)
    stats = wait_stats(s, 'the dialog closed on Esc', lambda st: not st['dialog'])
    check(stats['scene']['srgb'] and stats['unsaved'] and stats['scene_file'] == '', 'Esc lost the changes: %s' % stats)
    # Esc with nothing open: the page goes on (a key still works).
    press_named(s.browser, 'Escape', 27)
    s.browser.next_frames(3)
    # (The title says the scene has unsaved edits, which it has: docs/browser.md "Links".)
    check(s.browser.evaluate('document.title') == 'eggshade *', 'Esc changed the page: %s' % s.browser.evaluate('document.title'))
    s.browser.press('g')
    wait_stats(s, 'key G after Esc', lambda st: st['scene']['shading'] == 'gouraud')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_page_language(s):
    """?lang=pl is the Polish interface; with no lang the page speaks the browser's language where
    it can (navigator.languages, which Emulation.setUserAgentOverride's acceptLanguage sets)."""
    def shading_header():
        return [i['label'] for i in s.browser.items() if i['label'] in ('Shading', 'Cieniowanie')]

    # The shell's loading line, as the page showed it before the program ran (it is gone once
    # the first frame is drawn).
    s.browser.call('Page.addScriptToEvaluateOnNewDocument', source="""
        document.addEventListener('DOMContentLoaded', () => {
          window.eggshadeLoadingText = document.getElementById('loading').textContent; });""")

    def loading_text():
        return s.browser.evaluate('window.eggshadeLoadingText')

    def link_box_words():
        """The link box's note and close button after copy link (the clipboard may refuse)."""
        s.browser.evaluate("document.getElementById('share').click()")
        wait_for(s, 'the link box', lambda: s.browser.evaluate(
            "document.getElementById('link').dataset.copied !== ''"))
        return s.browser.evaluate("[document.getElementById('link-note').textContent, "
                                  "document.getElementById('link-close').textContent]")

    s.expect_ready('?width=1280&height=800')
    check(shading_header() == ['Shading'], 'an English browser\'s page: %s' % shading_header())
    check(loading_text() == 'Loading eggshade…', 'an English browser\'s loading line: %r' % loading_text())
    note, close = link_box_words()
    check(note.startswith(('Link copied', 'Copy this link')) and close == 'close',
          'the English link box: %r, %r' % (note, close))
    s.expect_ready('?width=1280&height=800&lang=pl')
    check(shading_header() == ['Cieniowanie'], '?lang=pl is not Polish: %s' % shading_header())
    check(loading_text() == 'Wczytywanie eggshade…', '?lang=pl\'s loading line: %r' % loading_text())
    note, close = link_box_words()
    print('?lang=pl: the link box says %r, its button %r' % (note, close))
    check(note.startswith(('Odnośnik skopiowany', 'Skopiuj ten odnośnik')) and close == 'zamknij',
          'the link box under ?lang=pl is not Polish: %r, %r' % (note, close))
    agent = s.browser.call('Browser.getVersion')['userAgent']
    s.browser.call('Emulation.setUserAgentOverride', userAgent=agent, acceptLanguage='pl-PL,pl,en-US')
    s.expect_ready('?width=1280&height=800')
    languages = s.browser.evaluate('navigator.languages')
    print('navigator.languages: %s' % languages)
    check(languages[0] == 'pl-PL', 'the override did not reach navigator.languages: %s' % languages)
    check(shading_header() == ['Cieniowanie'], 'a Polish browser\'s page is not Polish: %s' % shading_header())
    check(loading_text() == 'Wczytywanie eggshade…', 'a Polish browser\'s loading line: %r' % loading_text())
    s.expect_ready('?width=1280&height=800&lang=en')
    check(shading_header() == ['Shading'], '?lang=en in a Polish browser is not English: %s' % shading_header())
    s.browser.call('Emulation.setUserAgentOverride', userAgent=agent, acceptLanguage='de-DE,de')
    s.expect_ready('?width=1280&height=800')
    check(shading_header() == ['Shading'], 'a German browser\'s page is not English: %s' % shading_header())


def case_context_loss(s):
    """A lost WebGL context (WEBGL_lose_context, as a GPU reset or a reclaimed tab) comes back:
    the page asks the browser to restore it, makes every GL object again and draws the same image,
    with the scene and view the user had (G: Gouraud, before the loss), the lesson and the undo
    history; it goes on working."""
    s.expect_ready('?panel=0&layout=single&width=640&height=400&subdivisions=12')
    s.browser.press('g')
    wait_stats(s, 'key G', lambda st: st['shading'] == 'gouraud')
    before = s.browser.screenshot(s.path('context-before.png'), 640, 400)
    s.browser.evaluate("window.loseContext = Module.ctx.getExtension('WEBGL_lose_context'); loseContext.loseContext()")
    wait_for(s, 'lost its context', lambda: s.browser.evaluate('Module.ctx.isContextLost()'))
    s.browser.next_frames(5)  # the page's frames go on, drawing nothing
    check(s.browser.evaluate('document.title') == 'eggshade', 'the lost context stopped the page: %s'
          % s.browser.evaluate('document.title'))
    s.browser.evaluate('loseContext.restoreContext()')
    wait_for(s, 'got its context back', lambda: not s.browser.evaluate('Module.ctx.isContextLost()'))
    wait_for(s, 'drew again after the restore',
             lambda: any('made again' in text for _, text in s.browser.console) and s.browser.stats()['drawn'] > 0)
    check(s.browser.evaluate('document.title') == 'eggshade', 'the restored page failed: %s'
          % s.browser.evaluate('document.title'))
    stats = s.browser.stats()
    check(stats['shading'] == 'gouraud' and stats['layout'] == 'single', 'the scene or view did not carry over: %s' % stats)
    after = s.browser.screenshot(s.path('context-after.png'), 640, 400)
    run = subprocess.run([s.args.image_check, 'identical', before, after], capture_output=True, text=True)
    check(run.returncode == 0, 'web_image_check: %s%s' % (run.stdout, run.stderr))
    same = json.loads(run.stdout)
    print('after the context came back, against before the loss: %s' % same)
    check(same['pixels'] == 0, 'the restored page draws another image: %s (%s, %s)' % (same, before, after))
    reference = s.render('context-render.png', '--width', '640', '--height', '400', '--subdivisions', '12',
                         '--shading', 'gouraud')
    s.expect_match(reference, after, 'after the restore', 'gouraud')  # the egg, not an empty canvas
    s.browser.press('p')
    wait_stats(s, 'key P after the restore', lambda st: st['shading'] == 'phong')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())
    # With the panel, in a lesson, with an edit: the panel is drawn again (Dear ImGui's renderer
    # made again) and answers a click; the lesson, its step, the unsaved edit and the undo history
    # carry over (Ctrl+Z after the restore takes back the edit made before the loss).
    s.expect_ready('?layout=single&width=1280&height=800&subdivisions=12&lesson=2')
    start = s.browser.stats()
    s.browser.press('g')
    wait_stats(s, 'key G in lesson 2', lambda st: st['shading'] == 'gouraud' and st['undo'])
    edited = s.browser.stats()
    s.browser.evaluate("window.loseContext = Module.ctx.getExtension('WEBGL_lose_context'); loseContext.loseContext()")
    wait_for(s, 'lost its context (with the panel)', lambda: s.browser.evaluate('Module.ctx.isContextLost()'))
    s.browser.evaluate('loseContext.restoreContext()')
    # (Making the viewer again builds the panel's font atlas and compiles every program anew:
    # seconds on SwiftShader under load.)
    made_again = sum('made again' in text for _, text in s.browser.console)
    try:
        wait_for(s, 'drew the panel again', lambda: not s.browser.evaluate('Module.ctx.isContextLost()') and
                 sum('made again' in text for _, text in s.browser.console) > made_again and s.browser.items(),
                 timeout=30)
    except Failure:
        print('the console: %s; lost: %s; title: %s; items: %d' % (
            s.browser.console[-8:], s.browser.evaluate('Module.ctx.isContextLost()'),
            s.browser.evaluate('document.title'), len(s.browser.items())))
        s.browser.screenshot(s.path('context-panel-failed.png'), 1280, 800)
        raise
    restored = s.browser.stats()
    for key in ('lesson', 'step', 'unsaved', 'undo', 'shading', 'scene'):
        check(restored[key] == edited[key], 'the restore lost the %s: %r before, %r after' % (key, edited[key], restored[key]))
    check(restored['lesson'] == 1, 'lesson 2 is not open: %s' % restored['lesson'])
    press_chord(s.browser, 'z', 'KeyZ', 90, 'ctrl')
    wait_stats(s, 'Ctrl+Z after the restore', lambda st: st['shading'] == start['shading'] and not st['undo'])
    s.browser.click_item('Gouraud')
    wait_stats(s, 'the Gouraud radio button after the restore', lambda st: st['shading'] == 'gouraud')
    check(not s.browser.problems(), 'console errors or warnings (with the panel): %s' % s.browser.problems())


def case_examples(s):
    # The page's Examples open a scene as the viewer's do: over unsaved changes the unsaved-changes
    # dialog asks first, the open is said in a toast, and "reset all" is one undo step by that name.
    s.expect_ready('?width=1280&height=800&layout=single')
    s.browser.click_item('sRGB output')
    wait_stats(s, 'sRGB output', lambda st: st['unsaved'] and st['scene']['srgb'])
    if not s.browser.item('Scene')['open']:
        s.browser.click_item('Scene')
    # The Examples combo reports no label to the item hooks: it is the row just above Open...,
    # which a notch of the wheel brings into view where the open section ends below the fold.
    for _ in range(10):
        opener = s.browser.item('Open...')
        if opener['visible'] and opener['y'] + opener['height'] < 790:
            break
        header = s.browser.item('Scene')
        s.browser.wheel(header['x'] + 20, max(header['y'], 40) + 5, 100)
    check(opener['visible'], 'Open... is not in view: %s' % opener)
    s.browser.click(opener['x'] + 20, opener['y'] - 4 - opener['height'] / 2)
    s.browser.next_frames(2)
    # The combo's rows (drawn as plain text: no labels), sorted by name as assets/scenes is.
    scenes = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'assets', 'scenes')
    names = sorted(n[:-len('.json')] for n in os.listdir(scenes) if n.endswith('.json'))
    rows = [i for i in s.browser.items() if i['window'].startswith('##Combo')]
    check(len(rows) == len(names), 'the examples list shows %d rows for %s (windows: %s)'
          % (len(rows), names, [i for i in s.browser.items() if i['window'].startswith('##Combo')]))
    row = rows[names.index('gold')]
    s.browser.click(row['x'] + 10, row['y'] + row['height'] / 2)
    stats = wait_stats(s, 'the unsaved-changes dialog', lambda st: st['dialog'])
    check(stats['scene']['srgb'] and stats['scene_file'] == '', 'the example opened before the dialog: %s' % stats)
    s.browser.click_item('Open without saving (D)', window='Unsaved changes###unsaved')
    stats = wait_stats(s, 'opening gold.json, said in a toast',
                       lambda st: os.path.basename(st['scene_file']) == 'gold.json' and 'opened gold.json' in st['toasts'])
    check(not stats['unsaved'] and not stats['scene']['srgb'], 'not the example\'s scene: %s' % stats)
    s.browser.click_item('reset all to defaults')
    stats = wait_stats(s, 'reset all', lambda st: st['scene_file'] and st['undo'] == 'reset all')
    check(stats['scene']['material']['shininess'] == 20, 'not the default scene after reset all: %s' % stats)
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_link(s):
    # "copy link": the link carries the scene and the view; opening it shows the same egg.
    origin = s.base.rstrip('/')
    s.browser.call('Browser.grantPermissions', origin=origin,
                   permissions=['clipboardReadWrite', 'clipboardSanitizedWrite'])
    s.expect_ready('?layout=single&width=1280&height=800&subdivisions=14')
    for key in ('g', 'c'):
        s.browser.press(key)
    stats = wait_stats(s, 'keys G and C', lambda st: st['layout'] == 'side')
    if not s.browser.item('Scene')['open']:
        s.browser.click_item('Scene')
    s.browser.click_item('copy link')
    deadline = time.time() + 10
    while s.browser.evaluate('document.getElementById("link").dataset.copied') == '':
        check(time.time() < deadline, 'the link box did not show')
        time.sleep(0.1)
    link = s.browser.evaluate('document.getElementById("link-text").value')
    copied = s.browser.evaluate('document.getElementById("link").dataset.copied') == '1'
    clipboard = s.browser.evaluate('navigator.clipboard.readText()', await_promise=True) if copied else None
    print('copy link (%s): %s' % ('on the clipboard' if copied else 'the clipboard refused', link[:120] + '...'))
    check(clipboard is None or clipboard == link, 'the clipboard has %r, the box %r' % (clipboard, link))
    # Side by side is the page's default: the link leaves it out, and opens side by side.
    check(link.startswith(s.base) and '#scenez=' in link and 'layout=' not in link, 'not a link to the page: %s' % link)
    page, fragment = link.split('#', 1)
    text = link_scene(fragment)
    print('the link\'s scene (what differs from the defaults): %s' % text)
    scene_file = s.path('link.json')
    with open(scene_file, 'w') as f:
        f.write(text)
    # The link reproduces the scene: opened (panel off, a fixed size), the egg is render's.
    query = page[len(s.base):]
    s.expect_ready(query + ('&' if '?' in query else '?') + 'panel=0&width=640&height=400#' + fragment)
    opened = s.browser.stats()
    check(opened['layout'] == 'side' and opened['scene'] == stats['scene'], 'the link opened %s' % opened)
    s.expect_match(s.render('link-render.png', '--scene', scene_file, '--width', '640', '--height', '400',
                            '--layout', 'side'),
                   s.browser.screenshot(s.path('link-page.png'), 640, 400), 'the link', 'gouraud')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_address(s):
    """Links that survive the real world (docs/browser.md "Links"): what the page does not know is
    ignored with one warning; "copy link" in a lesson makes a short #scenez= link that reopens the
    lesson with the same scene, view and image; the address follows the state, so that opening it
    again (a reload) keeps it; unsaved edits show in the title and leaving asks first."""
    def wait_for(what, done, timeout=10):
        deadline = time.time() + timeout
        while not done():
            check(time.time() < deadline, 'the page never %s (stats %s)' % (what, s.browser.stats()))
            time.sleep(0.05)

    # A course link through a mail or a social site, to an anchor: the defaults, one warning.
    title = s.browser.open(s.base + '?utm_source=x&fbclid=y#top')
    check(title == 'eggshade', 'the page failed: %s' % title)
    warnings = s.browser.problems()
    print('the console: %s' % warnings)
    check(len(warnings) == 1 and warnings[0][1].startswith('eggshade: ignored ?utm_source, ?fbclid, #top'),
          'not one warning naming what was ignored: %s' % warnings)
    defaults = json.loads(subprocess.run([s.args.eggshade, 'scene'], capture_output=True, text=True, check=True).stdout)
    check(s.browser.stats()['scene'] == defaults, 'the page did not open the defaults: %s' % s.browser.stats()['scene'])

    # Lesson 4, the camera turned by a drag over the eggs.
    origin = s.base.rstrip('/')
    s.browser.call('Browser.grantPermissions', origin=origin,
                   permissions=['clipboardReadWrite', 'clipboardSanitizedWrite'])
    s.expect_ready('?lesson=4&width=1280&height=800')
    before = s.browser.stats()
    check(before['lesson'] == 3, 'the page did not open lesson 4: %s' % before['lesson'])
    s.browser.mouse('mouseMoved', 800, 400)
    s.browser.mouse('mousePressed', 800, 400, 'left', 1)
    s.browser.next_frames(2)
    for x in range(810, 880, 10):
        s.browser.mouse('mouseMoved', x, 400 + (x - 800) // 4, 'left', 1)
        s.browser.next_frames(1)
    s.browser.mouse('mouseReleased', 880, 420, 'left', 0)
    stats = wait_stats(s, 'a drag over the eggs', lambda st: st['scene']['camera'] != before['scene']['camera'])
    # The address follows, half a second after the last change, keeping the page's own parameters.
    wait_for('showed the state in its address', lambda: '#scenez=' in s.browser.evaluate('location.href'))
    followed = s.browser.evaluate('location.href')
    print('the address: %s' % followed)
    check('?width=1280&height=800&lesson=4' in followed, 'the address lost the page\'s parameters: %s' % followed)
    # "copy link" by the button over the canvas's corner (reachable whatever the panel shows): short,
    # the lesson and the scene; no size (the link fits the receiver's window).
    share = s.browser.evaluate('(() => { const b = document.getElementById("share"); const r = '
                               'b.getBoundingClientRect(); return [b.hidden, b.textContent, r.x + r.width / 2, '
                               'r.y + r.height / 2]; })()')
    check(not share[0] and share[1] == 'copy link', 'no "copy link" button over the canvas: %s' % share)
    s.browser.click(share[2], share[3])
    wait_for('showed the link', lambda: s.browser.evaluate('document.getElementById("link").dataset.copied') != '')
    link = s.browser.evaluate('document.getElementById("link-text").value')
    print('copy link in lesson 4, %d characters: %s' % (len(link), link))
    check(len(link) <= 300, 'the link is %d characters long (at most 300)' % len(link))
    check(link.startswith(s.base + '?lesson=4#scenez='), 'not a link to lesson 4 with its scene: %s' % link)
    page, fragment = link.split('#', 1)
    # The scene's changes from lesson 4's own: the camera, and no more.
    changes = json.loads(link_scene(fragment))
    print('the link\'s scene, its changes from the lesson\'s: %s' % changes)
    check(list(changes) == ['camera'], 'the link carries more than the camera\'s change: %s' % changes)
    scene_file = s.path('address-scene.json')
    with open(scene_file, 'w') as f:
        json.dump(stats['scene'], f)
    # Opened: lesson 4, the same scene and view; the image is render's of that scene and view.
    s.expect_ready(page[len(s.base):] + '&panel=0&width=640&height=400#' + fragment)
    opened = s.browser.stats()
    for key in ('lesson', 'scene', 'layout', 'left', 'right'):
        check(opened[key] == stats[key], 'the link opened %s %s, not %s' % (key, opened[key], stats[key]))
    s.expect_match(s.render('address-render.png', '--scene', scene_file, '--width', '640', '--height', '400',
                            '--layout', stats['layout'], '--left', stats['left'], '--right', stats['right']),
                   s.browser.screenshot(s.path('address-page.png'), 640, 400), 'the lesson\'s link', 'gouraud')
    # The followed address opened again (what a reload does): the same lesson and scene.
    s.expect_ready(followed[len(s.base):])
    again = s.browser.stats()
    check((again['lesson'], again['scene']) == (stats['lesson'], stats['scene']),
          'the followed address opened lesson %s with %s' % (again['lesson'], again['scene']))

    # Unsaved edits: the title says so, and leaving the page asks first (beforeunload).
    s.expect_ready('?layout=single&width=1280&height=800')
    s.browser.click_item('sRGB output')  # the scene's (a shading key is the view's: not unsaved)
    wait_for('said it has unsaved edits', lambda: s.browser.evaluate('document.title') == 'eggshade *')
    prevented = s.browser.evaluate('(() => { const e = new Event("beforeunload", {cancelable: true}); '
                                   'window.dispatchEvent(e); return e.defaultPrevented; })()')
    check(prevented, 'leaving the page with unsaved edits does not ask')
    s.expect_ready('?panel=0&width=640&height=400')
    print('dialogs the pages opened: %s' % s.browser.dialogs)
    check(s.browser.dialogs == ['beforeunload'], 'leaving with unsaved edits did not ask: %s' % s.browser.dialogs)
    check(s.browser.evaluate('document.title') == 'eggshade', 'a fresh page says it has unsaved edits')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def touch_tap(s, x, y):
    """One finger down and up at (x, y) CSS pixels (Input.dispatchTouchEvent)."""
    for kind, points in (('touchStart', [{'x': x, 'y': y}]), ('touchEnd', [])):
        s.browser.call('Input.dispatchTouchEvent', type=kind, touchPoints=points)


def touch_drag(s, fingers, steps, settle=0):
    """Fingers down at their starts, each moved by its step (dx, dy) `steps` times a display frame
    apart, then lifted: `fingers` is [((x, y), (dx, dy)), ...] in CSS pixels. `settle`: frames
    between the touch and the first move (the page presses a frame after the touch)."""
    def points(k):
        at = [{'x': x + k * dx, 'y': y + k * dy} for (x, y), (dx, dy) in fingers]
        if len(at) > 1:
            for n, point in enumerate(at):
                point['id'] = n + 1
        return at

    s.browser.call('Input.dispatchTouchEvent', type='touchStart', touchPoints=points(0))
    if settle:
        s.browser.next_frames(settle)
    for k in range(1, steps + 1):
        s.browser.call('Input.dispatchTouchEvent', type='touchMove', touchPoints=points(k))
        s.browser.next_frames(1)
    s.browser.call('Input.dispatchTouchEvent', type='touchEnd', touchPoints=[])


def panel_button_box(s):
    """The canvas's Panel button: x, y, width, height in CSS pixels."""
    return s.browser.evaluate('(() => { const r = document.getElementById("panel-button")'
                              '.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })()')


def case_phone(s):
    """A phone, 390x844 CSS pixels at a device pixel ratio of 3
    (docs/browser.md "Phones and touch"): the canvas is sharp (one canvas pixel per device pixel), the panel, decided in CSS
    pixels, is folded to its bar, so the eggs show; the button over the canvas opens it as a sheet
    over the bottom half (the eggs above it, the buttons too) and folds it again, as a tap on the
    sheet's title bar does; a tap on a radio button selects it at the first tap; one finger orbits
    or, on a light's marker, moves that light; two fingers pinch to zoom or slide to move the
    selected light."""
    s.browser.call('Emulation.setDeviceMetricsOverride', width=390, height=844, deviceScaleFactor=3, mobile=True)
    s.browser.call('Emulation.setTouchEmulationEnabled', enabled=True, maxTouchPoints=5)
    # The layout log (docs/development.md "Tests") in the page's file system: where the markers are.
    s.browser.call('Page.addScriptToEvaluateOnNewDocument',
                   source='window.eggshadeTestEnvironment = {EGGSHADE_LAYOUT_LOG: "/tmp/layout.json"};')
    try:
        s.expect_ready('?lang=en')
        stats = s.browser.stats()
        check((stats['width'], stats['height']) == (1170, 2532), 'the canvas is not in device pixels: %s' % stats)
        check(stats['panel_mode'] == 'bar', 'the panel covers the phone\'s screen: %s' % stats['panel_mode'])
        shot = s.browser.screenshot(s.path('phone.png'), 390, 844)  # in device pixels: 1170x2532
        # The eggs, stacked: each egg's middle band, right of the panel's bar, is mostly egg.
        for label, y in (('the upper egg', 500), ('the lower egg', 1800)):
            box = [460, y, 370, 200]
            background = colour_pixels(s, shot, (20, 20, 26), box)
            print('phone, %s: %d of %d pixels are the background' % (label, background, box[2] * box[3]))
            check(background < 0.2 * box[2] * box[3], '%s does not show on the phone (%d background pixels)'
                  % (label, background))
        # The button opens the panel as a sheet over the bottom half and folds it again.
        for expected in ('sheet', 'bar', 'sheet'):
            x, y, w, h = panel_button_box(s)
            touch_tap(s, x + w / 2, y + h / 2)
            wait_stats(s, 'the panel button (%s)' % expected, lambda st: st['panel_mode'] == expected)
        s.browser.next_frames(3)
        sheet = s.browser.screenshot(s.path('phone-sheet.png'), 390, 844)
        # The sheet: every widget of the panel in the bottom half; the eggs above it, both still
        # there (each egg's middle band mostly egg); the buttons above the sheet, not over it.
        shown = [i for i in s.browser.items() if i['visible'] and i['height'] > 0]
        check(shown and min(i['y'] for i in shown) >= 844 / 2 - 1,
              'the sheet reaches above the bottom half: %s' % (min(((i['y'], i['label']) for i in shown), default=None),))
        above = [0, 100, 1170, 1100]  # device pixels: the canvas's top half, below the labels
        lit = above[2] * above[3] - colour_pixels(s, sheet, (20, 20, 26), above)
        print('phone, the sheet open: %d egg pixels above it' % lit)
        check(lit > 0.15 * 1170 * 1100, 'the eggs do not show above the sheet (%d pixels)' % lit)
        x, y, w, h = panel_button_box(s)
        check(y + h <= 844 / 2, 'the canvas buttons cover the sheet: %s' % [x, y, w, h])
        # A shorter window (the browser's bar shown) moves the sheet's top: the buttons follow.
        s.browser.call('Emulation.setDeviceMetricsOverride', width=390, height=700, deviceScaleFactor=3, mobile=True)
        wait_stats(s, 'the sheet in a 390x700 window', lambda st: st['height'] == 2100 and st['panel_mode'] == 'sheet')
        x, y, w, h = panel_button_box(s)
        check(700 / 2 - 80 <= y + h <= 700 / 2, 'at 390x700 the canvas buttons are not just above the sheet: %s'
              % [x, y, w, h])
        s.browser.call('Emulation.setDeviceMetricsOverride', width=390, height=844, deviceScaleFactor=3, mobile=True)
        wait_stats(s, 'the sheet back at 390x844', lambda st: st['height'] == 2532)
        x, y, w, h = panel_button_box(s)
        check(y + h <= 844 / 2 and y + h >= 844 / 2 - 80, 'back at 390x844 the buttons are not above the sheet: %s'
              % [x, y, w, h])
        # A finger dragged up over the sheet's text scrolls it (the Comparison section's radio
        # buttons are further down); then a tap on a radio button selects it, at the first tap.
        def radio_shown():
            return [i for i in s.browser.items() if i['label'] == 'single view' and i['visible']
                    and 844 / 2 + 60 < i['y'] < 800]

        def on_no_widget():
            """A point of the sheet's lower part that no widget covers (text, or space between)."""
            items = [i for i in s.browser.items() if i['visible']]
            for y in range(790, 600, -6):
                for x in range(40, 360, 20):
                    if not any(i['x'] - 4 <= x <= i['x'] + i['width'] + 4 and i['y'] - 4 <= y <= i['y'] + i['height'] + 4
                               for i in items):
                        return x, y
            raise Failure('no point of the sheet is free of widgets')

        for _ in range(8):
            if radio_shown():
                break
            x, y = on_no_widget()
            touch_drag(s, [((x, y), (0, -25))], 8, settle=2)
            s.browser.next_frames(5)
        s.browser.screenshot(s.path('phone-sheet-scrolled.png'), 390, 844)
        radio = radio_shown()
        check(radio, 'no "single view" radio button in the sheet after scrolling it with a finger')
        check(s.browser.stats()['scene']['camera'] == stats['scene']['camera'], 'scrolling the sheet orbited the camera')
        item = radio[0]
        touch_tap(s, item['x'] + 8, item['y'] + item['height'] / 2)
        wait_stats(s, 'the tap on "single view"', lambda st: st['layout'] == 'single')
        # A tap on the sheet's title bar folds it.
        touch_tap(s, 100, 844 / 2 + 6)
        wait_stats(s, 'a tap on the sheet\'s title bar', lambda st: st['panel_mode'] == 'bar')
        # The panel folded: one finger dragged across the egg orbits the camera.
        camera = s.browser.stats()['scene']['camera']
        touch_drag(s, [((150, 420), (10, 0))], 8)
        orbited = wait_stats(s, 'a one-finger drag', lambda st: st['scene']['camera']['azimuth'] != camera['azimuth'])
        print('a one-finger drag: azimuth %s -> %s' % (camera['azimuth'], orbited['scene']['camera']['azimuth']))
        # Two fingers spread apart: nearer (the wheel's zoom).
        distance = orbited['scene']['camera']['distance']
        touch_drag(s, [((195, 380), (0, -12)), ((195, 460), (0, 12))], 6)
        pinched = wait_stats(s, 'a pinch', lambda st: st['scene']['camera']['distance'] < distance)
        print('a pinch apart: distance %s -> %s' % (distance, pinched['scene']['camera']['distance']))
        # The fingers 80 -> 224 CSS pixels apart (2.8x): the camera about 2.8x nearer, by whole notches.
        ratio = distance / pinched['scene']['camera']['distance']
        check(2.0 <= ratio <= 3.6, 'a pinch to 2.8x brought the camera %.2fx nearer' % ratio)
        check(pinched['scene']['camera']['azimuth'] == orbited['scene']['camera']['azimuth'],
              'the pinch also orbited the camera')
        lights = [light.get('azimuth') for light in pinched['scene']['lights']]
        check(lights == [light.get('azimuth') for light in orbited['scene']['lights']], 'the pinch moved a light')
        # Two fingers sliding together, side by side: the selected light (the first) moves over its
        # sphere, as a right drag moves it; the camera stays.
        touch_drag(s, [((150, 300), (8, 0)), ((230, 300), (8, 0))], 8)
        slid = wait_stats(s, 'two fingers sliding', lambda st: st['scene']['lights'][0] != pinched['scene']['lights'][0])
        print('two fingers sliding: light 1 %s -> %s' % (pinched['scene']['lights'][0], slid['scene']['lights'][0]))
        check(slid['scene']['camera'] == pinched['scene']['camera'], 'two fingers sliding moved the camera: %s -> %s'
              % (pinched['scene']['camera'], slid['scene']['camera']))
        check(slid['scene']['lights'][1] == pinched['scene']['lights'][1], 'two fingers sliding moved the second light')
        # Two fingers pinched together: farther (the phone's narrow view then shows the lights).
        touch_drag(s, [((195, 200), (0, 11)), ((195, 440), (0, -11))], 10)
        far = wait_stats(s, 'a pinch together', lambda st: st['scene']['camera']['distance'] > 4 * slid['scene']['camera']['distance'])
        print('a pinch together: distance %s -> %s' % (slid['scene']['camera']['distance'], far['scene']['camera']['distance']))
        check(far['scene']['lights'] == slid['scene']['lights'], 'the pinch together moved a light')
        slid = far
        # One finger on a light's marker (the page's layout log says where it is drawn, in canvas
        # pixels): that light follows the finger, the camera stays.
        s.browser.next_frames(3)
        layout = json.loads(s.browser.evaluate("Module.ccall('eggshade_layout', 'string', [], [])"))
        markers = [m for m in layout['markers'] if m['light'] == 1]
        check(markers, 'the blue light\'s marker is not on the canvas: %s' % layout['markers'])
        mx, my = markers[0]['x'] / 3, markers[0]['y'] / 3
        touch_drag(s, [((mx, my), (-6, 4))], 6, settle=2)
        dragged = wait_stats(s, 'a finger on the blue marker', lambda st: st['scene']['lights'][1] != slid['scene']['lights'][1])
        print('a finger on the blue marker: light 2 %s -> %s' % (slid['scene']['lights'][1], dragged['scene']['lights'][1]))
        check(dragged['scene']['camera'] == slid['scene']['camera'], 'the marker drag orbited the camera')
        check(dragged['scene']['lights'][0] == slid['scene']['lights'][0], 'the marker drag moved the red light')
        check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())
    finally:
        s.browser.call('Emulation.clearDeviceMetricsOverride')
        s.browser.call('Emulation.setTouchEmulationEnabled', enabled=False)


def case_turned(s):
    """A phone on its side and a tablet either way up (docs/browser.md "Phones and touch"): the
    phone at 844x390 (3x) folds the panel to its bar and the Panel button opens it at the left,
    the eggs beside it, not under it; a tablet at 1024x768 and 768x1024 (2x) has room for the
    whole panel beside the eggs at once. The canvas is sharp each time."""
    s.browser.call('Emulation.setTouchEmulationEnabled', enabled=True, maxTouchPoints=5)
    try:
        for width, height, scale, opens in ((844, 390, 3, True), (1024, 768, 2, False), (768, 1024, 2, False)):
            name = '%dx%d' % (width, height)
            s.browser.call('Emulation.setDeviceMetricsOverride', width=width, height=height,
                           deviceScaleFactor=scale, mobile=True)
            s.expect_ready('?lang=en')
            stats = s.browser.stats()
            check((stats['width'], stats['height']) == (width * scale, height * scale),
                  '%s: the canvas is not in device pixels: %s' % (name, stats))
            check(stats['panel_mode'] == ('bar' if opens else 'whole'), '%s: the panel is %s' % (name, stats['panel_mode']))
            if opens:
                x, y, w, h = panel_button_box(s)
                touch_tap(s, x + w / 2, y + h / 2)
                wait_stats(s, '%s: the panel button' % name, lambda st: st['panel_mode'] == 'whole')
                s.browser.next_frames(3)
            shot = s.browser.screenshot(s.path('turned-%s.png' % name), width, height)
            # The panel's right edge (its widgets, in CSS pixels), and the eggs right of it.
            panel_right = max(i['x'] + i['width'] for i in s.browser.items() if i['visible'])
            check(panel_right < width * 0.6, '%s: the panel reaches x %d of %d' % (name, panel_right, width))
            area = [int((panel_right + 8) * scale), int(height * 0.25 * scale),
                    int((width - panel_right - 16) * scale), int(height * 0.5 * scale)]
            lit = area[2] * area[3] - colour_pixels(s, shot, (20, 20, 26), area)
            print('%s: the panel ends at x %d CSS px; %d of %d pixels beside it are egg' % (name, panel_right, lit, area[2] * area[3]))
            check(lit > 0.12 * area[2] * area[3], '%s: the eggs do not show beside the panel (%d pixels)' % (name, lit))
        check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())
    finally:
        s.browser.call('Emulation.clearDeviceMetricsOverride')
        s.browser.call('Emulation.setTouchEmulationEnabled', enabled=False)


SCENE = {"specular": "phong", "egg": {"subdivisions": 16},
         "material": {"ambient": [0.33, 0.22, 0.03], "diffuse": [0.78, 0.57, 0.11], "specular": [0.99, 0.94, 0.81],
                      "emission": [0.05, 0.02, 0], "shininess": 27.9},
         "lights": [{"enabled": False}, {"diffuse": [1, 1, 1], "azimuth": 120, "elevation": -20, "distance": 14},
                    {"diffuse": [0, 0.6, 0.2], "azimuth": -60}],
         "camera": {"azimuth": 30, "elevation": -10, "distance": 18, "fov": 40}, "background": [0.2, 0.2, 0.25]}


def link_scene(fragment):
    """The scene JSON of a `scenez=…` fragment: base64url, raw DEFLATE (RFC 1951)."""
    check(fragment.startswith('scenez='), 'not a #scenez= fragment: %s' % fragment[:40])
    data = fragment[len('scenez='):]
    return zlib.decompress(base64.urlsafe_b64decode(data + '=' * (-len(data) % 4)), -15).decode()


def scene_hash(scene_text):
    return '#scene=' + base64.urlsafe_b64encode(scene_text.encode()).decode().rstrip('=')


def case_scene_hash(s):
    scene_file = s.path('scene.json')
    with open(scene_file, 'w') as f:
        json.dump(SCENE, f)
    s.expect_ready('?panel=0&layout=single&width=480&height=300' + scene_hash(json.dumps(SCENE)))
    actual = s.browser.screenshot(s.path('scene-page.png'), 480, 300)
    s.expect_match(s.render('scene-render.png', '--scene', scene_file, '--width', '480', '--height', '300'),
                   actual, '#scene')
    # The query's options override the scene, as the command line's override the file.
    s.expect_ready('?panel=0&layout=single&width=480&height=300&shading=flat' + scene_hash(json.dumps(SCENE)))
    actual = s.browser.screenshot(s.path('scene-flat-page.png'), 480, 300)
    s.expect_match(s.render('scene-flat-render.png', '--scene', scene_file, '--width', '480', '--height', '300',
                            '--shading', 'flat'), actual, '#scene + ?shading=flat', 'flat')
    # A new #scene= on the open page (typed into the address bar: a fragment change does not reload
    # a page by itself); the query's ?shading=flat stays.
    other = dict(SCENE, camera={"azimuth": -100, "elevation": 40, "distance": 20})
    with open(scene_file, 'w') as f:
        json.dump(other, f)
    check(s.browser.set_hash(scene_hash(json.dumps(other))) == 'eggshade', 'the page failed with the new #scene')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())
    actual = s.browser.screenshot(s.path('scene-changed-page.png'), 480, 300)
    s.expect_match(s.render('scene-changed-render.png', '--scene', scene_file, '--width', '480', '--height', '300',
                            '--shading', 'flat'), actual, 'a new #scene on the open page', 'flat')


def case_bad_values(s):
    # The command line's messages, worded for a page (docs/browser.md "The page's address").
    for query, expected in [('?subdivisions=13', '?subdivisions: must be an even integer 4-2048 (got 13)'),
                            ('?width=0&height=400', '?width: must be an integer 1-16384 (got 0)'),
                            ('?shading=toon', '?shading: toon is not one of gouraud, phong, flat, analytic'),
                            ('?terms=glow', '?terms: glow is not one of all, ambient, diffuse, specular'),
                            ('?subdivisions=12%20', '?subdivisions: must be an even integer 4-2048 (got "12 ")'),
                            ('?shading=', '?shading: no value (one of gouraud, phong, flat, analytic)')]:
        s.expect_error(query, 'eggshade: error: ' + expected)
    # Under the error, a link opens the page with the defaults.
    defaults = s.browser.evaluate('(() => { const a = document.getElementById("defaults"); '
                                  'return a ? [a.textContent, a.href] : null; })()')
    check(defaults == ['open with the defaults', s.base], 'no link to the defaults under the error: %s' % defaults)
    s.browser.evaluate('document.getElementById("defaults").click()')
    s.browser.wait_title('the defaults', lambda title: title == 'eggshade', 'location.search == "" && ')
    check(s.browser.stats()['scene']['shading'] == 'phong', 'the defaults link did not open the defaults')
    # A scene with a bad value, and one that is not JSON: the scene parser's line, "#scene" for the file.
    for name, text in [('bad-value.json', json.dumps({"lights": [{}, {"attenuation": {"linear": -1}}]})),
                       ('bad-syntax.json', '{"camera": {"fov": 45,}}'),
                       ('bad-range.json', json.dumps({"camera": {"elevation": 95}, "egg": {"subdivisions": 20}}))]:
        scene_file = s.path(name)
        with open(scene_file, 'w') as f:
            f.write(text)
        expected = s.command_line_error('render', '--scene', scene_file, '--output', s.path('never.png'))
        check(scene_file in expected, 'the command line does not name the file: %s' % expected)
        s.expect_error('?width=64&height=64' + scene_hash(text), expected.replace(scene_file, '#scene'))
        check(not os.path.exists(s.path('never.png')), 'a failed render left its output')
    # Beyond what the GL can do: the renderer's own check, as `eggshade render` reports it on llvmpipe
    # (both have GL_MAX_SAMPLES 4).
    expected = s.command_line_error('render', '--samples', '8', '--width', '64', '--height', '64',
                                    '--output', s.path('never.png'))
    check(expected.startswith('eggshade: error: --samples 8 '), expected)
    s.expect_error('?width=64&height=64&samples=8', expected.replace('--samples 8 ', '?samples=8 '))


def case_glsl330(s):
    # The same page, its shaders left as desktop GLSL: it must fail, with the compiler's message.
    title = s.browser.open(s.base + 'test-pages/glsl330.html?width=64&height=64')
    print('glsl330 page: %s' % title)
    check(title.startswith('eggshade: error: ') and '.vert: GLSL compile error' in title, 'not a compile error: %s' % title)
    log = '\n'.join(text for _, text in s.browser.console)
    check('version' in log.lower(), 'the compiler log does not mention the version: %s' % log)
    print('compiler log:', [line for line in log.split('\n') if 'version' in line.lower()][0])


def case_shaders(s):
    s.expect_ready('?width=64&height=64')
    report = json.loads(s.browser.evaluate('Module.ccall("eggshade_check_shaders", "string", [], [])'))
    shaders = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'shaders')
    files = [f for f in os.listdir(shaders) if f.endswith(('.vert', '.frag'))]
    print('shader stages compiled as GLSL ES 3.00: %d (shaders/ has %d), failed: %s'
          % (report['stages'], len(files), report['failed']))
    check(report['stages'] == len(files) > 0, 'the page checked %d stages, shaders/ has %d' % (report['stages'], len(files)))
    check(not report['failed'], 'shaders that WebGL 2 refuses: %s' % report['failed'])


def case_analytic_side(s):
    # The analytic shading (the egg's exact normal per fragment, from its position) as a side,
    # beside the reference, at N = 8 where it differs most from Phong: `render`'s image.
    query = 'panel=0&width=640&height=400&subdivisions=8&left=analytic&right=reference'
    s.expect_ready('?' + query)
    shot = s.browser.screenshot(s.path('analytic-side-page.png'), 640, 400)
    reference = s.render('analytic-side-render.png', '--width', '640', '--height', '400', '--subdivisions', '8',
                         '--layout', 'side', '--left', 'analytic', '--right', 'reference')
    s.expect_match(reference, shot, 'analytic | reference at N = 8', 'analytic')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def apng_frames(path):
    """(frame count from acTL, [(delay numerator, denominator) of each fcTL], width, height)."""
    with open(path, 'rb') as f:
        data = f.read()
    check(data[:8] == b'\x89PNG\r\n\x1a\n', '%s is not a PNG' % path)
    at, frames, delays, size = 8, None, [], None
    while at < len(data):
        length = int.from_bytes(data[at:at + 4], 'big')
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        check(zlib.crc32(data[at + 4:at + 8 + length]) == int.from_bytes(data[at + 8 + length:at + 12 + length], 'big'),
              '%s: the %s chunk\'s CRC is wrong' % (path, kind))
        if kind == b'IHDR':
            size = (int.from_bytes(body[0:4], 'big'), int.from_bytes(body[4:8], 'big'))
        elif kind == b'acTL':
            frames = int.from_bytes(body[0:4], 'big')
        elif kind == b'fcTL':
            delays.append((int.from_bytes(body[20:22], 'big'), int.from_bytes(body[22:24], 'big')))
        at += 12 + length
    return frames, delays, size


def case_export(s):
    """File > Export animation... in the page (docs/browser.md): the same dialog, the file a
    download, an animated PNG whose frame 0 is `render`'s image of the same camera (within the
    page's renderer's tolerance); a .gif name is refused in one line, naming what the page writes."""
    s.browser.call('Page.addScriptToEvaluateOnNewDocument',
                   source='window.eggshadeTestEnvironment = {EGGSHADE_LAYOUT_LOG: "/tmp/layout.json"};')
    s.expect_ready('?width=1280&height=800&layout=side&subdivisions=12')
    ratio = s.browser.evaluate('devicePixelRatio')

    def widgets():
        s.browser.next_frames(2)
        return json.loads(s.browser.evaluate("Module.ccall('eggshade_layout', 'string', [], [])"))['widgets']
    s.browser.click_item('File')
    wait_for(s, 'opened the File menu', lambda: [i for i in s.browser.items() if i['label'] == 'Export animation...'])
    item = [i for i in s.browser.items() if i['label'] == 'Export animation...'][0]
    s.browser.click(item['x'] + 20, item['y'] + item['height'] / 2)
    wait_for(s, 'opened the export dialog', lambda: 'export.name' in widgets())

    def type_into(name, text):
        """Selects the field's text and types `text` over it (each character a real key press)."""
        x, y, w, h = widgets()[name]
        s.browser.click((x + min(w / 2, 30)) / ratio, (y + h / 2) / ratio)
        press_chord(s.browser, 'a', 'KeyA', 65, 'ctrl')
        s.browser.next_frames(2)  # Ctrl up before the first character: else it is a chord too
        for ch in text:
            code, vk = ('Period', 190) if ch == '.' else ('Digit' + ch, ord(ch)) if ch.isdigit() else \
                ('Key' + ch.upper(), ord(ch.upper()))
            common = {'key': ch, 'code': code, 'windowsVirtualKeyCode': vk, 'nativeVirtualKeyCode': vk}
            s.browser.call('Input.dispatchKeyEvent', type='keyDown', text=ch, unmodifiedText=ch, **common)
            s.browser.call('Input.dispatchKeyEvent', type='keyUp', **common)
            s.browser.next_frames(1)
        press_named(s.browser, 'Tab', 9)
        s.browser.next_frames(2)

    def press_export():
        x, y, w, h = widgets()['export.start']
        s.browser.click((x + w / 2) / ratio, (y + h / 2) / ratio)
    type_into('export.frames', '16')
    type_into('export.width', '320')
    type_into('export.height', '200')
    # A GIF name first: refused in one line, nothing downloaded.
    type_into('export.name', 'turn.gif')
    count = len(s.browser.downloads_begun)
    press_export()
    wait_for(s, 'refused a .gif name', lambda: 'export.error' in widgets())
    check(len(s.browser.downloads_begun) == count, 'a .gif name began a download')
    type_into('export.name', 'turn.png')
    s.browser.screenshot(s.path('export-dialog.png'), 1280, 800)
    press_export()
    try:
        names = downloads_since(s, count, 'Export', timeout=60)
    finally:
        s.browser.screenshot(s.path('export-after.png'), 1280, 800)
    check(names == ['turn.png'], 'the downloads: %s' % names)
    path = s.browser.download('turn.png', timeout=60)
    frames, delays, size = apng_frames(path)
    print('the page\'s APNG: %s frames, %s, delays %s' % (frames, size, delays[:2]))
    check(frames == 16 and len(delays) == 16, '%s frames (%d fcTL), want 16' % (frames, len(delays)))
    check(size == (320, 200), 'the APNG is %s, want 320x200' % (size,))
    check(all(d == delays[0] for d in delays) and delays[0][0] * 25 == delays[0][1], 'delays %s, want 1/25 s' % delays[:3])
    reference = s.render('export-render.png', '--width', '320', '--height', '200', '--subdivisions', '12',
                         '--layout', 'side')
    s.expect_match(reference, path, 'the page\'s APNG frame 0 against render', 'gouraud')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


# A wrapped diffuse term with a slider (docs/equation.md): wrap 0 is Lambert's (the window test's too).
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'corpus', 'equations', 'wrap.glsl')) as f:
    WRAP_EQUATION = f.read()


def press_slash(browser):
    """A real press of the slash key, which types '/' (its key code is 191, not the character's)."""
    common = {'key': '/', 'code': 'Slash', 'windowsVirtualKeyCode': 191, 'nativeVirtualKeyCode': 191}
    browser.call('Input.dispatchKeyEvent', type='keyDown', text='/', unmodifiedText='/', **common)
    browser.call('Input.dispatchKeyEvent', type='keyUp', **common)


def ctrl_enter_held(browser):
    """Ctrl+Enter with Ctrl held over a few display frames, as a hand holds it: on a slow frame a
    chord sent all at once can reach the viewer with Ctrl already up (Enter then types a newline)."""
    ctrl = {'key': 'Control', 'code': 'ControlLeft', 'windowsVirtualKeyCode': 17, 'nativeVirtualKeyCode': 17}
    enter = {'key': 'Enter', 'code': 'Enter', 'windowsVirtualKeyCode': 13, 'nativeVirtualKeyCode': 13}
    browser.call('Input.dispatchKeyEvent', type='rawKeyDown', modifiers=2, **ctrl)
    browser.next_frames(3)
    browser.call('Input.dispatchKeyEvent', type='rawKeyDown', modifiers=2, **enter)
    browser.next_frames(3)
    browser.call('Input.dispatchKeyEvent', type='keyUp', modifiers=2, **enter)
    browser.next_frames(3)
    browser.call('Input.dispatchKeyEvent', type='keyUp', **ctrl)


def case_equation(s):
    """Your equation in the page (docs/equation.md): a link's scene brings one, drawn as `render`
    draws it (GLSL ES through ANGLE, the same text); its section's editor shows a compiler error at
    its line with the last good picture kept, and compiles the fix with Ctrl+Enter."""
    scene = {'equation': {'source': WRAP_EQUATION, 'parameters': {'wrap': 0.25}}}
    scene_file = s.path('equation.json')
    with open(scene_file, 'w') as f:
        json.dump(scene, f)
    s.expect_ready('?panel=0&width=640&height=400&left=phong&right=custom' + scene_hash(json.dumps(scene)))
    shot = s.browser.screenshot(s.path('equation-page.png'), 640, 400)
    reference = s.render('equation-render.png', '--scene', scene_file, '--width', '640', '--height', '400',
                         '--layout', 'side', '--left', 'phong', '--right', 'custom')
    s.expect_match(reference, shot, 'phong | custom (your equation)')
    # The editor, in a page with the panel and the layout log (docs/development.md "Tests").
    s.browser.call('Page.addScriptToEvaluateOnNewDocument',
                   source='window.eggshadeTestEnvironment = {EGGSHADE_LAYOUT_LOG: "/tmp/layout.json"};')
    s.expect_ready('?width=1280&height=800&left=phong&right=custom' + scene_hash(json.dumps(scene)))
    check(s.browser.item('Your equation')['open'], 'the scene has an equation, and its section is closed')

    def layout():
        s.browser.next_frames(2)
        return json.loads(s.browser.evaluate("Module.ccall('eggshade_layout', 'string', [], [])"))
    s.browser.click_item('Compile (Ctrl+Enter)')  # scrolls the panel to the section
    deadline = time.time() + 10
    while 'equation.line.6' not in layout()['widgets']:
        check(time.time() < deadline, 'the editor is not drawn: %s' % sorted(layout()['widgets']))
    widgets = layout()['widgets']
    ratio = s.browser.evaluate('devicePixelRatio')
    x, y, w, h = widgets['equation.line.6']
    before = s.browser.screenshot(s.path('equation-before.png'), 1280, 800)
    s.browser.click((x + w / 2) / ratio, (y + h / 2) / ratio)
    press_named(s.browser, 'End', 35)
    s.browser.next_frames(2)
    press_slash(s.browser)  # line 6 ends in `;/`: a syntax error there
    s.browser.next_frames(2)
    s.browser.screenshot(s.path('equation-typed.png'), 1280, 800)
    ctrl_enter_held(s.browser)
    deadline = time.time() + 10
    while 'equation.problem.6' not in layout()['widgets']:
        check(time.time() < deadline, 'no problem at line 6 after Ctrl+Enter: %s' % sorted(layout()['widgets']))
    broken = s.browser.screenshot(s.path('equation-broken.png'), 1280, 800)
    egg = layout()['regions'][1]['egg']
    box = [int(egg[0]), int(egg[1]), int(egg[2]), int(egg[3])]
    check(box_difference(s, before, broken, box) == 0, 'the last good equation did not keep drawing')
    press_slash(s.browser)  # `;//`: a comment
    s.browser.next_frames(2)
    ctrl_enter_held(s.browser)
    deadline = time.time() + 10
    while 'equation.problem.6' in layout()['widgets']:
        check(time.time() < deadline, 'the fixed equation still shows its problem')
    fixed = s.browser.screenshot(s.path('equation-fixed.png'), 1280, 800)
    check(box_difference(s, before, fixed, box) == 0, 'the fixed equation draws another picture')
    check(';//' in s.browser.stats()['scene']['equation']['source'], 'the compiled text is not the scene\'s')


# The lobe plot's colours (app/panel/panel_lobe.cpp): Phong's curve, Blinn's, Gouraud's corners.
LOBE_COLOURS = [((255, 160, 60), 'Phong'), ((90, 200, 255), 'Blinn'), ((255, 80, 255), 'the corners')]


def window_items(s, window):
    return [i for i in s.browser.items() if i['window'].startswith(window)]


def probe_items(s):
    return window_items(s, 'Probe')


def wait_window_item(s, window, what, found, timeout=20):
    """Waits until the window has an item for which found(item); returns it."""
    deadline = time.time() + timeout
    while True:
        items = [i for i in window_items(s, window) if found(i)]
        if items:
            s.browser.next_frames(2)
            return items[0]
        check(time.time() < deadline, '%s: not in the %s window (it has %s)'
              % (what, window, [i['label'] for i in window_items(s, window)]))
        time.sleep(0.1)


def wait_probe_item(s, what, found, timeout=20):
    return wait_window_item(s, 'Probe', what, found, timeout)


def colour_pixels(s, image, colour, box):
    run = subprocess.run([s.args.image_check, 'colour', image, *map(str, colour), *map(str, box)],
                         capture_output=True, text=True)
    check(run.returncode == 0, 'web_image_check colour: %s%s' % (run.stdout, run.stderr))
    return json.loads(run.stdout)['pixels']


def box_difference(s, a, b, box):
    run = subprocess.run([s.args.image_check, 'differ', a, b, *map(str, box)], capture_output=True, text=True)
    check(run.returncode == 0, 'web_image_check differ: %s%s' % (run.stdout, run.stderr))
    return json.loads(run.stdout)['share']


def case_lobe(s):
    # The probe in the page (probe mode, then a plain click on the egg): the Probe window shows the
    # specular lobe's plot under its light chooser, "auto (K)" naming the light it took.
    s.expect_ready('?layout=single&width=1280&height=800')
    s.browser.click_item('probe mode: a click picks')
    s.browser.click(850, 330)  # the egg, right of the panel
    auto = wait_probe_item(s, 'the lobe chooser after a probe click', lambda i: i['label'].startswith('auto ('))
    taken = auto['label'][len('auto ('):-1]
    other = '2' if taken == '1' else '1'
    left = min(i['x'] for i in probe_items(s))
    # The plot lies under the chooser's row, the window's width (less its margins) across.
    box = [int(left), int(auto['y'] + auto['height']), 340, 140]
    first = s.browser.screenshot(s.path('lobe-auto1.png'), 1280, 800)
    for colour, name in LOBE_COLOURS:
        n = colour_pixels(s, first, colour, box)
        print('lobe of light %s: %d pixels of %s\'s colour' % (taken, n, name))
        check(n >= 20, 'the lobe plot shows %d pixels of %s\'s colour (box %s, %s)' % (n, name, box, first))
    # The other light chosen in the window: its lobe, another plot; auto no longer says which it took.
    s.browser.click(*centre(wait_probe_item(s, 'the chooser\'s light ' + other, lambda i: i['label'] == other)))
    wait_probe_item(s, 'auto after choosing light ' + other, lambda i: i['label'] == 'auto')
    second = s.browser.screenshot(s.path('lobe-light2.png'), 1280, 800)
    changed = box_difference(s, first, second, box)
    print('light %s chosen: %.1f %% of the plot changed' % (other, 100 * changed))
    check(changed >= 0.01, 'choosing light %s left the lobe plot as it was (%.4f of it changed)' % (other, changed))
    check(colour_pixels(s, second, LOBE_COLOURS[1][0], box) >= 20, 'light %s\'s lobe shows no Blinn curve' % other)
    # Auto again: the first light's plot as at first.
    s.browser.click(*centre(wait_probe_item(s, 'auto', lambda i: i['label'] == 'auto')))
    wait_probe_item(s, 'auto again', lambda i: i['label'] == auto['label'])
    s.browser.mouse('mouseMoved', 600, 780)  # off the radio button: its tooltip would cover the plot
    s.browser.next_frames(3)
    again = box_difference(s, first, s.browser.screenshot(s.path('lobe-auto1-again.png'), 1280, 800), box)
    check(again <= 0.002, 'auto does not plot light %s\'s lobe again (%.4f of the plot differs)' % (taken, again))
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


SLICE_COLOURS = [((255, 150, 40), 'the left side'), ((70, 170, 255), 'the right side'),
                 ((235, 235, 235), 'the reference')]


def case_slice(s):
    # The intensity slice in the page (docs/viewer.md "Teaching tools"): its checkbox in the Probe
    # section opens the Slice window on the default line (the row of the reference's brightest
    # pixel) with the three curves; with the slice tool a plain drag (a finger's, on a phone)
    # draws another line: another plot, and the line over the egg.
    s.expect_ready('?width=1280&height=800&subdivisions=8')
    s.browser.click_item('intensity slice')
    tool = wait_window_item(s, 'Slice', 'the slice tool', lambda i: i['label'] == 'slice tool', timeout=40)
    left = min(i['x'] for i in window_items(s, 'Slice'))
    box = [int(left), int(tool['y'] + tool['height']) + 6, 380, 140]
    s.browser.mouse('mouseMoved', 600, 780)
    s.browser.next_frames(3)
    first = s.browser.screenshot(s.path('slice-default.png'), 1280, 800)
    for colour, name in SLICE_COLOURS:
        n = colour_pixels(s, first, colour, box)
        print('the default slice: %d pixels of %s\'s colour' % (n, name))
        check(n >= 40, 'the slice plot shows %d pixels of %s\'s colour (box %s, %s)' % (n, name, box, first))
    s.browser.click(*centre(tool))
    s.browser.next_frames(2)
    # A plain drag across the left egg, low down.
    x0, x1, y = 470, 720, 520
    s.browser.mouse('mouseMoved', x0, y)
    s.browser.next_frames(1)
    s.browser.mouse('mousePressed', x0, y, 'left', 1)
    for k in range(1, 11):
        s.browser.mouse('mouseMoved', x0 + (x1 - x0) * k / 10, y, 'left', 1)
        s.browser.next_frames(1)
    s.browser.mouse('mouseReleased', x1, y, 'left', 0)
    s.browser.mouse('mouseMoved', 600, 780)
    deadline = time.time() + 40
    while True:
        s.browser.next_frames(3)
        drawn = s.browser.screenshot(s.path('slice-drawn.png'), 1280, 800)
        changed = box_difference(s, first, drawn, box)
        if changed >= 0.02 or time.time() > deadline:
            break
    print('the drawn line: %.1f %% of the plot changed' % (100 * changed))
    check(changed >= 0.02, 'a drag with the slice tool left the plot as it was (%.4f of it changed)' % changed)
    line = colour_pixels(s, drawn, (255, 255, 90), [x0, y - 8, x1 - x0, 16])
    check(line >= 60, 'the drawn line shows %d yellow pixels over the egg' % line)
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def case_progressive(s):
    """Progressive frames in the page (docs/performance.md "Progressive frames"): a drag's frames
    are drawn reduced, the one after the release is full, and it is the image a fresh page draws of
    the same scene, bit for bit, and `render`'s within the page tests' tolerance. The page keeps
    its pixels between frames (preserveDrawingBuffer), which the damage check verifies each frame."""
    s.browser.call('Page.addScriptToEvaluateOnNewDocument',
                   source='window.eggshadeTestEnvironment = {EGGSHADE_CHECK_DAMAGE: "1"};')
    # N = 1024 (two million triangles: SwiftShader's full frame takes far longer than a display
    # frame, its reduced one at N = 128 much less) and a budget no frame meets: the drag is reduced
    # whatever the machine's load.
    query = '?panel=0&layout=single&width=640&height=400&subdivisions=1024&frame-budget=5'
    s.expect_ready(query)
    x, y = 320, 200
    s.browser.mouse('mouseMoved', x, y)
    s.browser.next_frames(2)
    s.browser.mouse('mousePressed', x, y, button='left', buttons=1)
    s.browser.next_frames(2)
    seen = []
    for k in range(1, 13):
        s.browser.mouse('mouseMoved', x + 8 * k, y + 3 * k, button='left', buttons=1)
        s.browser.next_frames(1)
        seen.append(s.browser.stats()['last_frame'])
    print('during the drag:', seen)
    # SwiftShader: the canvas keeps its pixels and frames redraw only what changed.
    check(all(f['present'] == 'regions' for f in seen), 'the page does not present regions: %s' % seen[-1])
    # (The last frame before each look may be one of the settling frames after an input, which
    # show the kept image: what it shows is the drag's last image.)
    # (The first rung keeps the pixels, at one sample and N = 128; the budget sends the ladder lower.)
    reduced = [f for f in seen if not f['scene_full']]
    check(len(reduced) >= 3 and any(f['scene_scale'] < 1 for f in reduced),
          'the drag\'s frames were not reduced: %s' % seen)
    s.browser.mouse('mouseReleased', x + 96, y + 36, button='left', buttons=0)
    stats = wait_stats(s, 'the release', lambda st: st['last_frame']['scene_full'])
    check(not s.browser.problems(), 'console errors or warnings (the damage check says so): %s'
          % s.browser.problems())
    refined_before = s.browser.screenshot(s.path('progressive-refined-markers.png'), 640, 400)
    # The light markers hidden (`render` draws none; the orbit brought one over the egg): L, a
    # single change, is drawn full at once.
    s.browser.press('l')
    wait_stats(s, 'key L', lambda st: st['drawn'] > stats['drawn'] and st['last_frame']['scene_full'])
    refined = s.browser.screenshot(s.path('progressive-refined.png'), 640, 400)
    scene = stats['scene']
    check(scene['camera']['azimuth'] != 0, 'the drag did not orbit the camera: %s' % scene['camera'])
    # The same scene in a fresh page: its first frame is full.
    s.expect_ready(query + scene_hash(json.dumps(scene)))
    fresh_markers = s.browser.screenshot(s.path('progressive-fresh-markers.png'), 640, 400)
    drawn = s.browser.stats()['drawn']
    s.browser.press('l')
    wait_stats(s, 'key L', lambda st: st['drawn'] > drawn)
    fresh = s.browser.screenshot(s.path('progressive-fresh.png'), 640, 400)
    for label, a, b in [('with the markers', refined_before, fresh_markers), ('without', refined, fresh)]:
        run = subprocess.run([s.args.image_check, 'identical', a, b], capture_output=True, text=True)
        check(run.returncode == 0, 'web_image_check: %s%s' % (run.stdout, run.stderr))
        same = json.loads(run.stdout)
        print('refined against a fresh page of the same scene, %s: %s' % (label, same))
        check(same['pixels'] == 0, 'the refined frame differs from the page\'s full frame (%s): %s (%s, %s)'
              % (label, same, a, b))
    scene_file = s.path('progressive.json')
    with open(scene_file, 'w') as f:
        json.dump(scene, f)
    s.expect_match(s.render('progressive-render.png', '--scene', scene_file, '--width', '640', '--height', '400'),
                   refined, 'the refined frame')
    check(not s.browser.problems(), 'console errors or warnings: %s' % s.browser.problems())


def centre(item):
    return item['x'] + min(item['width'] / 2, 10), item['y'] + item['height'] / 2


def case_frame_time(s):
    """Not a test: the page's frames (make bench-web writes bench/results/web-frames.json): at
    1280x800 with the panel, an orbit's interactive frames (progressive frames), the same orbit
    drawn full every frame, a hover on the panel, and how soon after the orbit's last frame the
    refined one is drawn; without the panel, one egg, next to `eggshade bench`."""
    rows = []
    # (query, what the timed frames do: 1 an orbit dragged, 2 the orbit drawn full, 3 a hover)
    for query, frames, label in [('width=1280&height=800', 1, 'orbit, interactive'),
                                 ('width=1280&height=800', 2, 'orbit, full frames'),
                                 ('width=1280&height=800', 3, 'hover (panel-only)'),
                                 ('panel=0&layout=single&width=1280&height=800', 2, 'orbit, full frames')]:
        def timed(phases):
            s.expect_ready('?' + query)
            s.browser.next_frames(10)
            s.browser.evaluate('Module.ccall("eggshade_time_frames", null, ["number", "number", "number"], [60, %d, %d])'
                               % (frames, phases))
            deadline = time.time() + 300
            while s.browser.stats()['pending'] > 0:
                check(time.time() < deadline, 'the timed frames did not end')
                time.sleep(0.2)
            return s.browser.stats()
        # The phases (a glFinish after each) in a run of their own: the frame times are without.
        phases = timed(1).get('phases')
        stats = timed(0)
        stats['phases'] = phases
        row = {'query': query + ' (' + label + ')', 'frames': label, 'page': stats}
        if frames == 1:
            # The orbit has stopped (its last timed frame drawn): the refined frame follows.
            row['refined_ms'] = s.browser.evaluate('''new Promise(done => { const t0 = performance.now();
                const step = () => JSON.parse(Module.ccall("eggshade_frame_stats", "string", [], [])).last_frame
                    .scene_full ? done(performance.now() - t0) : requestAnimationFrame(step);
                requestAnimationFrame(step); })''', await_promise=True)
        if query.startswith('panel=0'):
            bench = subprocess.run([s.args.eggshade, 'bench', '--frames', '60', '--width', '1280', '--height', '800'],
                                   capture_output=True, text=True)
            row['eggshade_bench'] = json.loads(bench.stdout)
        rows.append(row)
    refined = [r['refined_ms'] for r in rows if 'refined_ms' in r]
    result = {'when': time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime()), 'load_average': os.getloadavg(),
              'rows': rows}
    if refined:
        result['refined_ms'] = refined[0]
    print(json.dumps(result, indent=1))
    with open(s.path('web-frames.json'), 'w') as f:
        json.dump(result, f, indent=1)


def case_weight(s):
    """Light to load (docs/browser.md "Weight and loading"): a cold load at 1280x800, the cache
    disabled and the files sent as make serve-web sends them, transfers at most PAGE_BUDGET_BYTES (DevTools' encoded
    lengths, headers included), the .wasm compressed and as application/wasm; the loading bar
    counted the .wasm's bytes up to its size; the page is ready with the panel. Prints the time to
    the first frame (a measurement: not asserted), of this load and of a second one, as cold, in the
    browser now running (the first navigation of a fresh Chromium starts its renderer first). From a
    file:// URL the page says to serve it."""
    b = s.browser
    b.call('Network.enable')
    b.call('Network.setCacheDisabled', cacheDisabled=True)
    # The first frame's time (the title becomes "eggshade" then) and the loading bar's texts.
    b.call('Page.addScriptToEvaluateOnNewDocument', source='''
        window.eggshadeLoad = {firstFrameMs: null, instantiatedMs: null, progress: []};
        new MutationObserver(() => {
          if (document.title === 'eggshade' && eggshadeLoad.firstFrameMs === null)
            eggshadeLoad.firstFrameMs = performance.now();
          const text = document.getElementById('progress-text');
          if (text && text.textContent && eggshadeLoad.progress.slice(-1)[0] !== text.textContent) {
            eggshadeLoad.progress.push(text.textContent);
            if (text.textContent === 'starting…') eggshadeLoad.instantiatedMs = performance.now();
          }
        }).observe(document, {subtree: true, childList: true, characterData: true});''')
    b.network = []
    s.expect_ready('?width=1280&height=800')
    first_frame_ms, instantiated_ms = b.evaluate('[eggshadeLoad.firstFrameMs, eggshadeLoad.instantiatedMs]')
    responses = {p['requestId']: p['response'] for m, p in b.network if m == 'Network.responseReceived'}
    wasm_bytes = os.path.getsize(os.path.join(s.args.site, 'index.wasm'))

    def transferred(request):
        """The bytes `request` took on the wire, headers included (loadingFinished's count); for a
        .wasm that Chromium marks cancelled once every byte had come (net::ERR_ABORTED under load:
        the page had compiled it and ran), its response's headers and its Content-Length (its
        dataReceived events' encoded counts lag behind the data). None while it is not over."""
        for m, p in b.network:
            if p.get('requestId') != request:
                continue
            if m == 'Network.loadingFinished':
                return p['encodedDataLength']
            if m == 'Network.loadingFailed':
                decoded = sum(q.get('dataLength', 0) for n, q in b.network
                              if n == 'Network.dataReceived' and q.get('requestId') == request)
                check(p.get('canceled') and responses[request]['url'].endswith('.wasm') and decoded == wasm_bytes,
                      '%s failed: %s (%d of its bytes came)' % (responses[request]['url'], p, decoded))
                print('(%s: cancelled after all %d bytes came: %s)' % (responses[request]['url'][-30:], decoded, p.get('errorText')))
                headers = {k.lower(): v for k, v in responses[request]['headers'].items()}
                return responses[request]['encodedDataLength'] + int(headers['content-length'])
        return None

    deadline = time.time() + 10
    while True:
        finished = {r: transferred(r) for r in responses}
        if all(n is not None for n in finished.values()):
            break
        check(time.time() < deadline, 'requests not finished: %s' % [responses[r]['url'] for r in responses if finished[r] is None])
        b.evaluate('1')  # takes the events that arrived meanwhile
    for request, response in sorted(responses.items(), key=lambda item: item[1]['url']):
        encoding = {k.lower(): v for k, v in response['headers'].items()}.get('content-encoding', '-')
        print('%-40s %-24s %-6s %8d bytes' % (response['url'][-40:], response['mimeType'], encoding, finished[request]))
    total = sum(finished[r] for r in responses)
    print('a cold load: %d requests, %d bytes transferred (budget %d); the .wasm compiled after %.0f ms, the first '
          'frame after %.0f ms (load average %.2f)' % (len(responses), total, PAGE_BUDGET_BYTES, instantiated_ms,
                                                      first_frame_ms, os.getloadavg()[0]))
    check(total <= PAGE_BUDGET_BYTES, 'a cold load transferred %d bytes, over the budget of %d' % (total, PAGE_BUDGET_BYTES))
    wasm = [r for r in responses.values() if r['url'].endswith('.wasm')]
    check(len(wasm) == 1, 'the page fetched %d .wasm files' % len(wasm))
    check(wasm[0]['mimeType'] == 'application/wasm', 'the .wasm came as %s' % wasm[0]['mimeType'])
    encoding = {k.lower(): v for k, v in wasm[0]['headers'].items()}.get('content-encoding')
    check(encoding in ('br', 'gzip'), 'the .wasm came uncompressed: %s' % wasm[0]['headers'])
    # The bar: the .wasm's size as tools/finish-page wrote it into the page, counted up to that size.
    page = open(os.path.join(s.args.site, 'index.html'), encoding='utf-8').read()
    check('data-wasm-bytes="%d"' % wasm_bytes in page, "index.html does not give the .wasm's %d bytes" % wasm_bytes)
    progress = b.evaluate('eggshadeLoad.progress')
    whole = '%.1f / %.1f MB' % (wasm_bytes / 1048576, wasm_bytes / 1048576)
    check(progress and progress[0].startswith('0.0 / ') and whole in progress,
          'the loading bar did not count up to %r: %s' % (whole, progress))
    print('the loading bar: %s' % progress)
    b.network = []
    s.expect_ready('?width=1280&height=800')
    print('again, cold, the browser running: %d bytes transferred; the .wasm compiled after %.0f ms, the first '
          'frame after %.0f ms (load average %.2f)'
          % (sum(p['encodedDataLength'] for m, p in b.network if m == 'Network.loadingFinished'),
             *b.evaluate('[eggshadeLoad.instantiatedMs, eggshadeLoad.firstFrameMs]'), os.getloadavg()[0]))
    # From a file:// URL: at once the one-line error that says how to serve the page.
    title = b.open('file://' + os.path.abspath(os.path.join(s.args.site, 'index.html')))
    print('file:// ->', title)
    check(title.startswith('eggshade: error:') and 'make serve-web' in title and 'http://' in title,
          'a file:// load shows %r' % title)
    check(b.evaluate('document.getElementById("status").textContent') == title, 'the status line differs from the title')


def case_figure(s):
    """Not a test: docs/browser.md's picture of the page as it starts (docs/make-web-figure.sh copies it)."""
    s.expect_ready('?width=1280&height=800')
    s.browser.screenshot(s.path('web-page.png'), 1280, 800)


CASES = {name[len('case_'):]: f for name, f in globals().items() if name.startswith('case_')}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('case', choices=sorted(CASES))
    for option in ('--site', '--test-pages', '--eggshade', '--image-check', '--chromium', '--work'):
        parser.add_argument(option, required=True)
    args = parser.parse_args()
    session = Session(args)
    try:
        CASES[args.case](session)
    except Failure as e:
        print('FAIL: %s' % e)
        return 1
    finally:
        session.close()
    print('ok: %s' % args.case)
    return 0


if __name__ == '__main__':
    sys.exit(main())
