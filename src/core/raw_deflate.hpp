// Raw DEFLATE (RFC 1951: no zlib or gzip wrapper), what the page's short links carry
// (docs/browser.md "Links"): one implementation for the desktop and the page, which has no zlib.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace eggshade {

// `bytes` compressed (stb_image_write's compressor, at its best level).
std::string deflateRaw(std::string_view bytes);

// `data` decompressed; std::invalid_argument when it is not raw DEFLATE data, or when it would
// come to more than `maxBytes` (a link is anyone's input: a few kilobytes must not become gigabytes).
std::string inflateRaw(std::string_view data, std::size_t maxBytes);

}  // namespace eggshade
