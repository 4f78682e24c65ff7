// PanelDamage: Dear ImGui's draw lists flattened to triangles and compared with the last frame's.
#include "app/panel/panel_damage.hpp"

#include <algorithm>
#include <cmath>

namespace eggshade {
namespace {

bool sameVertex(const ImDrawVert& a, const ImDrawVert& b) {
  return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.col == b.col;
}

bool hasCallback(const ImDrawData& data) {
  for (int l = 0; l < data.CmdListsCount; ++l)
    for (const ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer)
      if (cmd.UserCallback) return true;
  return false;
}

}  // namespace

bool PanelTriangle::operator==(const PanelTriangle& o) const {
  return sameVertex(corners[0], o.corners[0]) && sameVertex(corners[1], o.corners[1]) &&
         sameVertex(corners[2], o.corners[2]) && clip.x == o.clip.x && clip.y == o.clip.y &&
         clip.z == o.clip.z && clip.w == o.clip.w && texture == o.texture;
}

PixelRect PanelTriangle::pixels() const {
  float x0 = corners[0].pos.x, y0 = corners[0].pos.y, x1 = x0, y1 = y0;
  for (const ImDrawVert& v : corners) {
    x0 = std::min(x0, v.pos.x), y0 = std::min(y0, v.pos.y);
    x1 = std::max(x1, v.pos.x), y1 = std::max(y1, v.pos.y);
  }
  // The scissor as the GL backend sets it (it truncates), the corners' box rounded outwards.
  x0 = std::max(x0 - 1, std::floor(clip.x)), y0 = std::max(y0 - 1, std::floor(clip.y));
  x1 = std::min(x1 + 1, std::ceil(clip.z)), y1 = std::min(y1 + 1, std::ceil(clip.w));
  if (!(x1 > x0 && y1 > y0)) return {};
  const int ix0 = static_cast<int>(std::floor(x0)), iy0 = static_cast<int>(std::floor(y0));
  return {ix0, iy0, static_cast<int>(std::ceil(x1)) - ix0, static_cast<int>(std::ceil(y1)) - iy0};
}

std::vector<PanelTriangle> panelTriangles(const ImDrawData& data) {
  std::vector<PanelTriangle> out;
  out.reserve(static_cast<std::size_t>(data.TotalIdxCount / 3));
  const ImVec2 off = data.DisplayPos, scale = data.FramebufferScale;
  const auto toPixels = [&](ImVec2 p) { return ImVec2((p.x - off.x) * scale.x, (p.y - off.y) * scale.y); };
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList& list = *data.CmdLists[l];
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      PanelTriangle t{};
      const ImVec2 c0 = toPixels(ImVec2(cmd.ClipRect.x, cmd.ClipRect.y));
      const ImVec2 c1 = toPixels(ImVec2(cmd.ClipRect.z, cmd.ClipRect.w));
      t.clip = ImVec4(c0.x, c0.y, c1.x, c1.y);
      t.texture = cmd.TextureId;
      for (unsigned k = 0; k + 2 < cmd.ElemCount; k += 3) {
        for (int c = 0; c < 3; ++c) {
          t.corners[c] = list.VtxBuffer[static_cast<int>(
              cmd.VtxOffset + list.IdxBuffer[static_cast<int>(cmd.IdxOffset + k + c)])];
          t.corners[c].pos = toPixels(t.corners[c].pos);
        }
        out.push_back(t);
      }
    }
  }
  return out;
}

void addPanelDamage(const std::vector<PanelTriangle>& before, const std::vector<PanelTriangle>& after,
                    Damage& damage) {
  const std::size_t shorter = std::min(before.size(), after.size());
  std::size_t head = 0;
  while (head < shorter && before[head] == after[head]) ++head;
  std::size_t tail = 0;
  while (tail < shorter - head && before[before.size() - 1 - tail] == after[after.size() - 1 - tail]) ++tail;
  const std::size_t beforeEnd = before.size() - tail, afterEnd = after.size() - tail;
  if (beforeEnd - head == afterEnd - head) {
    // The same count between: each pair that differs (a hover's colour, a number's digits).
    for (std::size_t k = head; k < beforeEnd; ++k)
      if (before[k] != after[k]) {
        damage.add(before[k].pixels());
        damage.add(after[k].pixels());
      }
    return;
  }
  for (std::size_t k = head; k < beforeEnd; ++k) damage.add(before[k].pixels());
  for (std::size_t k = head; k < afterEnd; ++k) damage.add(after[k].pixels());
}

bool PanelDamage::touches(const PixelRect& rect) const {
  for (const PanelTriangle& t : last_)
    if (!intersect(t.pixels(), rect).empty()) return true;
  return false;
}

void PanelDamage::compare(const ImDrawData& data, Damage& damage) {
  std::vector<PanelTriangle> now = panelTriangles(data);
  const bool sameDisplay = data.DisplaySize.x == displaySize_.x && data.DisplaySize.y == displaySize_.y &&
                           data.FramebufferScale.x == scale_.x && data.FramebufferScale.y == scale_.y;
  if (!known_ || !sameDisplay || hasCallback(data))
    damage.addAll();
  else
    addPanelDamage(last_, now, damage);
  last_ = std::move(now);
  displaySize_ = data.DisplaySize, scale_ = data.FramebufferScale;
  known_ = true;
}

}  // namespace eggshade
