// The Dear ImGui panel: edits the one Scene and the view options of a ViewerState live, and asks
// the state and the document's commands (app/file_actions.hpp) for the rest; it holds no GL
// object. Its sections are one table (sections(), viewer_panel.cpp), drawn by functions in
// viewer_panel.cpp (shading, material, camera, stats), panel_comparison.cpp, panel_lights.cpp,
// panel_probe.cpp and panel_scene.cpp; its menu bar is panel_menu.cpp, the unsaved-changes
// dialog panel_dialogs.cpp, the file browser panel_files.cpp, the export dialog panel_export.cpp
// and the toasts panel_toasts.cpp.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/panel/field_focus.hpp"
#include "app/state/animation_export.hpp"
#include "app/state/error_measurement.hpp"
#include "app/state/file_actions.hpp"
#include "app/state/file_browser.hpp"
#include "app/state/layout_log.hpp"
#include "app/state/probe_display.hpp"
#include "app/state/slice_display.hpp"
#include "app/state/viewer_state.hpp"

struct ImFont;

namespace eggshade {

// What the panel's Stats and Shaders sections show; filled by the loop.
struct PanelStats {
  double frameMs = 0;  // CPU time of the last drawn frame, input to swap
  std::size_t triangles = 0;
  std::string glRenderer, glVersion;
  int framebufferWidth = 0, framebufferHeight = 0;
  int samples = 0;  // MSAA of the scene's offscreen target, 0: off
  bool debugContext = false;
  std::string shaderDirectory;                // --shaders DIR (watched), empty: the embedded shaders
  std::string shaderLog;                      // the last failed reload's compiler log; empty once it compiles
  std::string font;                           // the panel's font file, or the built-in font
  std::optional<DifferenceStats> difference;  // of the difference view, when it is shown
};

class ViewerPanel {
 public:
  // The windows whose places and sizes imgui.ini keeps (the panel, "eggshade", and the Probe
  // window); the others are NoSavedSettings, and any other name in the file is dropped.
  inline static const std::vector<std::string> kSavedWindows = {"eggshade", "Probe"};
  // `uiScale`: the monitor's content scale, for the panel's first size. `errorCurve`: the
  // measurement the Comparison section starts and plots. `files`: what opening and saving a
  // scene file mean where the viewer runs (the desktop's files, the page's).
  // `animationExport`: the export File > Export animation starts and the loop draws.
  ViewerPanel(float uiScale, ErrorMeasurement& errorCurve, FileActions& files,
              AnimationExportJob& animationExport)
      : uiScale_(uiScale), errorCurve_(errorCurve), files_(files), animationExport_(animationExport) {}
  // A new UI scale (Ctrl+= / Ctrl+-): the panel and the Probe window are resized to match.
  void setUiScale(float uiScale);
  // The font for logs and columns of numbers (it changes with the UI scale).
  void setMonospaceFont(ImFont* font) { monospace_ = font; }

  // Builds this frame's panel (between ImGui::NewFrame and Render). The file commands asked for
  // (app/file_actions.hpp) are carried out here; their outcome shows in the panel.
  void build(ViewerState& state, const PanelStats& stats, const ProbeDisplay& probe,
             const SliceDisplay& slice);
  // Whether a popup, menu or the file browser is open (the unsaved-changes dialog aside, which
  // the state answers): Esc then closes the innermost one, and the scene ignores the keys.
  bool popupOpen() const;
  // Esc with a popup open: closes the innermost one (the file browser as its Cancel does).
  void closeInnermostPopup(ViewerState& state);
  // This frame's input (after ImGui::NewFrame): Esc to the innermost popup, the rest to the state
  // unless the panel has the keyboard or the mouse. `markerAt(x, y)`: the light whose marker is
  // at window point (x, y), −1 for none (a left press there grabs it).
  void handleInput(ViewerState& state, const std::vector<InputEvent>& events,
                   const std::function<int(double, double)>& markerAt);
  // Where the last frame drew what the window tests click, by name ("menu.file", "recent.0",
  // "dialog.discard"...), and how far each window's content reached past its right edge.
  const std::map<std::string, ScreenRect>& widgets() const { return widgets_; }
  const std::map<std::string, double>& overflow() const { return overflow_; }
  const std::optional<ScreenRect>& dialogRect() const { return dialogRect_; }
  // The panel's scale now (content scale times UI scale), for what is drawn over the scene.
  float uiScale() const { return uiScale_; }
  // A screenshot's outcome, shown in the Scene section.
  void setScreenshotResult(std::string text, bool failed);
  // Called when the recent-files list changed (to persist it).
  bool takeRecentChanged() { return std::exchange(recentChanged_, false); }
  // The outcome of the last Open, Save or screenshot: part of what the panel shows.
  const std::string& fileMessage() const { return fileMessage_; }
  // Where the panel and the Probe window were drawn in the last frame built (window
  // coordinates); empty when not drawn.
  const std::optional<ScreenRect>& panelRect() const { return panelRect_; }
  const std::optional<ScreenRect>& probeWindowRect() const { return probeRect_; }

 private:
  // What a section is drawn from in this frame.
  struct PanelFrame {
    ViewerState& state;
    const PanelStats& stats;
    const ProbeDisplay& probe;
    bool focusPath;  // O: the Scene section opens with its path field focused
  };
  // The panel's sections, in the order drawn: the one list of them (build() draws it, View >
  // Expand all opens it). A new section is a row here and its function.
  struct Section {
    const char* title;  // English; its header's id is "###title" in every language (trId)
    void (*body)(ViewerPanel& panel, const PanelFrame& frame);
    bool (*startsOpen)(const PanelFrame& frame);  // open the first time (ImGui keeps it after)
    bool (*shown)(const PanelFrame& frame);       // nullptr: always
    bool (*opensNow)(const PanelFrame& frame);    // nullptr: never forced open
  };
  static const std::vector<Section>& sections();
  void shadingSection(ViewerState& state);
  void shadersSection(const PanelStats& stats);
  void probeSection(ViewerState& state, const ProbeDisplay& probe);
  void probeWindow(ViewerState& state, const ProbeDisplay& probe);
  void probeDetails(ViewerState& state, const ProbeDisplay& probe);
  // panel_lobe.cpp: the lobe's light chooser and its plots.
  void lobeLightChooser(ViewerState& state, const ProbeDisplay& probe);
  void lobePlots(ViewerState& state, const ProbeDisplay& probe);
  void sliceWindow(ViewerState& state, const SliceDisplay& slice);  // panel_slice.cpp
  void comparisonSection(ViewerState& state, const PanelStats& stats);
  void errorCurveSection(ViewerState& state);
  void lessonsSection(ViewerState& state);
  void materialSection(ViewerState& state);
  void lightsSection(ViewerState& state);
  void lightEditor(ViewerState& state, int index);
  void cameraSection(ViewerState& state);
  void equationSection(ViewerState& state);  // panel_equation.cpp
  void equationEditor(ViewerState& state);
  void sceneSection(const PanelFrame& frame);
  void statsSection(const PanelStats& stats);
  void controlsSection();
  void showFileOutcome(const FileOutcome& outcome);
  void openScene(ViewerState& state, const std::string& path);
  void saveScene(ViewerState& state, const std::string& path, ViewerState::SaveTarget target);
  // panel_files.cpp: the state's file requests (Ctrl+S, Ctrl+O, a dropped file...) and the browser.
  void fileRequests(ViewerState& state);
  void fileBrowser(ViewerState& state);
  void recentMenu(ViewerState& state);
  // panel_export.cpp: File > Export animation's dialog; its file is named in the browser.
  void openExportDialog();
  void chooseExportFile();
  void closeExportDialog();
  void exportDialog(ViewerState& state);
  // panel_menu.cpp, panel_dialogs.cpp, panel_toasts.cpp.
  void menuBar(ViewerState& state);
  // The items of menu `menu` from the controls table (app/state/controls.hpp), each with its shortcut.
  void menuItems(ViewerState& state, Menu menu);
  // Whether the command `action` is offered where the viewer runs (a menu item, a key in the
  // Controls section): the page has no recent files, no typed paths and no Quit (FileActions).
  bool offered(Action action) const;
  void menuItem(ViewerState& state, const Control& control);
  void unsavedDialog(ViewerState& state);
  void toasts(const ViewerState& state);
  void lightRigCombo(ViewerState& state);
  // Sets every section of the panel open (or closed) in the next frame: View > Expand all.
  void openAllSections(bool open);
  void scrollByDrag();  // the sheet's: docs/browser.md "Phones and touch"
  // Records where the last item was drawn under `name` (widgets()).
  void mark(const std::string& name);
  // Records where the next item, `width` wide and a frame high, will be drawn (a combo: once open,
  // its popup is the last item).
  void markNext(const std::string& name, float width);
  // After the panel (shown or hidden): the dialogs, the browser, the toasts, the keyboard focus.
  void endFrame(ViewerState& state);

  float uiScale_;
  ErrorMeasurement& errorCurve_;
  FileActions& files_;
  bool scrollToErrorPlot_ = false;  // "error against N" pressed: the panel follows its progress and plot
  std::string path_;                // the Scene section's path field
  bool pathInitialised_ = false;
  std::string fileMessage_;
  bool fileFailed_ = false;
  bool showFileMessage_ = false;
  bool recentChanged_ = false;
  std::vector<std::filesystem::path> examples_;  // listed when the Examples combo opens
  std::optional<ScreenRect> panelRect_, probeRect_, dialogRect_;
  std::map<std::string, ScreenRect> widgets_;
  std::map<std::string, double> overflow_;
  float resizeBy_ = 1;  // the UI scale changed by this factor: the windows follow once
  float lastPanelWidth_ = 0;
  bool wasSheet_ = false;  // the last frame's panel was a phone's sheet (ViewerState::PanelMode)
  // The lesson and the file the widgets' refusals were said about: a new scene drops them.
  int refusalsLesson_ = -1;
  std::string refusalsPath_;
  std::string attenuationRefusal_;  // the Lights section's (three coefficients at once)
  std::optional<ScreenRect> lastProbeRect_;
  std::optional<bool> openSections_;
  ImFont* monospace_ = nullptr;
  bool equationFocus_ = false;  // Ctrl+Enter compiled: the editor takes the keyboard back
  FileBrowser browser_;
  bool browserOpen_ = false;
  panel::FieldFocus browserFocus_;  // the name field, when the browser opens or refuses a name
  bool browserScroll_ = false;      // a key moved the selection: scroll it into view
  bool browserSelectName_ = false;  // a name was refused: selected whole when the field is active
  std::string lastBrowserFolder_;   // where the browser was last used: it reopens there
  ViewerState::SaveTarget browserSaves_ = ViewerState::SaveTarget::UserScene;  // what its Save writes
  std::string browserError_, overwrite_;  // overwrite_: the file a Save would replace, awaiting "Replace"
  AnimationExportJob& animationExport_;
  AnimationExportSettings exportSettings_;  // the dialog's choices, kept between its openings
  bool exportOpen_ = false;                 // the dialog is shown (not while the browser names its file)
  std::string exportError_;                 // why Export was refused, under its buttons
};

}  // namespace eggshade
