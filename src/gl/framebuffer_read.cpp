// glReadPixels with tight packing, rows flipped to the image's top-first order.
#include "gl/framebuffer_read.hpp"

#include "gl/gl.hpp"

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

}  // namespace eggshade
