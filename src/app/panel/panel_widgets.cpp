// Widgets over doubles with the scene's rules: the text entry committed on Enter, rounding of
// dragged values to what is shown, and layout helpers.
#include "app/panel/panel_widgets.hpp"

#include <imgui_internal.h>  // the window's content extent (contentOverflow), the rendered label
#include <imgui_stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>

#include "app/state/messages.hpp"
#include "app/state/viewer_state.hpp"
#include "core/egg.hpp"

namespace eggshade::panel {
namespace {

// The one text entry being typed into (ImGui has one keyboard focus): its text lives here until
// Enter commits it.
struct Typing {
  ImGuiID id = 0;
  std::string text;
  int startFrame = 0;
  bool focus = false;  // give it the keyboard focus when it is next drawn
};
Typing typing;

// The last refused value: its message stays under its widget until a value is committed again.
struct Refusal {
  ImGuiID id = 0;
  std::string message;
};
Refusal refusal;

std::map<std::string, ScreenRect>* recorded = nullptr;

void record(const std::string& name) {
  if (!recorded) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  (*recorded)[name] = {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

// The number of decimals a printf format shows ("%.1f°" → 1, "%d" → 0).
int decimalsOf(const char* format) {
  const char* dot = std::strstr(format, "%.");
  return dot ? std::atoi(dot + 2) : 0;
}

// What follows the conversion in a format ("%.1f°" → "°"): a unit the entry may carry.
std::string suffixOf(const char* format) {
  const char* p = std::strchr(format, '%');
  if (!p) return {};
  ++p;
  while (*p && !std::strchr("dfgeiu", *p)) ++p;
  return *p ? std::string(p + 1) : std::string();
}

std::string formatted(const char* format, double value) {
  char text[64];
  if (decimalsOf(format) == 0 && std::strstr(format, "%d"))
    std::snprintf(text, sizeof text, format, static_cast<int>(std::lround(value)));
  else
    std::snprintf(text, sizeof text, format, value + 0.0);
  return text;
}

std::string trimmed(std::string text, const std::string& suffix) {
  auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && space(text.back())) text.pop_back();
  if (!suffix.empty() && text.size() >= suffix.size() &&
      text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0)
    text.resize(text.size() - suffix.size());
  while (!text.empty() && space(text.back())) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && space(text[start])) ++start;
  return text.substr(start);
}

// The whole text as one finite decimal number, exactly as strtod reads it; nullopt otherwise.
std::optional<double> parseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  for (char c : text)
    if (!std::strchr("0123456789+-.eE", c)) return std::nullopt;  // no hex, inf, nan or operators
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string visibleLabel(const char* label) { return std::string(label, ImGui::FindRenderedTextEnd(label)); }

void startTyping(ImGuiID id, std::string text) {
  typing = {id, std::move(text), ImGui::GetFrameCount(), true};
}

// The text entry of widget `id`, `width` wide, showing `shown` until it is typed into. Returns
// the text on Enter; leaving it otherwise (Esc, a click elsewhere, Tab) changes nothing.
std::optional<std::string> entry(const char* label, const std::string& shown, float width,
                                 ImGuiInputTextFlags chars, const std::string& note = {}) {
  const ImGuiID id = ImGui::GetID(label);
  const bool mine = typing.id == id;
  if (mine && typing.focus) {
    ImGui::SetKeyboardFocusHere();
    typing.focus = false;
  }
  std::string scratch = shown;
  std::string& text = mine ? typing.text : scratch;
  ImGui::SetNextItemWidth(width);
  const bool enter = ImGui::InputText(
      label, &text, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll | chars);
  const bool active = ImGui::IsItemActive();
  if (ImGui::IsItemHovered() && !active)
    ImGui::SetTooltip("%s%s", note.c_str(), tr("click to type a value; Enter applies it, Esc cancels"));
  if (enter) {
    std::string committed = text;
    typing = {};
    return committed;
  }
  if (active && !mine)
    typing = {id, text, ImGui::GetFrameCount(), false};
  else if (!active && mine && ImGui::GetFrameCount() > typing.startFrame + 2)
    typing = {};  // left without Enter: nothing changes
  return std::nullopt;
}

// Checks a committed text against `rule`; the refusal is shown under the widget.
bool commitTyped(ImGuiID id, const std::string& field, const std::string& typed, const char* format,
                 const NumberRule& rule, double& value) {
  const std::string text = trimmed(typed, suffixOf(format));
  std::optional<double> number = parseNumber(text);
  double candidate = number.value_or(0);
  std::optional<std::string> message;
  if (!number)
    message = field + ": " + mustBe(rule.allowed, "\"" + text + "\"") + "; kept " + formatValue(value);
  else
    message = acceptEdit(field, rule, candidate, value);
  if (message) {
    refusal = {id, panelRefusal(rule, text, formatValue(value))};
    return false;
  }
  if (refusal.id == id) refusal = {};
  value = candidate;
  return true;
}

// The refusal of widget `id`, under it inside its group and wrapped at `width` (the widget's
// own): a "(?)" after the group stays on the widget's line.
void showRefusal(ImGuiID id, float width) {
  if (refusal.id != id || refusal.message.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::TextUnformatted(refusal.message.c_str());
  record("refusal");  // where the layout log says a refusal shows
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
}

// Labels are given in English and shown in the interface's language (app/state/messages.hpp).
void label(const char* text) {
  const std::string shown = visibleLabel(tr(text));
  if (shown.empty()) return;
  ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::TextUnformatted(shown.c_str());
}

}  // namespace

bool slider(const char* text, const std::string& field, double& value, double lo, double hi,
            const char* format, const NumberRule& rule, ImGuiSliderFlags flags) {
  ImGui::PushID(text);
  const ImGuiID id = ImGui::GetID("##value");
  const ImGuiStyle& style = ImGui::GetStyle();
  const float total = ImGui::CalcItemWidth();
  const float box = std::min(ImGui::GetFontSize() * 5.0f, total * 0.45f);
  ImGui::BeginGroup();
  double shown = std::clamp(value, lo, hi);
  ImGui::SetNextItemWidth(std::max(1.0f, total - box - style.ItemInnerSpacing.x));
  bool edited = false;
  // The slider draws no text: its value is in the box, which its handle cannot cover.
  if (ImGui::SliderScalar("##bar", ImGuiDataType_Double, &shown, &lo, &hi, "",
                          flags | ImGuiSliderFlags_NoInput | ImGuiSliderFlags_NoRoundToFormat) &&
      !ImGui::GetIO().KeyCtrl) {
    value = roundToDecimals(shown, decimalsOf(format));  // what the box shows is what is stored
    edited = true;
  }
  if (ImGui::IsItemActivated() && ImGui::GetIO().KeyCtrl) startTyping(id, formatted(format, value));
  ImGui::SameLine(0, style.ItemInnerSpacing.x);
  // A typed value is kept exactly; the box shows it rounded, its tooltip in full.
  const std::string note = roundToDecimals(value, decimalsOf(format)) != value
                               ? std::string(tr("exactly")) + " " + formatValue(value) + "\n"
                               : "";
  if (auto typed = entry("##value", formatted(format, value), box, ImGuiInputTextFlags_CharsScientific, note))
    edited = commitTyped(id, field, *typed, format, rule, value) || edited;
  record("value:" + field);
  label(text);
  showRefusal(id, total);
  ImGui::EndGroup();
  ImGui::PopID();
  return edited;
}

bool subdivisionsSlider(const char* text, int& subdivisions) {
  ImGui::PushID(text);
  const ImGuiID id = ImGui::GetID("##value");
  const ImGuiStyle& style = ImGui::GetStyle();
  const float total = ImGui::CalcItemWidth();
  const float box = std::min(ImGui::GetFontSize() * 4.0f, total * 0.4f);
  bool edited = false;
  ImGui::BeginGroup();
  int n = subdivisions;
  const int lo = kMinSubdivisions, hi = kMaxSubdivisions;
  ImGui::SetNextItemWidth(std::max(1.0f, total - box - style.ItemInnerSpacing.x));
  if (ImGui::SliderScalar("##bar", ImGuiDataType_S32, &n, &lo, &hi, "",
                          ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoInput) &&
      !ImGui::GetIO().KeyCtrl) {
    if (n % 2) n = n < hi ? n + 1 : n - 1;  // the mesh needs an even N: a drag snaps to one
    edited = n != subdivisions;
    subdivisions = n;
  }
  if (ImGui::IsItemActivated() && ImGui::GetIO().KeyCtrl) startTyping(id, std::to_string(subdivisions));
  ImGui::SameLine(0, style.ItemInnerSpacing.x);
  const std::optional<std::string> typed =
      entry("##value", std::to_string(subdivisions), box, ImGuiInputTextFlags_CharsDecimal);
  record("value:egg.subdivisions");
  if (typed) {
    const std::string t = trimmed(*typed, "");
    char* end = nullptr;
    errno = 0;
    const long parsed = t.empty() ? 0 : std::strtol(t.c_str(), &end, 10);
    int candidate = subdivisions;
    std::optional<std::string> message;
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE ||
        parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max())
      message = "egg.subdivisions: " + mustBe(rules::kSubdivisionsAllowed, "\"" + t + "\"") + "; kept " +
                std::to_string(subdivisions);
    else
      candidate = static_cast<int>(parsed), message = acceptSubdivisionsEdit(candidate, subdivisions);
    if (message) {
      refusal = {id, panelSubdivisionsRefusal(t, subdivisions)};
    } else {
      if (refusal.id == id) refusal = {};
      edited = edited || candidate != subdivisions;
      subdivisions = candidate;
    }
  }
  label(text);
  showRefusal(id, total);
  ImGui::EndGroup();
  ImGui::PopID();
  return edited;
}

bool drag(const char* text, const std::string& field, double& value, double speed, double lo, double hi,
          const char* format, const NumberRule& rule) {
  ImGui::PushID(text);
  const ImGuiID id = ImGui::GetID("##value");
  bool edited = false;
  ImGui::BeginGroup();
  const float width = ImGui::CalcItemWidth();
  if (typing.id == id) {
    if (auto typed = entry("##value", formatted(format, value), width, ImGuiInputTextFlags_CharsScientific))
      edited = commitTyped(id, field, *typed, format, rule, value);
  } else {
    double v = value;
    ImGui::SetNextItemWidth(width);
    if (ImGui::DragScalar("##drag", ImGuiDataType_Double, &v, float(speed), &lo, &hi, format,
                          ImGuiSliderFlags_NoInput) &&
        !ImGui::GetIO().KeyCtrl) {
      value = v;  // ImGui rounds a dragged value to the format's decimals
      edited = true;
    }
    if ((ImGui::IsItemActivated() && ImGui::GetIO().KeyCtrl) ||
        (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)))
      startTyping(id, trimmed(formatted(format, value), suffixOf(format)));
    if (ImGui::IsItemHovered() && !ImGui::IsItemActive())
      ImGui::SetTooltip("%s", tr("drag, or double-click to type"));
  }
  label(text);
  showRefusal(id, width);
  ImGui::EndGroup();
  ImGui::PopID();
  return edited;
}

bool colour(const char* text, const std::string& field, Colour& c) {
  ImGui::PushID(text);
  const ImGuiID id = ImGui::GetID("##colour");
  const ImGuiStyle& style = ImGui::GetStyle();
  const float square = ImGui::GetFrameHeight();
  const float each = std::max(1.0f, (ImGui::CalcItemWidth() - square - 3 * style.ItemInnerSpacing.x) / 3);
  static const char* const kComponents[] = {"red", "green", "blue"};
  const Colour before = c;
  bool edited = false;
  ImGui::BeginGroup();
  for (int k = 0; k < 3; ++k) {
    ImGui::PushID(k);
    const ImGuiID componentId = ImGui::GetID("##value");
    if (typing.id == componentId) {
      if (auto typed = entry("##value", formatted("%.3f", c[k]), each, ImGuiInputTextFlags_CharsScientific)) {
        double v = c[k];
        if (commitTyped(id, field + "[" + std::to_string(k) + "]", *typed, "%.3f", rules::kColourComponent,
                        v))
          c[k] = v, edited = true;
      }
    } else {
      double v = c[k];
      const double lo = 0, hi = 1000;  // above 1 allowed: a bright light, an HDR material
      ImGui::SetNextItemWidth(each);
      if (ImGui::DragScalar("##drag", ImGuiDataType_Double, &v, 0.005f, &lo, &hi, "%.3f",
                            ImGuiSliderFlags_NoInput) &&
          !ImGui::GetIO().KeyCtrl)
        c[k] = v, edited = true;  // rounded by ImGui to the 3 decimals shown
      if ((ImGui::IsItemActivated() && ImGui::GetIO().KeyCtrl) ||
          (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)))
        startTyping(componentId, formatted("%.3f", c[k]));
      if (ImGui::IsItemHovered() && !ImGui::IsItemActive())
        ImGui::SetTooltip("%s: %s", tr(kComponents[k]),
                          tr("drag, or double-click to type (0 and up, above 1 allowed)"));
    }
    ImGui::SameLine(0, style.ItemInnerSpacing.x);
    ImGui::PopID();
  }
  const ImVec4 shown(float(std::min(c.x, 1.0)), float(std::min(c.y, 1.0)), float(std::min(c.z, 1.0)), 1.0f);
  if (ImGui::ColorButton("##swatch", shown, ImGuiColorEditFlags_NoTooltip, ImVec2(square, square)))
    ImGui::OpenPopup("picker");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tr("pick a colour (0-1)"));
  if (ImGui::BeginPopup("picker")) {
    float f[3] = {shown.x, shown.y, shown.z};
    if (ImGui::ColorPicker3("##picker", f,
                            ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoSidePreview)) {
      for (int k = 0; k < 3; ++k) c[k] = roundToDecimals(f[k], controls::kColourDecimals);
      edited = true;
    }
    ImGui::EndPopup();
  }
  label(text);
  if (edited && c != before && refusal.id == id) refusal = {};
  showRefusal(id, 3 * each + square + 3 * style.ItemInnerSpacing.x);
  ImGui::EndGroup();
  ImGui::PopID();
  return edited;
}

void languageCombo(Language& language) {
  const char* current = kLanguages[0].name;
  for (const LanguageInfo& l : kLanguages)
    if (l.language == language) current = l.name;
  if (!ImGui::BeginCombo(trId("language").c_str(), current)) return;
  for (const LanguageInfo& l : kLanguages)
    if (ImGui::Selectable(l.name, l.language == language)) setLanguage(language = l.language);
  ImGui::EndCombo();
}

bool shadingCombo(const char* label, Shading& shading) {
  bool changed = false;
  if (ImGui::BeginCombo(tr(label), [&] {
        for (const ShadingName& n : kShadingNames)
          if (n.shading == shading) return tr(n.label);
        return "";
      }())) {
    for (const ShadingName& n : kShadingNames)
      if (ImGui::Selectable(tr(n.label), n.shading == shading)) {
        changed = n.shading != shading;
        shading = n.shading;
      } else if (n.shading == shading) {
        ImGui::SetItemDefaultFocus();
      }
    ImGui::EndCombo();
  }
  return changed;
}

void forgetRefusals() { refusal = {}; }

void refuse(const std::string& message) {
  ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
  ImGui::TextWrapped("%s", message.c_str());
  ImGui::PopStyleColor();
}

void sameLineIfFits(float width) {
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
}

float buttonWidth(const char* text) {
  return ImGui::CalcTextSize(text, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

void help(const char* english) {
  helpText(tr(english));  // looked up even when not hovered: a missing entry is noticed
}

std::string formatted(const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  std::string text(std::size_t(std::max(0, std::vsnprintf(nullptr, 0, format, args))) + 1, '\0');
  std::vsnprintf(text.data(), text.size(), format, again);
  va_end(again);
  va_end(args);
  text.pop_back();
  return text;
}

void helpText(const std::string& shown) {
  const char* text = shown.c_str();
  sameLineIfFits(ImGui::CalcTextSize("(?)").x);
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

std::string vec(const glm::dvec3& v, const char* format) {
  char x[24], y[24], z[24];
  std::snprintf(x, sizeof x, format, v.x);
  std::snprintf(y, sizeof y, format, v.y);
  std::snprintf(z, sizeof z, format, v.z);
  return std::string("(") + x + ", " + y + ", " + z + ")";
}

void swatch(const char* id, const glm::dvec3& c) {
  ImGui::SameLine();
  const ImVec4 colour(float(std::clamp(c.x, 0.0, 1.0)), float(std::clamp(c.y, 0.0, 1.0)),
                      float(std::clamp(c.z, 0.0, 1.0)), 1.0f);
  ImGui::ColorButton(id, colour, ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                     ImVec2(ImGui::GetFontSize(), ImGui::GetFontSize()));
}

void recordWidgetsIn(std::map<std::string, ScreenRect>* widgets) { recorded = widgets; }

float contentOverflow() {
  const ImGuiWindow* window = ImGui::GetCurrentWindow();
  return std::max(0.0f, window->DC.CursorMaxPos.x - window->WorkRect.Max.x);
}

}  // namespace eggshade::panel
