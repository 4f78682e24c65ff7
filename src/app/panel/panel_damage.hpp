// Where Dear ImGui's drawing of this frame differs from the last frame's: the panel is redrawn
// only there when the window keeps its pixels (docs/viewer.md "The viewer's frame").
#pragma once

#include <imgui.h>

#include <vector>

#include "core/damage.hpp"

namespace eggshade {

// One triangle as ImGui hands it to the GL: its corners (position, texture coordinate, colour)
// in framebuffer pixels, the scissor it is drawn with and its texture.
struct PanelTriangle {
  ImDrawVert corners[3];
  ImVec4 clip;  // x0, y0, x1, y1 in framebuffer pixels from the top-left
  ImTextureID texture;
  bool operator==(const PanelTriangle& o) const;
  bool operator!=(const PanelTriangle& o) const { return !(*this == o); }
  // The pixels it can touch: its corners' box, a pixel larger, within its scissor.
  PixelRect pixels() const;
};

// The frame's triangles in drawing order (every draw list, every command).
std::vector<PanelTriangle> panelTriangles(const ImDrawData& data);

// Adds to `damage` the pixels where drawing `after` can give another colour than drawing
// `before`: the triangles outside the common start and end of the two lists (the same triangles
// in the same order paint the same pixels), each changed pair alone where the lists have the
// same length.
void addPanelDamage(const std::vector<PanelTriangle>& before, const std::vector<PanelTriangle>& after,
                    Damage& damage);

// Keeps the last frame's triangles.
class PanelDamage {
 public:
  // This frame's draw data against the last one's; everything when there was none or the
  // display's size or scale changed, or a command draws by a callback.
  void compare(const ImDrawData& data, Damage& damage);
  // The next compare() damages everything (the window's pixels were lost).
  void forget() { known_ = false; }
  // Whether any of the last compared frame's triangles can touch `rect` (a pass of the panel's
  // triangles over a rectangle none of them reaches would draw nothing).
  bool touches(const PixelRect& rect) const;

 private:
  bool known_ = false;
  ImVec2 displaySize_{0, 0}, scale_{0, 0};
  std::vector<PanelTriangle> last_;
};

}  // namespace eggshade
