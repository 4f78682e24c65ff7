// Animated GIF: each frame quantised to its own palette of up to 256 colours by libimagequant
// (Debian's libimagequant, pngquant's quantiser) and remapped with its Floyd-Steinberg
// dithering at full strength, so that a highlight's smooth fall-off shows as fine grain, not as
// bands; the LZW coding and the file's blocks are giflib's. A palette per frame (a local colour
// table) rather than one for the whole animation: a frame's colours are all its 256 serve, and a
// frame is quantised as it comes, with no second pass over the frames.
#include <gif_lib.h>
#include <libimagequant.h>

#include <cassert>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/animation_file.hpp"

namespace eggshade {
namespace {

// Owners of libimagequant's objects.
template <typename T, void (*destroy)(T*)>
struct LiqDeleter {
  void operator()(T* p) const {
    if (p) destroy(p);
  }
};
using LiqAttr = std::unique_ptr<liq_attr, LiqDeleter<liq_attr, liq_attr_destroy>>;
using LiqImage = std::unique_ptr<liq_image, LiqDeleter<liq_image, liq_image_destroy>>;
using LiqResult = std::unique_ptr<liq_result, LiqDeleter<liq_result, liq_result_destroy>>;
using ColourMap = std::unique_ptr<ColorMapObject, decltype(&GifFreeMapObject)>;

[[noreturn]] void gifFailed(int error) {
  const char* what = GifErrorString(error);
  throw std::runtime_error(std::string("GIF encoding failed (giflib: ") + (what ? what : "unknown error") +
                           ")");
}

// A frame's pixels as palette indices, and its palette.
struct QuantisedFrame {
  std::vector<GifByteType> indices;
  std::vector<GifColorType> palette;
};

QuantisedFrame quantise(const Image& frame) {
  const LiqAttr attr(liq_attr_create());
  if (!attr) throw std::runtime_error("GIF encoding failed (libimagequant: out of memory)");
  liq_set_quality(attr.get(), 0, 100);  // never refuse a frame: the best 256 colours, whatever they give
  const LiqImage image(liq_image_create_rgba(attr.get(), frame.rgba.data(), frame.width, frame.height, 0));
  liq_result* quantised = nullptr;
  if (!image || liq_image_quantize(image.get(), attr.get(), &quantised) != LIQ_OK)
    throw std::runtime_error("GIF encoding failed (libimagequant could not quantise a frame)");
  const LiqResult result(quantised);
  liq_set_dithering_level(result.get(), 1.0f);  // full Floyd-Steinberg: no bands in a highlight
  QuantisedFrame out;
  out.indices.resize(static_cast<std::size_t>(frame.width) * frame.height);
  if (liq_write_remapped_image(result.get(), image.get(), out.indices.data(), out.indices.size()) != LIQ_OK)
    throw std::runtime_error("GIF encoding failed (libimagequant could not remap a frame)");
  const liq_palette* palette = liq_get_palette(result.get());
  // giflib's colour tables have a power of two of entries; the unused ones stay black.
  std::size_t size = 2;
  while (size < palette->count) size *= 2;
  out.palette.assign(size, GifColorType{0, 0, 0});
  for (unsigned i = 0; i < palette->count; ++i)
    out.palette[i] = {palette->entries[i].r, palette->entries[i].g, palette->entries[i].b};
  return out;
}

class GifEncoder final : public AnimationEncoder {
 public:
  GifEncoder(int frameCount, int fps) : frameCount_(frameCount), delay_(gifDelayCentiseconds(fps)) {
    int error = 0;
    gif_ = EGifOpen(&out_, &append, &error);
    if (!gif_) gifFailed(error);
    EGifSetGifVersion(gif_, true);  // GIF89a: frame delays and the loop need its extensions
  }
  ~GifEncoder() override {
    if (gif_) EGifCloseFile(gif_, nullptr);
  }
  GifEncoder(const GifEncoder&) = delete;
  GifEncoder& operator=(const GifEncoder&) = delete;

  void addFrame(const Image& frame) override {
    assert(added_ < frameCount_);
    if (added_ == 0) {
      width_ = frame.width, height_ = frame.height;
      check(EGifPutScreenDesc(gif_, width_, height_, 8, 0, nullptr));  // no global palette
      // NETSCAPE2.0 application extension: loop count 0, forever.
      check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE));
      check(EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0"));
      const GifByteType loop[3] = {1, 0, 0};
      check(EGifPutExtensionBlock(gif_, 3, loop));
      check(EGifPutExtensionTrailer(gif_));
    }
    assert(frame.width == width_ && frame.height == height_);
    QuantisedFrame q = quantise(frame);
    GraphicsControlBlock control{DISPOSE_DO_NOT, false, delay_, NO_TRANSPARENT_COLOR};
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension));
    const ColourMap map(GifMakeMapObject(static_cast<int>(q.palette.size()), q.palette.data()),
                        &GifFreeMapObject);
    if (!map) gifFailed(E_GIF_ERR_NOT_ENOUGH_MEM);
    check(EGifPutImageDesc(gif_, 0, 0, width_, height_, false, map.get()));
    for (int y = 0; y < height_; ++y)
      check(EGifPutLine(gif_, &q.indices[static_cast<std::size_t>(y) * width_], width_));
    ++added_;
  }

  std::string finish() override {
    assert(added_ == frameCount_);
    int error = 0;
    GifFileType* gif = gif_;
    gif_ = nullptr;  // EGifCloseFile frees it, whatever it returns
    if (EGifCloseFile(gif, &error) != GIF_OK) gifFailed(error);
    return std::move(out_);
  }

 private:
  static int append(GifFileType* gif, const GifByteType* bytes, int size) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(bytes), size);
    return size;
  }
  void check(int status) {
    if (status != GIF_OK) gifFailed(gif_->Error);
  }

  int frameCount_, delay_;
  int added_ = 0;
  int width_ = 0, height_ = 0;
  std::string out_;
  GifFileType* gif_ = nullptr;
};

}  // namespace

std::unique_ptr<AnimationEncoder> makeGifEncoder(int frameCount, int fps) {
  return std::make_unique<GifEncoder>(frameCount, fps);
}

}  // namespace eggshade
