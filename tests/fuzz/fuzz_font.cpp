// libFuzzer target: the font check (core/font_check.hpp) on any bytes, and every font it accepts
// rasterised by stb_truetype as Dear ImGui does (the viewer's glyph ranges, at the viewer's size):
// an out-of-bounds read there (AddressSanitizer) or a failed stb assertion is a hole in the check.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "core/font_check.hpp"

#define STBTT_assert(x)     \
  do {                      \
    if (!(x)) std::abort(); \
  } while (0)
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (eggshade::trueTypeFontProblem(std::string_view(reinterpret_cast<const char*>(data), size))) return 0;
  // A copy of exactly `size` bytes: a read past the end is caught.
  std::vector<unsigned char> font(data, data + size);
  stbtt_fontinfo info;
  if (stbtt_GetFontOffsetForIndex(font.data(), 0) != 0 || !stbtt_InitFont(&info, font.data(), 0))
    std::abort();
  const float scale = stbtt_ScaleForPixelHeight(&info, 15.0f * 2);  // the panel's text at UI scale 2
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  // The viewer's ranges (platform/imgui_platform.cpp's kGlyphRanges) and the rest of the BMP's
  // start, where a damaged map is as likely to point.
  static const int kRanges[][2] = {{0x20, 0x17F},    {0x370, 0x3FF},   {0x2013, 0x2026}, {0x2190, 0x2193},
                                   {0x2212, 0x2212}, {0x2264, 0x2265}, {0xFFFD, 0xFFFF}};
  std::vector<unsigned char> bitmap;
  for (const auto& range : kRanges)
    for (int c = range[0]; c <= range[1]; ++c) {
      const int glyph = stbtt_FindGlyphIndex(&info, c);
      if (glyph == 0) continue;
      int advance = 0, bearing = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      stbtt_GetGlyphHMetrics(&info, glyph, &advance, &bearing);
      stbtt_GetGlyphBitmapBoxSubpixel(&info, glyph, scale * 2, scale, 0, 0, &x0, &y0, &x1, &y1);
      const int w = x1 - x0, h = y1 - y0;
      if (w <= 0 || h <= 0) continue;
      bitmap.assign(static_cast<std::size_t>(w) * h, 0);
      stbtt_MakeGlyphBitmapSubpixel(&info, bitmap.data(), w, h, w, scale * 2, scale, 0, 0, glyph);
    }
  return 0;
}
