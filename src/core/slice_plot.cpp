// The slice's plot drawn on the CPU into an image: thick lines stamped as discs, no text (the
// legend is the three colours, in the order left, right, reference; docs/command-line.md).
#include <algorithm>
#include <cmath>

#include "core/slice.hpp"

namespace eggshade {

double channelValueOfSteps(const glm::dvec3& c, SliceChannel channel) {
  switch (channel) {
    case SliceChannel::Red: return c.x;
    case SliceChannel::Green: return c.y;
    case SliceChannel::Blue: return c.z;
    case SliceChannel::Luminance: break;
  }
  return luminance(c);
}

double channelValue(const Colour& c, SliceChannel channel) {
  return channelValueOfSteps(glm::clamp(c, 0.0, 1.0) * 255.0, channel);
}

namespace {

class Canvas {
 public:
  explicit Canvas(Image& image) : image_(image) {}
  void fill(int x0, int y0, int x1, int y1, const Rgb8& c) {
    for (int y = std::max(y0, 0); y < std::min(y1, image_.height); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, image_.width); ++x) set(x, y, c);
  }
  void disc(double cx, double cy, double radius, const Rgb8& c) {
    const int r = static_cast<int>(std::ceil(radius));
    for (int y = -r; y <= r; ++y)
      for (int x = -r; x <= r; ++x)
        if (x * x + y * y <= radius * radius + 0.25) {
          const int px = static_cast<int>(std::lround(cx)) + x, py = static_cast<int>(std::lround(cy)) + y;
          if (px >= 0 && py >= 0 && px < image_.width && py < image_.height) set(px, py, c);
        }
  }
  void line(double x0, double y0, double x1, double y1, double radius, const Rgb8& c) {
    const int steps =
        std::max(1, static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)) * 2)));
    for (int k = 0; k <= steps; ++k) {
      const double t = double(k) / steps;
      disc(x0 + t * (x1 - x0), y0 + t * (y1 - y0), radius, c);
    }
  }

 private:
  void set(int x, int y, const Rgb8& c) {
    std::uint8_t* p = image_.pixel(x, y);
    p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 255;
  }
  Image& image_;
};

}  // namespace

Image plotSlice(const IntensitySlice& slice, SliceChannel channel, int width, int height) {
  Image image(width, height);
  Canvas canvas(image);
  canvas.fill(0, 0, width, height, {24, 24, 28});
  const double left = 12, right = width - 12.0, top = 12, bottom = height - 12.0;
  auto xOf = [&](double t) { return left + t * (right - left); };
  auto yOf = [&](double value) { return bottom - value / 255.0 * (bottom - top); };
  for (int step = 0; step <= 256; step += 64) {
    const double y = yOf(std::min(step, 255));
    const std::uint8_t grey = step == 0 || step == 256 ? 90 : 50;  // 0 and 255 brighter
    canvas.line(left, y, right, y, 0, {grey, grey, grey});
  }
  for (const SliceCrossing& c : slice.crossings) {
    const std::uint8_t grey = c.silhouette ? 70 : kSliceEdgeColour[0];
    canvas.line(xOf(c.t), top, xOf(c.t), bottom, 0, {grey, grey, grey});
  }
  auto curve = [&](const SliceCurve& values, const Rgb8& colour, double radius) {
    for (std::size_t k = 0; k + 1 < slice.samples.size() && k + 1 < values.values.size(); ++k) {
      if (!values.onEgg[k] || !values.onEgg[k + 1]) continue;
      canvas.line(xOf(slice.samples[k].t), yOf(channelValueOfSteps(values.values[k], channel)),
                  xOf(slice.samples[k + 1].t), yOf(channelValueOfSteps(values.values[k + 1], channel)),
                  radius, colour);
    }
    if (slice.samples.size() == 1 && !values.values.empty() && values.onEgg[0])
      canvas.disc(xOf(0.5), yOf(channelValueOfSteps(values.values[0], channel)), radius + 1, colour);
  };
  curve(slice.reference, kSliceReferenceColour, 1.5);
  curve(slice.right, kSliceRightColour, 1.0);
  curve(slice.left, kSliceLeftColour, 1.0);
  for (const SliceCrossing& c : slice.crossings)
    if (!c.silhouette) canvas.disc(xOf(c.t), yOf(channelValue(c.colour, channel)), 2.5, kSliceEdgeColour);
  // The legend: left, right, reference.
  const Rgb8 legend[3] = {kSliceLeftColour, kSliceRightColour, kSliceReferenceColour};
  for (int k = 0; k < 3; ++k) canvas.fill(18 + 22 * k, 18, 34 + 22 * k, 24, legend[k]);
  return image;
}

}  // namespace eggshade
