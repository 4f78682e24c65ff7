// The parts of a PNG file that png.cpp writes and apng.cpp reuses for an animated PNG: chunks,
// the header, the image's rows filtered and deflated. png_chunks.cpp writes the first three in both
// builds; deflateRows is png.cpp's (zlib) on the desktop, png_web.cpp's (stb) in the page.
#pragma once

#include <cstdint>
#include <string>

#include "core/image.hpp"

namespace eggshade::png {

inline constexpr std::string_view kSignature{"\x89PNG\r\n\x1a\n", 8};

void appendBigEndian32(std::string& out, std::uint32_t value);
void appendBigEndian16(std::string& out, std::uint16_t value);
// One chunk: length, type, data, and the CRC of type and data.
void appendChunk(std::string& out, const char (&type)[5], const std::string& data);
// Whether every alpha is 255 (the file is then RGB).
bool isOpaque(const Image& image);
// IHDR's data: the size, 8 bits, RGB (opaque) or RGBA, deflate, no interlace.
std::string headerData(int width, int height, bool opaque);
// The zlib stream of the image's rows, each filtered with "Up", `opaque` dropping the alpha.
std::string deflateRows(const Image& image, bool opaque);

}  // namespace eggshade::png
