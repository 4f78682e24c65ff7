#!/usr/bin/env python3
"""Writes a tiny valid TrueType font to argv[1]: a seed for fuzz_font (DejaVu Sans is 740 KB, which
libFuzzer mutates at a few runs a second). Glyph 1 is a simple triangle, glyph 2 a composite of it
(scaled), glyph 3 a composite of 2; cmap maps 'A'-'C' (format 4, a delta and an offset segment)
and, in a format 12 map stb_truetype does not pick, U+10000."""
import struct
import sys


def simple_glyph():
    # one contour of 3 on-curve points: x bytes short positive, y as words
    flags = bytes([0x01 | 0x02 | 0x10, 0x01 | 0x02 | 0x10, 0x01 | 0x02])
    xs = bytes([10, 200, 100])  # +10, +200, -100 (flag 0x10 clear on the last: negative)
    ys = struct.pack(">hhh", 0, 0, 600)
    return struct.pack(">hhhhh", 1, 10, 0, 210, 600) + struct.pack(">HH", 2, 0) + flags + xs + ys


def composite(part, scale):
    flags = 0x0002 | (0x0008 if scale else 0)  # ARGS_ARE_XY_VALUES (bytes), WE_HAVE_A_SCALE
    body = struct.pack(">HHbb", flags, part, 5, 5) + (struct.pack(">h", 0x3000) if scale else b"")
    return struct.pack(">hhhhh", -1, 0, 0, 300, 700) + body


def pad(data):
    return data + b"\0" * (-len(data) % 4)


glyphs = [b"", pad(simple_glyph()), pad(composite(1, True)), pad(composite(2, False))]
glyf = b"".join(glyphs)
offsets = [0]
for g in glyphs:
    offsets.append(offsets[-1] + len(g))
loca = b"".join(struct.pack(">H", o // 2) for o in offsets)

# cmap format 4: segments 'A'-'B' by delta (-64: A -> 1), 'C' by offset, 0xFFFF -> 0.
seg_ends, seg_starts, deltas = [0x42, 0x43, 0xFFFF], [0x41, 0x43, 0xFFFF], [-64 & 0xFFFF, 0, 1]
seg = len(seg_ends)
glyph_ids = struct.pack(">H", 3)
# idRangeOffset of segment 1 points from its own slot to glyph_ids, past the remaining slots.
range_offsets = [0, (seg - 1) * 2, 0]
body4 = (struct.pack(">" + "H" * seg, *seg_ends) + b"\0\0" + struct.pack(">" + "H" * seg, *seg_starts) +
         struct.pack(">" + "H" * seg, *deltas) + struct.pack(">" + "H" * seg, *range_offsets) + glyph_ids)
search = 2 * 2  # 2 * the largest power of 2 <= seg (2)
fmt4 = struct.pack(">HHHHHHH", 4, 14 + len(body4), 0, seg * 2, search, 1, seg * 2 - search) + body4
fmt12 = struct.pack(">HHIII", 12, 0, 28, 0, 1) + struct.pack(">III", 0x10000, 0x10000, 1)
# stb_truetype takes the last Unicode record: format 4 (3, 1), after format 12 (3, 10).
cmap = struct.pack(">HH", 0, 2) + struct.pack(">HHI", 3, 10, 20 + len(fmt4)) + struct.pack(">HHI", 3, 1, 20)
cmap += fmt4 + fmt12

count = len(glyphs)
head = struct.pack(">IIIIHHQQhhhhHHhhh", 0x00010000, 0x00010000, 0, 0x5F0F3CF5, 0, 1000, 0, 0,
                   0, -200, 800, 900, 0, 8, 2, 0, 0)
hhea = struct.pack(">Ihhh", 0x00010000, 800, -200, 0) + struct.pack(">H", 1000) + b"\0" * 22 + \
    struct.pack(">H", count)
hmtx = b"".join(struct.pack(">Hh", 500, 10) for _ in range(count))
maxp = struct.pack(">IH", 0x00005000, count)

tables = {b"cmap": cmap, b"glyf": glyf, b"head": head, b"hhea": hhea, b"hmtx": hmtx, b"loca": loca,
          b"maxp": maxp}
directory = struct.pack(">IHHHH", 0x00010000, len(tables), 0, 0, 0)
offset = 12 + 16 * len(tables)
data = b""
for tag in sorted(tables):
    body = tables[tag]
    directory += struct.pack(">4sIII", tag, 0, offset + len(data), len(body))
    data += pad(body)
with open(sys.argv[1], "wb") as out:
    out.write(directory + data)
