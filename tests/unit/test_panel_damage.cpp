// PanelDamage: the panel is redrawn where its triangles changed, and only there.
#include <gtest/gtest.h>

#include "app/panel/panel_damage.hpp"

namespace eggshade {
namespace {

// A quad's two triangles at (x, y), w x h pixels, in `colour`, clipped to the whole window.
void quad(std::vector<PanelTriangle>& out, float x, float y, float w, float h, ImU32 colour) {
  const ImVec2 p[4] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
  static const int kTriangles[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& tri : kTriangles) {
    PanelTriangle t{};
    for (int c = 0; c < 3; ++c) t.corners[c] = ImDrawVert{p[tri[c]], ImVec2(0, 0), colour};
    t.clip = ImVec4(0, 0, 1000, 1000);
    out.push_back(t);
  }
}

std::vector<PanelTriangle> rows(int count, int changedRow = -1, ImU32 changedColour = 0) {
  std::vector<PanelTriangle> out;
  for (int k = 0; k < count; ++k)
    quad(out, 10, 10 + 30.0f * k, 200, 20, k == changedRow ? changedColour : 0xff404040);
  return out;
}

bool covers(const Damage& d, const PixelRect& r) {
  for (const PixelRect& k : d.rects())
    if (intersect(k, r) == r) return true;
  return false;
}

TEST(PanelDamage, SameTrianglesDamageNothing) {
  Damage d(1000, 1000);
  addPanelDamage(rows(10), rows(10), d);
  EXPECT_TRUE(d.empty());
}

TEST(PanelDamage, AHoverDamagesItsRowOnly) {
  Damage d(1000, 1000);
  addPanelDamage(rows(10), rows(10, 4, 0xff808080), d);
  ASSERT_EQ(d.rects().size(), 1u);
  EXPECT_TRUE(covers(d, {10, 130, 200, 20}));
  // A pixel of margin around the quad, nothing more.
  EXPECT_LE(d.area(), 202LL * 22);
}

TEST(PanelDamage, TwoChangesFarApartAreTwoRectangles) {
  std::vector<PanelTriangle> before = rows(20), after = rows(20);
  after[2].corners[0].col = after[3].corners[0].col = 0xff0000ff;  // row 1
  after[36].corners[0].col = 0xff00ff00;                           // row 18
  Damage d(1000, 1000);
  addPanelDamage(before, after, d);
  EXPECT_EQ(d.rects().size(), 2u);
  EXPECT_TRUE(covers(d, {10, 40, 200, 20}));
  EXPECT_TRUE(covers(d, {10, 550, 200, 20}));
}

TEST(PanelDamage, MoreTrianglesDamageWhatLiesBetweenTheSameStartAndEnd) {
  // A longer text in row 5: two more triangles there; the rows after are the same triangles.
  std::vector<PanelTriangle> before = rows(10), after;
  for (int k = 0; k < 10; ++k) {
    quad(after, 10, 10 + 30.0f * k, 200, 20, 0xff404040);
    if (k == 5) quad(after, 220, 160, 40, 20, 0xffffffff);
  }
  Damage d(1000, 1000);
  addPanelDamage(before, after, d);
  EXPECT_TRUE(covers(d, {220, 160, 40, 20}));
  EXPECT_FALSE(covers(d, {10, 10, 200, 20}));   // row 0: before the change
  EXPECT_FALSE(covers(d, {10, 280, 200, 20}));  // row 9: after it
}

TEST(PanelDamage, ARemovedWindowDamagesWhereItWas) {
  std::vector<PanelTriangle> before = rows(3), after = rows(3);
  quad(before, 500, 500, 100, 80, 0xff202020);  // a popup drawn last, closed now
  Damage d(1000, 1000);
  addPanelDamage(before, after, d);
  EXPECT_TRUE(covers(d, {500, 500, 100, 80}));
}

TEST(PanelDamage, ATriangleCountsOnlyWithinItsScissor) {
  std::vector<PanelTriangle> before, after;
  quad(before, 0, 0, 400, 400, 0xff000000);
  quad(after, 0, 0, 400, 400, 0xffffffff);
  for (PanelTriangle& t : before) t.clip = ImVec4(100, 100, 150, 120);
  for (PanelTriangle& t : after) t.clip = ImVec4(100, 100, 150, 120);
  Damage d(1000, 1000);
  addPanelDamage(before, after, d);
  ASSERT_EQ(d.rects().size(), 1u);
  EXPECT_EQ(d.rects()[0], (PixelRect{100, 100, 50, 20}));
}

// A Dear ImGui context of `width` x `height` with its font atlas built, for the tests that
// make real draw data; gone with the object.
struct ImGuiForTest {
  ImGuiForTest(float width, float height) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // nothing written to the working directory
    io.DisplaySize = ImVec2(width, height);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~ImGuiForTest() { ImGui::DestroyContext(); }
  ImGuiForTest(const ImGuiForTest&) = delete;
  ImGuiForTest& operator=(const ImGuiForTest&) = delete;
};

TEST(PanelDamage, TouchesOnlyWhereATriangleCanDraw) {
  const ImGuiForTest context(400, 300);
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(10, 10));
  ImGui::SetNextWindowSize(ImVec2(100, 80));
  ImGui::Begin("w");
  ImGui::End();
  ImGui::Render();
  PanelDamage damage;
  Damage d(400, 300);
  damage.compare(*ImGui::GetDrawData(), d);
  EXPECT_TRUE(damage.touches({50, 50, 10, 10}));
  EXPECT_FALSE(damage.touches({200, 150, 50, 50}));
}

// One frame of a window with the same text, compared by `damage`: what it damaged.
Damage sameTextFrame(PanelDamage& damage) {
  ImGui::NewFrame();
  ImGui::Begin("w");
  ImGui::Text("same text");
  ImGui::End();
  ImGui::Render();
  Damage d(320, 240);
  damage.compare(*ImGui::GetDrawData(), d);
  return d;
}

TEST(PanelDamage, TheFirstFrameDamagesEverything) {
  const ImGuiForTest context(320, 240);
  PanelDamage damage;
  EXPECT_TRUE(sameTextFrame(damage).all());
  // ImGui places and sizes a new window over its first frames: those differ, later ones not.
  for (int frame = 1; frame < 5; ++frame) sameTextFrame(damage);
  EXPECT_TRUE(sameTextFrame(damage).empty());
  damage.forget();
  EXPECT_TRUE(sameTextFrame(damage).all());
}

}  // namespace
}  // namespace eggshade
