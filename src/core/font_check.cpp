// The TrueType font check: every offset stb_truetype follows, checked against the data first,
// table by table in the order it reads them (sfnt directory, maxp, head, hhea, hmtx, loca, glyf,
// cmap). The layouts are Apple's and Microsoft's "TrueType Reference Manual" / OpenType spec.
#include "core/font_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace eggshade {
namespace {

struct Problem {
  std::string what;
};

// Big-endian reads that refuse anything outside the data.
class Bytes {
 public:
  explicit Bytes(std::string_view data) : data_(data) {}
  std::uint64_t size() const { return data_.size(); }
  void need(std::uint64_t at, std::uint64_t count, const char* what) const {
    if (at > data_.size() || count > data_.size() - at)
      throw Problem{std::string(what) + " lies outside the file"};
  }
  std::uint8_t u8(std::uint64_t at) const {
    need(at, 1, "a byte");
    return static_cast<std::uint8_t>(data_[at]);
  }
  std::uint16_t u16(std::uint64_t at) const {
    need(at, 2, "a value");
    return static_cast<std::uint16_t>(u8(at) << 8 | u8(at + 1));
  }
  std::int16_t s16(std::uint64_t at) const { return static_cast<std::int16_t>(u16(at)); }
  std::uint32_t u32(std::uint64_t at) const { return std::uint32_t(u16(at)) << 16 | u16(at + 2); }

 private:
  std::string_view data_;
};

struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Box& operator|=(const Box& b) {
    x0 = std::min(x0, b.x0), y0 = std::min(y0, b.y0), x1 = std::max(x1, b.x1), y1 = std::max(y1, b.y1);
    return *this;
  }
  bool contains(const Box& b) const { return b.x0 >= x0 && b.y0 >= y0 && b.x1 <= x1 && b.y1 <= y1; }
};

struct Table {
  std::uint64_t offset = 0, length = 0;
};

constexpr std::uint32_t tag(const char (&name)[5]) {
  return std::uint32_t(std::uint8_t(name[0])) << 24 | std::uint32_t(std::uint8_t(name[1])) << 16 |
         std::uint32_t(std::uint8_t(name[2])) << 8 | std::uint8_t(name[3]);
}

// How deep composite glyphs may nest and how many points one may expand to: stb_truetype expands
// a composite's parts again for every use, so a deep or wide tree would take forever.
constexpr int kMaxCompositeDepth = 8;
constexpr std::uint64_t kMaxGlyphPoints = 65536;

class FontCheck {
 public:
  explicit FontCheck(std::string_view data) : font_(data) {}

  void run() {
    directory();
    const Table maxp = table("maxp", 6), head = table("head", 54), hhea = table("hhea", 36);
    glyphCount_ = font_.u16(maxp.offset + 4);
    if (glyphCount_ == 0) throw Problem{"maxp says it has no glyphs"};
    const std::uint16_t unitsPerEm = font_.u16(head.offset + 18);
    if (unitsPerEm < 16 || unitsPerEm > 16384) throw Problem{"head's unitsPerEm is outside 16-16384"};
    const std::int16_t locaFormat = font_.s16(head.offset + 50);
    if (locaFormat != 0 && locaFormat != 1) throw Problem{"head's indexToLocFormat is neither 0 nor 1"};
    height_ = int(font_.s16(hhea.offset + 4)) - font_.s16(hhea.offset + 6);
    if (height_ <= 0) throw Problem{"hhea's ascent is not above its descent"};
    const std::uint16_t metrics = font_.u16(hhea.offset + 34);
    if (metrics == 0 || metrics > glyphCount_)
      throw Problem{"hhea's numberOfHMetrics is 0 or more than the glyphs"};
    table("hmtx", 4ull * metrics + 2ull * (glyphCount_ - metrics));
    const Table loca = table("loca", (glyphCount_ + 1ull) * (locaFormat ? 4 : 2));
    glyf_ = table("glyf", 0);
    glyphs_.resize(glyphCount_ + 1ull);
    for (std::uint32_t g = 0; g <= glyphCount_; ++g) {
      glyphs_[g].start =
          locaFormat ? font_.u32(loca.offset + 4ull * g) : 2ull * font_.u16(loca.offset + 2ull * g);
      if (g > 0 && glyphs_[g].start < glyphs_[g - 1].start) throw Problem{"loca's offsets are not ascending"};
    }
    if (glyphs_[glyphCount_].start > glyf_.length) throw Problem{"loca points beyond glyf"};
    for (std::uint32_t g = 0; g < glyphCount_; ++g) glyph(g);
    characterMaps();
  }

 private:
  enum class State { Unseen, Visiting, Done };
  struct Glyph {
    std::uint64_t start = 0;  // in glyf, from loca
    State state = State::Unseen;
    int depth = 0;             // composite levels below it
    std::uint64_t points = 0;  // once expanded
    Box box;                   // from its header
    std::optional<Box> drawn;  // where its points are, as stb_truetype computes them
  };

  void directory() {
    const std::uint32_t version = font_.u32(0);
    if (version == tag("ttcf")) throw Problem{"is a font collection (ttcf), not one font"};
    if (version == tag("OTTO")) throw Problem{"has CFF outlines, not TrueType ones"};
    if (version != 0x00010000 && version != tag("true")) throw Problem{"is not a TrueType font"};
    tableCount_ = font_.u16(4);
    font_.need(12, 16ull * tableCount_, "the table directory");
  }

  // The first table named `name` (as stb_truetype finds it), inside the file and at least
  // `least` bytes long.
  Table table(const char (&name)[5], std::uint64_t least) const {
    for (std::uint32_t k = 0; k < tableCount_; ++k) {
      const std::uint64_t record = 12 + 16ull * k;
      if (font_.u32(record) != tag(name)) continue;
      const Table t{font_.u32(record + 8), font_.u32(record + 12)};
      font_.need(t.offset, t.length, (std::string("the ") + name + " table").c_str());
      if (t.length < least) throw Problem{std::string("the ") + name + " table is too short"};
      // stb_truetype takes offset 0 for a missing table.
      if (t.offset < 12 + 16ull * tableCount_)
        throw Problem{std::string("the ") + name + " table overlaps the directory"};
      return t;
    }
    throw Problem{std::string("has no ") + name + " table"};
  }

  // `level`: how many composites above this glyph are being checked.
  void glyph(std::uint32_t g, int level = 0) {
    Glyph& info = glyphs_[g];
    if (info.state == State::Done) return;
    if (info.state == State::Visiting)
      throw Problem{"composite glyph " + std::to_string(g) + " contains itself"};
    const std::uint64_t length = glyphs_[g + 1].start - info.start;
    info.state = State::Visiting;
    if (length > 0) {
      const std::uint64_t at = glyf_.offset + info.start, end = at + length;
      if (length < 10) throw Problem{"glyph " + std::to_string(g) + " is shorter than its header"};
      for (int k = 0; k < 4; ++k)
        if (std::abs(font_.s16(at + 2 + 2 * k)) > 16 * height_)
          throw Problem{"glyph " + std::to_string(g) + "'s box is far larger than the font's height"};
      info.box = {font_.s16(at + 2), font_.s16(at + 4), font_.s16(at + 6), font_.s16(at + 8)};
      // Dear ImGui packs a rectangle of the box's size into its atlas: a negative one crashes it.
      if (info.box.x1 < info.box.x0 || info.box.y1 < info.box.y0)
        throw Problem{"glyph " + std::to_string(g) + "'s box ends before it starts"};
      const std::int16_t contours = font_.s16(at);
      if (contours > 0) simpleGlyph(g, at, end, contours);
      if (contours == -1) compositeGlyph(g, at + 10, end, level);
      if (contours < -1) throw Problem{"glyph " + std::to_string(g) + " has a negative contour count"};
      // stb_truetype sizes the bitmap by the box and asserts that no edge lies above it. Real
      // fonts' outlines stray a little (DejaVu Sans Mono Bold's by 1/88 of its height).
      const int slack = height_ / 64;
      const Box allowed{info.box.x0 - slack, info.box.y0 - slack, info.box.x1 + slack, info.box.y1 + slack};
      if (info.drawn && !allowed.contains(*info.drawn))
        throw Problem{"glyph " + std::to_string(g) + "'s outline lies outside its box"};
    }
    info.state = State::Done;
  }

  void simpleGlyph(std::uint32_t g, std::uint64_t at, std::uint64_t end, int contours) {
    const std::string name = "glyph " + std::to_string(g);
    const std::uint64_t ends = at + 10;
    if (ends + 2ull * contours + 2 > end) throw Problem{name + "'s contour ends lie outside it"};
    for (int k = 1; k < contours; ++k)
      if (font_.u16(ends + 2ull * k) <= font_.u16(ends + 2ull * (k - 1)))
        throw Problem{name + "'s contour ends are not ascending"};
    const std::uint64_t points = font_.u16(ends + 2ull * (contours - 1)) + 1ull;
    std::uint64_t p =
        ends + 2ull * contours + 2 + font_.u16(ends + 2ull * contours);  // after the instructions
    std::uint64_t coordinates = 0;
    std::uint8_t lastFlags = 0;
    std::vector<std::uint8_t> pointFlags;
    for (std::uint64_t n = 0; n < points;) {
      if (p >= end) throw Problem{name + "'s flags lie outside it"};
      const std::uint8_t flags = font_.u8(p++);
      std::uint64_t repeat = 1;
      if (flags & 8) {
        if (p >= end) throw Problem{name + "'s flags lie outside it"};
        repeat += font_.u8(p++);
      }
      repeat = std::min(repeat, points - n);
      const int x = flags & 2 ? 1 : flags & 16 ? 0 : 2, y = flags & 4 ? 1 : flags & 32 ? 0 : 2;
      coordinates += repeat * (x + y);
      n += repeat;
      lastFlags = flags;
      pointFlags.insert(pointFlags.end(), repeat, flags);
    }
    // stb_truetype looks at the point after a contour's off-curve first point: past its array
    // when that is the last point, alone in the last contour.
    const std::uint64_t lastStart = contours > 1 ? font_.u16(ends + 2ull * (contours - 2)) + 1ull : 0;
    if (lastStart == points - 1 && !(lastFlags & 1))
      throw Problem{name + "'s last contour is a single off-curve point"};
    if (p + coordinates > end) throw Problem{name + "'s coordinates lie outside it"};
    glyphs_[g].points = points;
    // The coordinates as stb_truetype reads them: deltas, summed, kept as 16-bit values.
    std::vector<int> xs(points), ys(points);
    for (std::vector<int>* axis : {&xs, &ys}) {
      const int shortBit = axis == &xs ? 2 : 4, sameBit = axis == &xs ? 16 : 32;
      int value = 0;
      for (std::uint64_t n = 0; n < points; ++n) {
        const std::uint8_t flags = pointFlags[n];
        if (flags & shortBit) {
          value += flags & sameBit ? font_.u8(p) : -font_.u8(p);
          ++p;
        } else if (!(flags & sameBit)) {
          value += font_.s16(p);
          p += 2;
        }
        (*axis)[n] = static_cast<std::int16_t>(value);
      }
    }
    Box drawn{xs[0], ys[0], xs[0], ys[0]};
    for (std::uint64_t n = 0; n < points; ++n) drawn |= Box{xs[n], ys[n], xs[n], ys[n]};
    glyphs_[g].drawn = drawn;
  }

  void compositeGlyph(std::uint32_t g, std::uint64_t at, std::uint64_t end, int level) {
    const std::string name = "composite glyph " + std::to_string(g);
    Glyph& info = glyphs_[g];
    for (bool more = true; more;) {
      if (at + 4 > end) throw Problem{name + "'s parts lie outside it"};
      const std::uint16_t flags = font_.u16(at), part = font_.u16(at + 2);
      if (!(flags & 2)) throw Problem{name + " places a part by matching points, which is not supported"};
      if (part >= glyphCount_)
        throw Problem{name + " uses glyph " + std::to_string(part) + ", which does not exist"};
      const std::uint64_t transform = at + 4;
      at += 4 + (flags & 1 ? 4 : 2) + (flags & 8 ? 2 : flags & 0x40 ? 4 : flags & 0x80 ? 8 : 0);
      if (at > end) throw Problem{name + "'s parts lie outside it"};
      if (level >= kMaxCompositeDepth) throw Problem{name + " nests more than 8 levels deep"};
      glyph(part, level + 1);
      const Glyph& child = glyphs_[part];
      info.depth = std::max(info.depth, child.depth + 1);
      info.points += child.points;
      if (info.depth > kMaxCompositeDepth) throw Problem{name + " nests more than 8 levels deep"};
      if (info.points > kMaxGlyphPoints) throw Problem{name + " has more than 65536 points"};
      if (child.drawn) {
        const Box placed = placedPart(name, flags, transform, *child.drawn);
        info.drawn = info.drawn ? * info.drawn |= placed : placed;
      }
      more = flags & 0x20;
    }
  }

  // Where a composite's part lands: its corners through the part's matrix with stb_truetype's
  // own float arithmetic (each step monotonic, so the corners bound every point).
  Box placedPart(const std::string& name, std::uint16_t flags, std::uint64_t at, const Box& part) const {
    float mtx[6] = {1, 0, 0, 1, 0, 0};
    if (flags & 1) {
      mtx[4] = font_.s16(at), mtx[5] = font_.s16(at + 2), at += 4;
    } else {
      mtx[4] = static_cast<std::int8_t>(font_.u8(at)), mtx[5] = static_cast<std::int8_t>(font_.u8(at + 1)),
      at += 2;
    }
    const auto f2dot14 = [&](std::uint64_t where) { return font_.s16(where) / 16384.0f; };
    if (flags & 8) {
      mtx[0] = mtx[3] = f2dot14(at);
    } else if (flags & 0x40) {
      mtx[0] = f2dot14(at), mtx[3] = f2dot14(at + 2);
    } else if (flags & 0x80) {
      mtx[0] = f2dot14(at), mtx[1] = f2dot14(at + 2), mtx[2] = f2dot14(at + 4), mtx[3] = f2dot14(at + 6);
    }
    const float m = static_cast<float>(std::sqrt(mtx[0] * mtx[0] + mtx[1] * mtx[1]));
    const float n = static_cast<float>(std::sqrt(mtx[2] * mtx[2] + mtx[3] * mtx[3]));
    std::optional<Box> placed;
    for (int cx : {part.x0, part.x1})
      for (int cy : {part.y0, part.y1}) {
        const float x = static_cast<float>(cx), y = static_cast<float>(cy);
        const float px = m * (mtx[0] * x + mtx[2] * y + mtx[4]), py = n * (mtx[1] * x + mtx[3] * y + mtx[5]);
        if (!(std::abs(px) < 32767 && std::abs(py) < 32767))
          throw Problem{name + " places a part out of range"};
        const Box corner{int(px), int(py), int(px), int(py)};  // truncated, as stb_truetype does
        placed = placed ? * placed |= corner : corner;
      }
    return *placed;
  }

  // The Unicode maps stb_truetype chooses from (Microsoft's Unicode BMP or full, or the Unicode
  // platform's): each must be one it reads, and give only glyphs that exist.
  void characterMaps() {
    const Table cmap = table("cmap", 4);
    const std::uint16_t count = font_.u16(cmap.offset + 2);
    if (4 + 8ull * count > cmap.length) throw Problem{"cmap's encoding records lie outside it"};
    bool found = false;
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint64_t record = cmap.offset + 4 + 8ull * k;
      const std::uint16_t platform = font_.u16(record), encoding = font_.u16(record + 2);
      if (platform != 0 && !(platform == 3 && (encoding == 1 || encoding == 10))) continue;
      found = true;
      characterMap(cmap.offset + font_.u32(record + 4));
    }
    if (!found) throw Problem{"has no Unicode character map"};
  }

  void checkGlyphIndex(std::uint64_t index) const {
    if (index >= glyphCount_)
      throw Problem{"cmap gives glyph " + std::to_string(index) + ", which does not exist"};
  }

  void characterMap(std::uint64_t at) {
    const std::uint16_t format = font_.u16(at);
    if (format == 0) {
      font_.need(at, std::max<std::uint64_t>(font_.u16(at + 2), 6), "a cmap subtable");
      for (std::uint64_t c = 6; c < font_.u16(at + 2); ++c) checkGlyphIndex(font_.u8(at + c));
    } else if (format == 6) {
      const std::uint16_t count = font_.u16(at + 8);
      for (std::uint64_t c = 0; c < count; ++c) checkGlyphIndex(font_.u16(at + 10 + 2 * c));
    } else if (format == 4) {
      segmentMap(at);
    } else if (format == 12 || format == 13) {
      const std::uint32_t groups = font_.u32(at + 12);
      font_.need(at + 16, 12ull * groups, "a cmap subtable");
      for (std::uint64_t k = 0; k < groups; ++k) {
        const std::uint64_t group = at + 16 + 12 * k;
        const std::uint32_t first = font_.u32(group), last = font_.u32(group + 4),
                            glyph = font_.u32(group + 8);
        if (last < first) throw Problem{"a cmap group ends before it starts"};
        checkGlyphIndex(format == 12 ? std::uint64_t(glyph) + (last - first) : glyph);
      }
    } else {
      throw Problem{"has a cmap subtable of format " + std::to_string(format) + ", which is not supported"};
    }
  }

  // Format 4: stb_truetype's binary search trusts searchRange, entrySelector and rangeShift, so
  // they must be exactly what the segment count gives, and the segments ascending up to 0xFFFF.
  void segmentMap(std::uint64_t at) {
    const std::uint16_t doubled = font_.u16(at + 6);
    const std::uint32_t segments = doubled / 2u;
    if (doubled % 2 || segments == 0) throw Problem{"a cmap segment count is odd or zero"};
    std::uint32_t power = 1, log = 0;
    while (power * 2 <= segments) power *= 2, ++log;
    if (font_.u16(at + 8) != 2 * power || font_.u16(at + 10) != log ||
        font_.u16(at + 12) != doubled - 2 * power)
      throw Problem{"a cmap subtable's search parameters do not match its segment count"};
    font_.need(at, 16 + 8ull * segments, "a cmap subtable");
    const std::uint64_t ends = at + 14, starts = ends + doubled + 2, deltas = starts + doubled,
                        offsets = deltas + doubled;
    for (std::uint32_t k = 0; k < segments; ++k) {
      const std::uint32_t first = font_.u16(starts + 2 * k), last = font_.u16(ends + 2 * k);
      if (last < first || (k > 0 && first <= font_.u16(ends + 2 * (k - 1))))
        throw Problem{"a cmap subtable's segments overlap or are not ascending"};
      const std::uint16_t delta = font_.u16(deltas + 2 * k), offset = font_.u16(offsets + 2 * k);
      for (std::uint32_t c = first; c <= last; ++c)
        checkGlyphIndex(offset == 0 ? std::uint16_t(c + delta)
                                    : font_.u16(offsets + 2 * k + offset + 2ull * (c - first)));
    }
    if (font_.u16(ends + 2ull * (segments - 1)) != 0xFFFF)
      throw Problem{"a cmap subtable does not end at 0xFFFF"};
  }

  Bytes font_;
  std::uint32_t tableCount_ = 0, glyphCount_ = 0;
  int height_ = 0;
  Table glyf_;
  std::vector<Glyph> glyphs_;
};

}  // namespace

std::optional<std::string> trueTypeFontProblem(std::string_view bytes) {
  try {
    FontCheck(bytes).run();
    return std::nullopt;
  } catch (const Problem& p) {
    return p.what;
  }
}

}  // namespace eggshade
