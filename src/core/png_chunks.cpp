// The parts of a PNG file that need no compressor (core/png_chunks.hpp), shared by the desktop's
// png.cpp and the page's png_web.cpp: chunks with their CRC, the header, the alpha test.
#include "core/png_chunks.hpp"

#include <array>

namespace eggshade::png {
namespace {

// PNG's CRC-32 (ISO 3309: the polynomial 0xEDB88320, reflected), as zlib's crc32 computes it;
// written here because the page's build has no zlib. It runs over the compressed bytes only.
std::uint32_t crc32Of(const char* bytes, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t k = 0; k < size; ++k)
    c = table[(c ^ static_cast<std::uint8_t>(bytes[k])) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

}  // namespace

void appendBigEndian32(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((value >> shift) & 0xFF));
}
void appendBigEndian16(std::string& out, std::uint16_t value) {
  out.push_back(static_cast<char>(value >> 8));
  out.push_back(static_cast<char>(value & 0xFF));
}

void appendChunk(std::string& out, const char (&type)[5], const std::string& data) {
  appendBigEndian32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t typeAt = out.size();
  out.append(type, 4);
  out += data;
  appendBigEndian32(out, crc32Of(out.data() + typeAt, 4 + data.size()));
}

bool isOpaque(const Image& image) {
  for (std::size_t k = 3; k < image.rgba.size(); k += 4)
    if (image.rgba[k] != 255) return false;
  return true;
}

std::string headerData(int width, int height, bool opaque) {
  std::string header;
  appendBigEndian32(header, static_cast<std::uint32_t>(width));
  appendBigEndian32(header, static_cast<std::uint32_t>(height));
  header += {8, static_cast<char>(opaque ? 2 : 6), 0, 0, 0};  // 8 bits, RGB or RGBA, deflate, no interlace
  return header;
}

}  // namespace eggshade::png
