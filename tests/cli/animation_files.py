#!/usr/bin/env python3
"""animation_files.py: reads an animated GIF or APNG (and a PNG) with Python's standard library
alone, a decoder written apart from eggshade's encoders (tests/cli/test_animate_cli.sh).

  animation_files.py info FILE            one JSON object: format, width, height, frames, delays
                                          (seconds, per frame), loop (0 forever), and for a GIF
                                          delays_cs (the 1/100 s the file holds)
  animation_files.py compare FILE K PNG   frame K of FILE against the PNG: JSON max and mean of
                                          the per-pixel largest RGB channel difference, and size
Exits 1 with one line on a malformed file.
"""
import json
import struct
import sys
import zlib


def fail(message):
    sys.exit(f"animation_files.py: {message}")


# --- PNG and APNG -------------------------------------------------------------------------------
def png_chunks(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("not a PNG signature")
    at = 8
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind = data[at + 4:at + 8]
        body = data[at + 8:at + 8 + length]
        (crc,) = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        if zlib.crc32(kind + body) != crc:
            fail(f"bad CRC in chunk {kind!r}")
        yield kind.decode("ascii"), body
        at += 12 + length
        if kind == b"IEND":
            return
    fail("no IEND chunk")


def unfilter(raw, width, height, channels):
    """The rows of a PNG image (8 bits per channel) from its inflated, filtered bytes."""
    stride = width * channels
    rows, previous, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif kind != 0:
                fail(f"unknown PNG filter {kind}")
        rows.append(line)
        previous = line
    return [[tuple(row[x * channels:x * channels + 3]) for x in range(width)] for row in rows]


def read_png(data):
    """{format, width, height, frames, delays, loop}: each frame a function that decodes its rows
    of (r, g, b) (only the frames compared are decoded)."""
    width = height = channels = None
    frames, delays, loop, animated = [], [], None, False
    current, data_chunks, sequence = None, [], 0

    def flush():
        if current is not None:
            w, h, x, y = current
            if (w, h, x, y) != (width, height, 0, 0):
                fail("a frame that is not the whole image")
            raw = b"".join(data_chunks)
            frames.append(lambda: unfilter(zlib.decompress(raw), w, h, channels))

    for kind, body in png_chunks(data):
        if kind == "IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                fail(f"unexpected PNG depth {depth} colour type {colour}")
            channels = 3 if colour == 2 else 4
        elif kind == "acTL":
            animated = True
            count, loop = struct.unpack(">II", body)
        elif kind == "fcTL":
            flush()
            seq, w, h, x, y, num, den, dispose, blend = struct.unpack(">IIIIIHHBB", body)
            if seq != sequence:
                fail(f"fcTL sequence {seq}, expected {sequence}")
            sequence += 1
            delays.append(num / (den or 100))
            current, data_chunks = (w, h, x, y), []
        elif kind == "IDAT":
            if current is None:  # a plain PNG, or a default image outside the animation
                current = (width, height, 0, 0)
            data_chunks.append(body)
        elif kind == "fdAT":
            (seq,) = struct.unpack(">I", body[:4])
            if seq != sequence:
                fail(f"fdAT sequence {seq}, expected {sequence}")
            sequence += 1
            data_chunks.append(body[4:])
    flush()
    if animated and len(frames) != count:
        fail(f"acTL says {count} frames, the file has {len(frames)}")
    return {"format": "apng" if animated else "png", "width": width, "height": height,
            "frames": frames, "delays": delays, "loop": loop}


# --- GIF ----------------------------------------------------------------------------------------
def lzw_decode(data, minimum):
    clear, end = 1 << minimum, (1 << minimum) + 1
    table = [bytes([i]) for i in range(clear)] + [b"", b""]
    size, out, previous = minimum + 1, bytearray(), None
    bits = bitcount = 0
    for byte in data:
        bits |= byte << bitcount
        bitcount += 8
        while bitcount >= size:
            code = bits & ((1 << size) - 1)
            bits >>= size
            bitcount -= size
            if code == clear:
                table = table[:end + 1]
                size, previous = minimum + 1, None
                continue
            if code == end:
                return bytes(out)
            if previous is None:
                entry = table[code]
            elif code < len(table):
                entry = table[code]
                table.append(previous + entry[:1])
            elif code == len(table):
                entry = previous + previous[:1]
                table.append(entry)
            else:
                fail("bad LZW code")
            out += entry
            previous = entry
            if len(table) == (1 << size) and size < 12:
                size += 1
    fail("LZW data without an end code")


def sub_blocks(data, at):
    out = bytearray()
    while data[at]:
        out += data[at + 1:at + 1 + data[at]]
        at += 1 + data[at]
    return bytes(out), at + 1


def gif_pixels(body, minimum, table, w, h):
    indices = lzw_decode(body, minimum)
    if len(indices) < w * h:
        fail("a frame with too few pixels")
    return [[tuple(table[3 * i:3 * i + 3]) for i in indices[r * w:(r + 1) * w]] for r in range(h)]


def read_gif(data):
    if data[:6] not in (b"GIF87a", b"GIF89a"):
        fail("not a GIF signature")
    width, height, flags = struct.unpack("<HHB", data[6:11])
    at = 13
    global_table = None
    if flags & 0x80:
        n = 3 << ((flags & 7) + 1)
        global_table, at = data[at:at + n], at + n
    frames, delays_cs, loop, delay = [], [], None, None
    while True:
        kind = data[at]
        if kind == 0x3B:
            break
        if kind == 0x21:
            label = data[at + 1]
            body, at = sub_blocks(data, at + 2)
            if label == 0xF9:
                delay = struct.unpack("<H", body[1:3])[0]
            elif label == 0xFF and body[:11] == b"NETSCAPE2.0":
                loop = struct.unpack("<H", body[12:14])[0]
        elif kind == 0x2C:
            x, y, w, h, f = struct.unpack("<HHHHB", data[at + 1:at + 10])
            at += 10
            if (x, y, w, h) != (0, 0, width, height) or f & 0x40:
                fail("a frame that is not the whole image, or interlaced")
            table = global_table
            if f & 0x80:
                n = 3 << ((f & 7) + 1)
                table, at = data[at:at + n], at + n
            if table is None:
                fail("a frame without a colour table")
            minimum = data[at]
            body, at = sub_blocks(data, at + 1)
            frames.append(lambda body=body, minimum=minimum, table=table, w=w, h=h: gif_pixels(body, minimum, table, w, h))
            delays_cs.append(delay)
            delay = None
        else:
            fail(f"unexpected GIF block 0x{kind:02x}")
    return {"format": "gif", "width": width, "height": height, "frames": frames,
            "delays": [d / 100 for d in delays_cs], "delays_cs": delays_cs, "loop": loop}


def blocks_max(a, b, n=4):
    """The largest difference of the two images' means over n×n blocks, any channel: what the eye
    sees of a dithered image from a little way off. Dithering keeps it small where a plain
    rounding to the palette leaves bands whose whole area is off by a palette step."""
    worst = 0
    for y in range(0, len(a) - n + 1, n):
        for x in range(0, len(a[0]) - n + 1, n):
            for c in range(3):
                sa = sum(a[y + j][x + i][c] for j in range(n) for i in range(n))
                sb = sum(b[y + j][x + i][c] for j in range(n) for i in range(n))
                worst = max(worst, abs(sa - sb) / (n * n))
    return worst


def read(path):
    data = open(path, "rb").read()
    return read_gif(data) if data[:3] == b"GIF" else read_png(data)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "info":
        a = read(sys.argv[2])
        info = {k: v for k, v in a.items() if k != "frames"}
        info["frames"] = len(a["frames"])
        print(json.dumps(info))
    elif len(sys.argv) == 5 and sys.argv[1] == "compare":
        a, b = read(sys.argv[2]), read(sys.argv[4])
        frame, image = a["frames"][int(sys.argv[3])](), b["frames"][0]()
        if (a["width"], a["height"]) != (b["width"], b["height"]):
            fail("the sizes differ")
        diffs = [max(abs(p - q) for p, q in zip(pa, pb)) for ra, rb in zip(frame, image) for pa, pb in zip(ra, rb)]
        print(json.dumps({"max": max(diffs), "mean": sum(diffs) / len(diffs), "pixels": len(diffs),
                          "blocks_max": blocks_max(frame, image)}))
    else:
        fail("usage: info FILE | compare FILE K PNG")


main()
