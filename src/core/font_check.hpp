// Whether a TrueType font file is safe to hand to stb_truetype (Dear ImGui's rasteriser), which
// trusts every offset it reads: a damaged file would make it read outside the data.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace eggshade {

// What is wrong with the TrueType (glyf outlines) font in `bytes`, or nullopt when everything
// stb_truetype reads lies inside the data and is consistent (docs/robustness.md): the
// table directory; the tables cmap, head, hhea, hmtx, loca, glyf and maxp, each inside the file
// and long enough for the glyph count maxp gives; the Unicode cmap subtables stb_truetype picks,
// of a format it reads (0, 4, 6, 12, 13), with every glyph they give below that count; loca
// ascending inside glyf; each glyph's outline (contour ends, flags and coordinates inside its
// bytes; a composite's parts existing glyphs, without cycles, at most 8 deep); sizes that give a
// finite scale. A collection (ttcf) or a CFF font is refused: the viewer uses DejaVu's TTFs.
std::optional<std::string> trueTypeFontProblem(std::string_view bytes);

// How Dear ImGui will rasterise a font into its atlas: the size in pixels, the oversampling
// (ImFontConfig's OversampleH and OversampleV) and the characters (first, last; inclusive).
struct FontRaster {
  float pixelHeight = 0;
  int oversampleH = 1, oversampleV = 1;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> codepoints;
};

// What goes wrong when the font in `bytes`, which trueTypeFontProblem accepts, is rasterised as
// `raster` says, or nullopt: stb_truetype's rasteriser asserts on outlines it cannot handle (and
// Debian's build keeps its assertions, so one ends the viewer), which only drawing every glyph at
// that size with stb_truetype's own code can tell. core/font_raster.cpp.
std::optional<std::string> trueTypeRasterProblem(std::string_view bytes, const FontRaster& raster);

}  // namespace eggshade
