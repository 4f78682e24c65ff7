#!/usr/bin/python3
"""make serve-web's server (tools/web_server.py) without a browser: which copy each request gets
and with which headers. A .br and a .gz copy are sent to a browser that accepts them (brotli
first), the file itself otherwise, when the copy is refused with q=0, and when the copy is older
than the file (a stale one); .wasm is application/wasm; HEAD sends the headers alone; a missing
file is 404. usage: web_server_test.py"""
import functools
import gzip
import http.client
import os
import sys
import tempfile
import threading
import http.server

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'tools'))
from web_server import PrecompressedHandler  # noqa: E402

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)


def main():
    site = tempfile.mkdtemp(prefix='eggshade-serve-')
    wasm = b'\0asm\1\0\0\0' + bytes(range(256)) * 64
    for name, data in (('index.html', b'<!doctype html>' * 100), ('index.wasm', wasm)):
        with open(os.path.join(site, name), 'wb') as f:
            f.write(data)
        with open(os.path.join(site, name + '.gz'), 'wb') as f:
            f.write(gzip.compress(data, mtime=0))
        with open(os.path.join(site, name + '.br'), 'wb') as f:
            f.write(b'brotli stand-in')  # the server never decodes it
    quiet = type('QuietHandler', (PrecompressedHandler,), {'log_message': lambda *args: None})
    handler = functools.partial(quiet, directory=site)
    server = http.server.ThreadingHTTPServer(('127.0.0.1', 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()

    def get(path, accept=None, method='GET'):
        connection = http.client.HTTPConnection('127.0.0.1', server.server_address[1], timeout=10)
        connection.request(method, path, headers={'Accept-Encoding': accept} if accept is not None else {})
        response = connection.getresponse()
        body = response.read()
        connection.close()
        return response.status, {k.lower(): v for k, v in response.getheaders()}, body

    for accept, encoding in [('gzip, deflate, br', 'br'), ('gzip', 'gzip'), ('br;q=0, gzip', 'gzip'),
                             ('identity', None), (None, None), ('gzip;q=0', None),
                             ('gzip;q=nonsense, br;q=0.5', 'br')]:
        status, headers, body = get('/index.wasm', accept)
        expect(status == 200, '%r: status %d' % (accept, status))
        expect(headers.get('content-encoding') == encoding, '%r: Content-Encoding %r, expected %r'
               % (accept, headers.get('content-encoding'), encoding))
        expect(headers.get('content-type') == 'application/wasm', '%r: Content-Type %r' % (accept, headers.get('content-type')))
        expect(headers.get('vary') == 'Accept-Encoding', '%r: no Vary: Accept-Encoding' % accept)
        expected = {'br': b'brotli stand-in', 'gzip': gzip.compress(wasm, mtime=0), None: wasm}[encoding]
        expect(body == expected and int(headers['content-length']) == len(expected), '%r: the wrong body' % accept)
    status, headers, body = get('/', 'gzip')
    expect(status == 200 and headers.get('content-encoding') == 'gzip' and headers['content-type'].startswith('text/html'),
           '/: %d %s' % (status, headers))
    status, headers, body = get('/index.html', 'br', 'HEAD')
    expect(status == 200 and headers.get('content-encoding') == 'br' and body == b'', 'HEAD: %d %s %r' % (status, headers, body))
    # A copy older than its file is stale (a build that stopped between them): the file itself.
    os.utime(os.path.join(site, 'index.wasm.br'), (1, 1))
    status, headers, body = get('/index.wasm', 'br')
    expect(headers.get('content-encoding') is None and body == wasm, 'a stale .br was sent: %s' % headers)
    status, headers, body = get('/missing.wasm', 'br')
    expect(status == 404, '/missing.wasm: status %d' % status)
    server.shutdown()
    for line in failures:
        print('FAIL:', line)
    if not failures:
        print('ok: web_server')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
