// glReadPixels with tight packing, rows flipped to the image's top-first order.
#include "gl/framebuffer_read.hpp"

namespace eggshade {

Image readFramebuffer(const FrameTarget& target) {
  Image image(target.width, target.height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
  if (target.framebuffer == 0) glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, target.width, target.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  flipRows(image);  // GL's row 0 is the bottom one; in place: no second image-sized buffer
  // The window's alpha channel means nothing on screen; the PNG shows what the user sees.
  for (std::size_t k = 3; k < image.rgba.size(); k += 4) image.rgba[k] = 255;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return image;
}

void readPixel(const FrameTarget& target, int x, int y, int rgb[3]) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
  if (target.framebuffer == 0) glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::uint8_t p[4] = {0, 0, 0, 0};
  glReadPixels(x, target.height - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  for (int k = 0; k < 3; ++k) rgb[k] = p[k];
}

int boundFramebufferSamples() {
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  return samples;
}

}  // namespace eggshade
