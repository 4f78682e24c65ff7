#!/usr/bin/python3
"""The page's static server (make serve-web; tests/web/browser_test.py serves the tests' pages
with the same handler): files of a directory on 127.0.0.1, each sent as its precompressed copy
(FILE.br, else FILE.gz, which tools/finish-page writes) when the browser accepts that encoding and
the copy is not older than the file, with Content-Encoding and Vary; .wasm as application/wasm
(WebAssembly.instantiateStreaming requires it). usage: web_server.py [--port N] DIRECTORY"""
import argparse
import email.utils
import functools
import http.server
import os
import sys

# (Accept-Encoding token, suffix of the copy), the smaller first.
ENCODINGS = (('br', '.br'), ('gzip', '.gz'))


def accepted_encodings(header):
    """The codings an Accept-Encoding header accepts (q=0, or a q that is no number, refuses one)."""
    accepted = set()
    for part in (header or '').split(','):
        token, _, parameters = part.strip().partition(';')
        quality = parameters.strip()
        if quality.startswith('q='):
            try:
                if float(quality[2:]) <= 0:
                    continue
            except ValueError:
                continue
        accepted.add(token.strip().lower())
    return accepted


class PrecompressedHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, '.wasm': 'application/wasm',
                      '.js': 'text/javascript', '.html': 'text/html; charset=utf-8'}

    def send_head(self):
        path = self.translate_path(self.path)
        if os.path.isdir(path) and self.path.split('?', 1)[0].endswith('/'):
            path = os.path.join(path, 'index.html')
        if not os.path.isfile(path):
            return super().send_head()  # directories, redirects and 404 as http.server has them
        accepted, chosen, encoding = accepted_encodings(self.headers.get('Accept-Encoding')), path, None
        for token, suffix in ENCODINGS:
            copy = path + suffix
            if token in accepted and os.path.isfile(copy) and os.path.getmtime(copy) >= os.path.getmtime(path):
                chosen, encoding = copy, token
                break
        f = open(chosen, 'rb')
        try:
            status = os.fstat(f.fileno())
            self.send_response(200)
            self.send_header('Content-Type', self.guess_type(path))
            if encoding:
                self.send_header('Content-Encoding', encoding)
            self.send_header('Vary', 'Accept-Encoding')
            self.send_header('Content-Length', str(status.st_size))
            self.send_header('Last-Modified', email.utils.formatdate(status.st_mtime, usegmt=True))
            self.end_headers()
            return f
        except BaseException:
            f.close()
            raise


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--port', type=int, default=8000)
    parser.add_argument('directory')
    args = parser.parse_args()
    handler = functools.partial(PrecompressedHandler, directory=args.directory)
    with http.server.ThreadingHTTPServer(('127.0.0.1', args.port), handler) as server:
        try:
            server.serve_forever()
        except KeyboardInterrupt:
            pass
    return 0


if __name__ == '__main__':
    sys.exit(main())
