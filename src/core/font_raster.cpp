// A checked font rasterised as Dear ImGui's atlas builder will rasterise it, with stb_truetype's
// own code: Debian's libstb keeps its assertions, and one that fails ends the viewer, so here
// each assertion becomes a refusal instead (docs/robustness.md).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/font_check.hpp"

namespace eggshade {
namespace {

struct RasterAssertion {
  const char* condition;
};

// What stb_truetype allocates while one glyph is drawn, freed together: an assertion throws out
// of the middle of its code, past its own frees.
class GlyphArena {
 public:
  void* take(std::size_t bytes) {
    blocks_.emplace_back(new unsigned char[bytes ? bytes : 1]);
    return blocks_.back().get();
  }
  void clear() { blocks_.clear(); }

 private:
  std::vector<std::unique_ptr<unsigned char[]>> blocks_;
};

thread_local GlyphArena glyphArena;

}  // namespace
}  // namespace eggshade

#define STBTT_malloc(size, user) (static_cast<void>(user), eggshade::glyphArena.take(size))
#define STBTT_free(pointer, user) (static_cast<void>(user), static_cast<void>(pointer))
#define STBTT_assert(condition) \
  ((condition) ? static_cast<void>(0) : throw eggshade::RasterAssertion{#condition})
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

namespace eggshade {

std::optional<std::string> trueTypeRasterProblem(std::string_view bytes, const FontRaster& raster) {
  std::vector<unsigned char> font(bytes.begin(), bytes.end());
  stbtt_fontinfo info;
  if (!stbtt_InitFont(&info, font.data(), 0)) return "stb_truetype cannot read it";
  const float scale = stbtt_ScaleForPixelHeight(&info, raster.pixelHeight);
  const float scaleX = scale * float(raster.oversampleH), scaleY = scale * float(raster.oversampleV);
  std::vector<unsigned char> pixels;
  for (const auto& [first, last] : raster.codepoints)
    for (std::uint32_t codepoint = first; codepoint <= last; ++codepoint) {
      const int glyph = stbtt_FindGlyphIndex(&info, int(codepoint));
      if (glyph == 0) continue;
      try {
        // As ImGui 1.86 (ImFontAtlasBuildWithStbTruetype) and stbtt_PackFontRangesRenderIntoRects:
        // the box at the oversampled scale, drawn into a rectangle that long plus oversampling
        // less one, then filtered across that rectangle.
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0, advance = 0, bearing = 0;
        stbtt_GetGlyphBitmapBoxSubpixel(&info, glyph, scaleX, scaleY, 0, 0, &x0, &y0, &x1, &y1);
        const int width = x1 - x0 + raster.oversampleH - 1, height = y1 - y0 + raster.oversampleV - 1;
        stbtt_GetGlyphHMetrics(&info, glyph, &advance, &bearing);
        if (x1 < x0 || y1 < y0) throw RasterAssertion{"a box that ends before it starts"};
        if (x1 > x0 && y1 > y0) {
          pixels.assign(std::size_t(width) * std::size_t(height), 0);
          stbtt_MakeGlyphBitmapSubpixel(&info, pixels.data(), x1 - x0, y1 - y0, width, scaleX, scaleY, 0, 0,
                                        glyph);
          if (raster.oversampleH > 1)
            stbtt__h_prefilter(pixels.data(), width, height, width, unsigned(raster.oversampleH));
          if (raster.oversampleV > 1)
            stbtt__v_prefilter(pixels.data(), width, height, width, unsigned(raster.oversampleV));
        }
        glyphArena.clear();
      } catch (const RasterAssertion& failed) {
        glyphArena.clear();
        char where[48];
        std::snprintf(where, sizeof where, "glyph %d (U+%04X)", glyph, unsigned(codepoint));
        return std::string(where) + " fails stb_truetype's check " + failed.condition;
      }
    }
  return std::nullopt;
}

}  // namespace eggshade
