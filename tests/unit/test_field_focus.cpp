// FieldFocus: a text field focused from code gets the keyboard, and a click on a button beside it
// in the frame where that focus lands still reaches the button (Dear ImGui frames, not drawn).
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>

#include "app/panel/field_focus.hpp"

namespace eggshade::panel {
namespace {

// A window with a row above a name field and a Cancel button beside it, as the file browser's
// list of files and its last line.
class FieldAndButton : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(640, 480);
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas: NewFrame needs it
    frame();                                        // the boxes, for the pointer
  }
  void TearDown() override { ImGui::DestroyContext(); }

  // One frame; the mouse at `pointer` and its left button `down` as it starts.
  void frame(ImVec2 pointer = ImVec2(1, 1), bool down = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = 1.0f / 60;
    io.MousePos = pointer;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(500, 100));
    ImGui::Begin("dialog", nullptr, ImGuiWindowFlags_NoMove);
    if (ImGui::Selectable("mine.json", rowSelected)) rowSelected = true;
    rowCentre = centre();
    focus.beforeField();
    ImGui::SetNextItemWidth(300);
    ImGui::InputText("##name", &name);
    focus.afterField();
    fieldActive = ImGui::IsItemActive();
    fieldCentre = centre();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ++cancels;
    cancelCentre = centre();
    ImGui::End();
    ImGui::Render();
  }
  static ImVec2 centre() {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    return ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2);
  }
  // A click: pressed as one frame starts, released as the next does.
  void click(ImVec2 at) {
    frame(at, true);
    frame(at, false);
  }

  FieldFocus focus;
  std::string name = "scene.json";
  bool fieldActive = false, rowSelected = false;
  int cancels = 0;
  ImVec2 rowCentre, fieldCentre, cancelCentre;
};

TEST_F(FieldAndButton, TheFieldAskedForGetsTheKeyboard) {
  focus.ask();
  frame();  // asked for here; Dear ImGui 1.86 makes it active as the next frame is built
  frame();
  EXPECT_TRUE(fieldActive);
  frame();
  EXPECT_TRUE(fieldActive);  // and it stays so
}

TEST_F(FieldAndButton, AClickOnTheButtonAsTheFocusLandsReachesTheButton) {
  focus.ask();
  frame();
  click(cancelCentre);  // pressed in the frame where the field becomes active
  EXPECT_EQ(cancels, 1);
  EXPECT_FALSE(fieldActive);
}

TEST_F(FieldAndButton, AClickOnTheButtonAsTheFocusIsAskedForReachesTheButton) {
  focus.ask();
  click(cancelCentre);  // pressed in the frame that would ask for the focus
  EXPECT_EQ(cancels, 1);
  EXPECT_FALSE(fieldActive);
}

TEST_F(FieldAndButton, AClickOnARowAboveTheFieldAsTheFocusLandsSelectsIt) {
  focus.ask();
  frame();
  click(rowCentre);  // the row takes the press before the field is drawn and made active
  EXPECT_TRUE(rowSelected);
  EXPECT_FALSE(fieldActive);
  EXPECT_EQ(cancels, 0);
}

TEST_F(FieldAndButton, AButtonHeldWhenTheFocusIsAskedForKeepsItsPress) {
  frame(cancelCentre, true);  // pressed: Cancel is active
  focus.ask();
  frame(cancelCentre, true);  // still held
  frame(cancelCentre, true);
  frame(cancelCentre, false);  // released over it
  EXPECT_EQ(cancels, 1);
  EXPECT_FALSE(fieldActive);
}

TEST_F(FieldAndButton, AClickOnTheFieldAsTheFocusLandsLeavesItActive) {
  focus.ask();
  frame();
  click(fieldCentre);
  EXPECT_TRUE(fieldActive);
  EXPECT_EQ(cancels, 0);
}

}  // namespace
}  // namespace eggshade::panel
