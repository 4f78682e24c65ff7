// Dear ImGui's test-engine hooks (imgui_internal.h, "Test Engine specific hooks"): ItemAdd gives
// each widget's rectangle by id, ItemInfo its label and state; both arrive while a frame is built.
#include "platform/imgui_items.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <vector>

namespace eggshade {
namespace {

struct Item {
  std::string label, window;
  ImRect rect;
  bool visible = false;
  ImGuiItemStatusFlags flags = 0;
};

struct Collected {
  std::unordered_map<ImGuiID, ImRect> rects;  // this frame's, from ItemAdd
  std::vector<Item> items;                    // this frame's labelled widgets
};

Collected& collected() {
  static Collected c;
  return c;
}

// Each frame starts from nothing (a frame without the panel has no widgets).
void newFrame(ImGuiContext*, ImGuiContextHook*) {
  collected().items.clear();
  collected().rects.clear();
}

}  // namespace

void collectImGuiItems() {
  ImGuiContext* context = ImGui::GetCurrentContext();
  context->TestEngineHookItems = true;
  ImGuiContextHook hook;
  hook.Type = ImGuiContextHookType_NewFramePre;
  hook.Callback = &newFrame;
  ImGui::AddContextHook(context, &hook);
}

nlohmann::ordered_json imGuiItemsJson() {
  // Called between frames: the frame last built is complete.
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Item& item : collected().items)
    out.push_back({{"label", item.label},
                   {"window", item.window},
                   {"x", item.rect.Min.x},
                   {"y", item.rect.Min.y},
                   {"width", item.rect.GetWidth()},
                   {"height", item.rect.GetHeight()},
                   {"visible", item.visible},
                   {"checked", (item.flags & ImGuiItemStatusFlags_Checked) != 0},
                   {"open", (item.flags & ImGuiItemStatusFlags_Opened) != 0}});
  return out;
}

}  // namespace eggshade

// The hooks Dear ImGui calls when compiled with IMGUI_ENABLE_TEST_ENGINE.
void ImGuiTestEngineHook_ItemAdd(ImGuiContext*, const ImRect& bb, ImGuiID id) {
  eggshade::collected().rects[id] = bb;
}

void ImGuiTestEngineHook_ItemInfo(ImGuiContext* context, ImGuiID id, const char* label,
                                  ImGuiItemStatusFlags flags) {
  eggshade::Collected& c = eggshade::collected();
  const auto rect = c.rects.find(id);
  if (!label || rect == c.rects.end()) return;
  eggshade::Item item;
  item.label =
      std::string(label, ImGui::FindRenderedTextEnd(label));  // "Cieniowanie###Shading": the shown part
  const ImGuiWindow* window = context->CurrentWindow;
  item.window = window ? window->Name : "";
  item.rect = rect->second;
  // Visible: all of its height and its left end inside the window (a wide button whose label is
  // cut at the window's right edge still shows, and is clicked, at its left).
  if (window) {
    const ImRect& clip = window->ClipRect;
    ImRect shown = rect->second;
    shown.Max.x = std::max(shown.Min.x, std::min(shown.Max.x, clip.Max.x));
    item.visible = clip.Contains(shown) && shown.Min.x < clip.Max.x;
  }
  item.flags = flags;
  c.items.push_back(std::move(item));
}

void ImGuiTestEngineHook_Log(ImGuiContext*, const char*, ...) {}

const char* ImGuiTestEngine_FindItemDebugLabel(ImGuiContext*, ImGuiID) { return nullptr; }
