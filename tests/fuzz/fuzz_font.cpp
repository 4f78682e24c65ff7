// libFuzzer target: the font checks (core/font_check.hpp) on any bytes, as the viewer makes them
// (the structure, then every glyph rasterised at the panel's size by stb_truetype's own code,
// instrumented here), and every font they accept then built into an atlas by Debian's Dear ImGui
// and libstb, whose assertions are on: an out-of-bounds read (AddressSanitizer) or an abort there
// is a hole in the checks.
#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "core/font_check.hpp"

namespace {

// The viewer's characters (platform/imgui_platform.cpp's kGlyphRanges) and the rest of the BMP's
// start, where a damaged map is as likely to point.
constexpr ImWchar kRanges[] = {0x20,   0x17F,  0x370,  0x3FF,  0x2013, 0x2026, 0x2190, 0x2193,
                               0x2212, 0x2212, 0x2264, 0x2265, 0xFFFD, 0xFFFF, 0};
constexpr float kPixels = 15.0f * 2;  // the panel's text at UI scale 2
constexpr int kOversampleH = 2, kOversampleV = 1;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (eggshade::trueTypeFontProblem(bytes)) return 0;
  eggshade::FontRaster raster{kPixels, kOversampleH, kOversampleV, {}};
  for (const ImWchar* range = kRanges; range[0] != 0; range += 2)
    raster.codepoints.emplace_back(range[0], range[1]);
  if (eggshade::trueTypeRasterProblem(bytes, raster)) return 0;
  // A copy of exactly `size` bytes, as the viewer hands ImGui its own copy.
  std::vector<unsigned char> font(data, data + size);
  ImFontAtlas atlas;
  ImFontConfig config;
  config.OversampleH = kOversampleH;
  config.OversampleV = kOversampleV;
  config.FontDataOwnedByAtlas = false;
  if (!atlas.AddFontFromMemoryTTF(font.data(), static_cast<int>(font.size()), kPixels, &config, kRanges) ||
      !atlas.Build())
    std::abort();
  return 0;
}
