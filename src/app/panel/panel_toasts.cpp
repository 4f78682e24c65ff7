// The toasts, drawn in the window's bottom-right corner over everything (dialogs included) and
// never taking the mouse: the newest at the bottom, each with a bar in its kind's colour.
#include <imgui.h>

#include <algorithm>

#include "app/panel/viewer_panel.hpp"

namespace eggshade {

void ViewerPanel::toasts(const ViewerState& state) {
  const std::vector<Toasts::Toast>& shown = state.toasts.shown();
  if (shown.empty()) return;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  const float pad = 8 * uiScale_, margin = 12 * uiScale_, bar = 4 * uiScale_, gap = 6 * uiScale_;
  const float wrap =
      std::max(ImGui::GetFontSize() * 10, std::min(viewport->WorkSize.x * 0.45f, ImGui::GetFontSize() * 34));
  float bottom = viewport->WorkPos.y + viewport->WorkSize.y - margin;
  int k = static_cast<int>(shown.size());
  for (auto it = shown.rbegin(); it != shown.rend(); ++it) {
    const ImVec2 text = ImGui::CalcTextSize(it->text.c_str(), nullptr, false, wrap);
    const ImVec2 size(text.x + 2 * pad + bar, text.y + 2 * pad);
    const ImVec2 lo(viewport->WorkPos.x + viewport->WorkSize.x - margin - size.x, bottom - size.y);
    const ImVec2 hi(lo.x + size.x, bottom);
    const ImU32 accent = it->kind == ToastKind::Error     ? IM_COL32(235, 90, 80, 255)
                         : it->kind == ToastKind::Success ? IM_COL32(110, 210, 110, 255)
                                                          : IM_COL32(120, 160, 235, 255);
    draw->AddRectFilled(lo, hi, IM_COL32(32, 34, 42, 240), 4 * uiScale_);
    draw->AddRectFilled(lo, ImVec2(lo.x + bar, hi.y), accent, 4 * uiScale_, ImDrawFlags_RoundCornersLeft);
    draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(lo.x + bar + pad, lo.y + pad),
                  IM_COL32(235, 235, 240, 255), it->text.c_str(), nullptr, wrap);
    widgets_["toast." + std::to_string(--k)] = {lo.x, lo.y, size.x, size.y};
    bottom = lo.y - gap;
  }
}

}  // namespace eggshade
