// The panel's menu bar (File, Edit, View: every command with its shortcut, so they can be found
// without the docs), the UI scale's effect on the windows, and the names of what was drawn
// where (for the window tests).
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/controls.hpp"
#include "app/state/messages.hpp"

namespace eggshade {

using namespace panel;

namespace {

// The menu bar's menus: their items are the controls table's (app/state/controls.hpp).
struct MenuTitle {
  Menu menu;
  const char* title;  // English (tr)
  const char* name;   // the layout log's widget name
};
constexpr MenuTitle kMenus[] = {
    {Menu::File, "File", "menu.file"}, {Menu::Edit, "Edit", "menu.edit"}, {Menu::View, "View", "menu.view"}};
// Where a menu's groups begin.
constexpr Action kSeparatedBefore[] = {Action::Save,        Action::Screenshot,  Action::Quit,
                                       Action::ResetCamera, Action::SideBySide,  Action::Wireframe,
                                       Action::SelectLight, Action::Panel,       Action::Bigger,
                                       Action::ExpandAll,   Action::Presentation};

// "Expand all sections" → "expand_all_sections", "Open..." → "open": the layout log's names.
std::string markName(const char* label) {
  std::string name;
  for (const char* p = label; *p; ++p) {
    if (*p == ' ')
      name += '_';
    else if (std::isalnum(static_cast<unsigned char>(*p)))
      name += char(std::tolower(static_cast<unsigned char>(*p)));
  }
  return name;
}

// Where the next menu item will be drawn (a submenu's item: BeginMenu makes its popup the last
// item when it is open).
ScreenRect nextMenuItem() {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  return {at.x, at.y, ImGui::GetContentRegionAvail().x, ImGui::GetFrameHeight()};
}

// Where the menu title `label` is about to be drawn in the menu bar: BeginMenu makes a popup
// window the last item when it is open, so the rectangle is taken before.
ScreenRect nextMenuTitle(const char* label) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImGuiStyle& style = ImGui::GetStyle();
  return {at.x, at.y, ImGui::CalcTextSize(label).x + style.ItemSpacing.x * 2, ImGui::GetFrameHeight()};
}

}  // namespace

void ViewerPanel::mark(const std::string& name) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  widgets_[name] = {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

void ViewerPanel::markNext(const std::string& name, float width) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  widgets_[name] = {at.x, at.y, width, ImGui::GetFrameHeight()};
}

void ViewerPanel::setUiScale(float uiScale) {
  resizeBy_ = uiScale / uiScale_;
  uiScale_ = uiScale;
}

void ViewerPanel::openAllSections(bool open) {
  ImGuiStorage* storage = ImGui::GetStateStorage();
  // A header's open state is kept under its id, "###Shading" whatever the language (trId).
  for (const Section& section : sections())
    storage->SetInt(ImGui::GetID(trId(section.title).c_str()), open ? 1 : 0);
  for (int i = 0; i < kMaxLights; ++i) {
    ImGui::PushID(i);
    storage->SetInt(ImGui::GetID("light"), open ? 1 : 0);
    ImGui::PopID();
  }
  openSections_.reset();
}

void ViewerPanel::menuItem(ViewerState& state, const Control& c) {
  const std::string name = std::string("menu.") + markName(c.label);
  const int lights = static_cast<int>(state.scene.lights.size());
  switch (c.command) {
    case Action::OpenRecent: {
      const ScreenRect at = nextMenuItem();
      if (ImGui::BeginMenu(tr(c.label), !state.recentFiles().empty())) {
        recentMenu(state);
        ImGui::EndMenu();
      }
      widgets_[name] = at;
      return;
    }
    case Action::SelectLight:
    case Action::SoloLight: {
      // One item a light: "Light 2 (red)  2" or "Shift+2".
      if (!ImGui::BeginMenu(tr(c.label), lights > 0)) return;
      const bool solo = c.command == Action::SoloLight;
      for (int i = 0; i < lights; ++i) {
        char label[64];
        std::snprintf(label, sizeof label, tr("light %d"), i + 1);
        const std::string keys = keyText(c.keys[0], i + 1);  // "2", "Shift+2"
        const bool on = solo ? state.view.solo == i : state.selectedLight() == i;
        if (ImGui::MenuItem(label, keys.c_str(), on)) state.run(c.command, i);
      }
      ImGui::EndMenu();
      return;
    }
    case Action::Undo:
    case Action::Redo: {
      // "Undo light 1": the menu names the step.
      const UndoHistory& h = state.history();
      const bool undo = c.command == Action::Undo, can = undo ? h.canUndo() : h.canRedo();
      const std::string label = can ? std::string(tr(c.label)) + " " + (undo ? h.undoName() : h.redoName())
                                    : std::string(tr(c.label));
      if (ImGui::MenuItem(label.c_str(), inputText(c).c_str(), false, can)) state.run(c.command);
      break;
    }
    case Action::ExpandAll:
    case Action::CollapseAll:
      if (ImGui::MenuItem(tr(c.label), nullptr)) openSections_ = c.command == Action::ExpandAll;
      break;
    case Action::ExportAnimation:
      if (ImGui::MenuItem(tr(c.label), nullptr)) openExportDialog();
      break;
    default: {
      const std::optional<bool> on = state.isOn(c.command);
      const std::string keys = inputText(c);
      if (ImGui::MenuItem(tr(c.label), keys.empty() ? nullptr : keys.c_str(), on.value_or(false)))
        state.run(c.command);
    }
  }
  mark(name);
}

bool ViewerPanel::offered(Action action) const {
  if (action == Action::OpenRecent || action == Action::FocusPath) return files_.paths();
  if (action == Action::Quit) return files_.quits();
  return true;
}

void ViewerPanel::menuItems(ViewerState& state, Menu menu) {
  for (const Control& c : kControls) {
    if (c.menu != menu || !c.label || !offered(c.command)) continue;
    if (std::find(std::begin(kSeparatedBefore), std::end(kSeparatedBefore), c.command) !=
        std::end(kSeparatedBefore))
      ImGui::Separator();
    if (c.command == Action::Bigger) {
      char scale[48];
      std::snprintf(scale, sizeof scale, tr("UI scale: %d %%"),
                    static_cast<int>(std::lround(uiScale_ * 100)));
      ImGui::TextDisabled("%s", scale);
    }
    menuItem(state, c);
  }
}

void ViewerPanel::menuBar(ViewerState& state) {
  if (!ImGui::BeginMenuBar()) return;
  for (const auto& [menu, title, name] : kMenus) {
    const ScreenRect at = nextMenuTitle(tr(title));
    if (ImGui::BeginMenu(tr(title))) {
      // The open menu's own window: the tests check that nothing shows through it.
      widgets_[std::string(name) + ".popup"] = currentWindowRect();
      menuItems(state, menu);
      if (menu == Menu::View) {
        ImGui::Separator();
        if (ImGui::BeginMenu(tr("Language"))) {
          for (const LanguageInfo& l : kLanguages)
            if (ImGui::MenuItem(l.name, nullptr, state.view.language == l.language))
              setLanguage(state.view.language = l.language);
          ImGui::EndMenu();
        }
        mark("menu.language");
      }
      ImGui::EndMenu();
    }
    widgets_[name] = at;
  }
  ImGui::EndMenuBar();
}

}  // namespace eggshade
