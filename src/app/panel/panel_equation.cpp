// The Your equation section (docs/equation.md): the GLSL editor of lightTerms() with its line
// numbers and the problems at their lines, Ctrl+Enter to compile, the sliders of the parameters
// the equation declares, and the comparison against the shipped equation.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <set>
#include <string>

#include "app/panel/panel_widgets.hpp"
#include "app/panel/viewer_panel.hpp"
#include "app/state/messages.hpp"
#include "core/equation.hpp"

namespace eggshade {
using namespace panel;
namespace {

// The editor shows at most this many lines; more scroll.
constexpr int kEditorLines = 18;

int lineOf(const std::string& text, int offset) {
  const auto end = text.begin() + std::clamp(offset, 0, static_cast<int>(text.size()));
  return static_cast<int>(std::count(text.begin(), end, '\n'));
}

}  // namespace

void ViewerPanel::equationEditor(ViewerState& state) {
  EquationEditor& editor = state.equation;
  const ImGuiStyle& style = ImGui::GetStyle();
  if (monospace_) ImGui::PushFont(monospace_);
  const float lineHeight = ImGui::GetTextLineHeight();
  const int lines = 1 + static_cast<int>(std::count(editor.draft.begin(), editor.draft.end(), '\n'));
  const float gutter = ImGui::CalcTextSize("000 ").x;
  // The text box is as tall as its text, inside a child that scrolls: the line numbers beside
  // it scroll with it (Dear ImGui's multiline box has no gutter of its own).
  const float boxHeight = (lines + 1) * lineHeight + style.FramePadding.y * 2;
  const float shown = std::min(boxHeight, kEditorLines * lineHeight + style.FramePadding.y * 2) + 2;
  // No horizontal scrolling of the child, which would take the numbers away: a long line scrolls
  // inside the text box, which follows its cursor.
  ImGui::BeginChild("equation editor", ImVec2(0, shown), true);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + gutter);
  if (equationFocus_) ImGui::SetKeyboardFocusHere();
  equationFocus_ = false;
  // Esc leaves the editor and keeps what was typed (Dear ImGui would put back the text from
  // before the edit: minutes of typing).
  const std::string before = editor.draft;
  const bool escape = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  int cursor = -1;
  const float width = ImGui::GetContentRegionAvail().x;
  const bool ctrlEnter = ImGui::InputTextMultiline(
      "##equation", &editor.draft, ImVec2(width, boxHeight),
      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackAlways,
      [](ImGuiInputTextCallbackData* data) {
        *static_cast<int*>(data->UserData) = data->CursorPos;
        return 0;
      },
      &cursor);
  const bool active = ImGui::IsItemActive();
  if (escape && editor.draft != before) editor.draft = before;
  if (ctrlEnter) {
    editor.compileRequested = true;
    equationFocus_ = true;  // Ctrl+Enter compiles and the typing goes on where it was
  }
  // The cursor's line kept in view as the child scrolls.
  if (active && cursor >= 0) {
    const float y = style.FramePadding.y + lineOf(editor.draft, cursor) * lineHeight;
    if (y < ImGui::GetScrollY()) ImGui::SetScrollY(y);
    if (y + lineHeight * 2 > ImGui::GetScrollY() + ImGui::GetWindowHeight())
      ImGui::SetScrollY(y + lineHeight * 2 - ImGui::GetWindowHeight());
  }
  std::set<int> wrong;
  for (const EquationProblem& problem : editor.problems) wrong.insert(problem.line);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float textLeft = origin.x + gutter, textWidth = width;
  for (int line = 1; line <= lines; ++line) {
    const ImVec2 at(origin.x, origin.y + style.FramePadding.y + (line - 1) * lineHeight);
    // Where each line of the text is, for the window tests' clicks (the first screenfuls).
    if (line <= 2 * kEditorLines)
      widgets_["equation.line." + std::to_string(line)] = {textLeft, at.y, textWidth, lineHeight};
    const std::string number = std::to_string(line);
    const ImU32 colour =
        ImGui::GetColorU32(wrong.count(line) ? kErrorColour : style.Colors[ImGuiCol_TextDisabled]);
    draw->AddText(ImVec2(at.x + gutter - style.ItemSpacing.x - ImGui::CalcTextSize(number.c_str()).x, at.y),
                  colour, number.c_str());
  }
  ImGui::EndChild();
  mark("equation.editor");
  if (monospace_) ImGui::PopFont();
}

void ViewerPanel::equationSection(ViewerState& state) {
  EquationEditor& editor = state.equation;
  UserEquation& equation = state.scene.equation;
  help(
      "The lighting equation per light: lightTerms() turns N, L, V, the light and the material into "
      "its ambient, diffuse and specular terms (docs/equation.md). Edit it and press Ctrl+Enter: it "
      "is compiled into the Gouraud, Phong, Flat and Analytic programs at once. Compiler errors show "
      "at their lines and the last good equation keeps drawing. A line `uniform float k; // slider "
      "0 1 0.5` gives k a slider.");
  const char* drawing = equation.empty() ? tr("drawing: the shipped equation")
                        : editor.suspended
                            ? tr("drawing: the shipped one (yours took too long; compile again)")
                            : tr("drawing: yours, in the single view and the side custom");
  ImGui::PushStyleColor(ImGuiCol_Text, equation.empty() || editor.suspended ? kNoticeColour : kOkColour);
  ImGui::TextWrapped("%s", drawing);
  ImGui::PopStyleColor();
  equationEditor(state);
  for (const EquationProblem& problem : editor.problems) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("%s", describe(problem).c_str());
    ImGui::PopStyleColor();
    mark("equation.problem." + std::to_string(problem.line));  // the window tests read the line
  }
  if (ImGui::Button(trId("Compile (Ctrl+Enter)").c_str())) editor.compileRequested = true;
  mark("equation.compile");
  sameLineIfFits(buttonWidth(tr("Compare with the shipped")));
  if (ImGui::Button(trId("Compare with the shipped").c_str())) {
    ComparisonOptions& c = state.view.comparison;
    c.layout = Layout::Side;
    c.left = ComparisonSide(SideShading::Phong);
    c.right = ComparisonSide(SideShading::Custom);
    if (equation.empty()) editor.compileRequested = true;
  }
  mark("equation.compare");
  if (!equation.empty()) {
    if (ImGui::Button(trId("Back to the shipped equation").c_str())) {
      equation = {};
      state.nameChange(tr("the shipped equation"));
    }
    mark("equation.shipped");
  }
  if (editor.draft != editor.shipped) {
    sameLineIfFits(buttonWidth(tr("Start from the shipped text")));
    if (ImGui::Button(trId("Start from the shipped text").c_str())) editor.draft = editor.shipped;
    mark("equation.start");
  }
  // The parameters the drawn equation declares, each a slider of the scene's value.
  for (const EquationParameter& p : checkEquation(equation.source).parameters) {
    double value = parameterValue(equation, p);
    const std::string allowed = "a number " + formatted("%g", p.min) + " to " + formatted("%g", p.max);
    const NumberRule rule{p.min, p.max, false, allowed.c_str()};
    if (slider(p.name.c_str(), "equation.parameters." + p.name, value, p.min, p.max, "%.3f", rule)) {
      equation.values[p.name] = value;
      state.nameChange(p.name);
    }
    mark("equation.parameter." + p.name);
  }
}

}  // namespace eggshade
