// User text in the panel (file names, paths): drawn as it is, never read as ImGui's label syntax
// (`##` hides the rest of a label, `###` replaces its ID), and on one line where a wrap would move
// the widgets below it.
#include <imgui.h>
#include <imgui_internal.h>  // the line's text baseline, where Selectable draws its label

#include <string>

#include "app/panel/panel_widgets.hpp"

namespace eggshade::panel {

bool plainSelectable(const std::string& text, bool selected, ImGuiSelectableFlags flags) {
  // The Selectable has an ID of its own (under the caller's PushID) and no label; the text is
  // drawn where the label would be, whole.
  const ImVec2 at(ImGui::GetCursorScreenPos().x,
                  ImGui::GetCursorScreenPos().y + ImGui::GetCurrentWindow()->DC.CurrLineTextBaseOffset);
  const ImVec2 size = ImGui::CalcTextSize(text.data(), text.data() + text.size(), false);
  const bool chosen = ImGui::Selectable("##text", selected, flags, ImVec2(size.x, 0));
  const bool disabled = (flags & ImGuiSelectableFlags_Disabled) != 0;
  if (ImGui::IsItemVisible())
    ImGui::GetWindowDrawList()->AddText(at,
                                        ImGui::GetColorU32(disabled ? ImGuiCol_TextDisabled : ImGuiCol_Text),
                                        text.data(), text.data() + text.size());
  return chosen;
}

std::string middleCut(const std::string& text, float width) {
  const auto fits = [&](const std::string& s) {
    return ImGui::CalcTextSize(s.data(), s.data() + s.size(), false).x <= width;
  };
  if (fits(text)) return text;
  // The start and the end (a path's root and its file name) stay; the longest cut that fits.
  std::size_t keep = 0, lo = 0, hi = text.size();
  while (lo <= hi) {
    const std::size_t mid = (lo + hi) / 2;
    const std::string candidate =
        text.substr(0, mid / 2) + "..." + text.substr(text.size() - (mid - mid / 2));
    if (fits(candidate)) {
      keep = mid;
      lo = mid + 1;
    } else if (mid == 0) {
      break;
    } else {
      hi = mid - 1;
    }
  }
  // A cut inside a UTF-8 sequence would show a replacement glyph: move it to a character's start.
  std::size_t head = keep / 2, tail = text.size() - (keep - keep / 2);
  while (head > 0 && (static_cast<unsigned char>(text[head]) & 0xC0) == 0x80) --head;
  while (tail < text.size() && (static_cast<unsigned char>(text[tail]) & 0xC0) == 0x80) ++tail;
  return text.substr(0, head) + "..." + text.substr(tail);
}

void oneLineText(const std::string& text) {
  const std::string shown = middleCut(text, ImGui::GetContentRegionAvail().x);
  ImGui::TextUnformatted(shown.data(), shown.data() + shown.size());
  if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

}  // namespace eggshade::panel
