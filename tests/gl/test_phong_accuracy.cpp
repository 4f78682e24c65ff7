// Image test 2: per-fragment (Phong) shading at a moderate N against a near-exact ground truth —
// Mesa's fixed-function Gouraud at N = 1024, where triangles are smaller than a pixel so that
// per-vertex lighting is per-pixel lighting of the true surface — and against Gouraud at the same
// N. Then the report's own argument: a highlight in the middle of coarse triangles, which
// Gouraud loses and Phong keeps. Last the analytic shading (Phong with the egg's exact normal at
// each fragment's point) on a coarse mesh against the comparison's reference (Phong at N = 1024)
// and against Phong on the same mesh: it removes one of Phong's two errors there, the
// interpolated normals', so over the egg's interior (both meshes' silhouettes eroded by two
// pixels) it must be closer to the reference than Phong, mean of the largest channel difference.
#include <algorithm>
#include <cstdio>

#include "support/gl_test.hpp"

namespace eggshade::testing {
namespace {

constexpr int kWidth = 640, kHeight = 400;
constexpr int kTruthSubdivisions = 1024;

Scene shinyScene() {
  Scene s = defaultScene();
  s.material.shininess = 100;
  s.lights = {defaultLight(0)};
  s.lights[0].diffuse = {0.7, 0.7, 0.7};
  s.lights[0].azimuth = 10;
  s.lights[0].elevation = 15;
  return s;
}

struct Errors {
  ImageDifference phong, gouraud;
};

class PhongAccuracy : public GlTest {
 protected:
  // The ground truth, the compared region and both shadings of `scene` at its subdivisions.
  struct Renders {
    Image truth, mask, phong, gouraud;
  };
  Renders renderAgainstTruth(Scene scene) {
    Scene truthScene = scene;
    truthScene.subdivisions = kTruthSubdivisions;
    truthScene.shading = Shading::Gouraud;
    Renders r;
    r.truth = renderFixedFunction(truthScene, kWidth, kHeight);
    // Compare where both the coarse mesh and the fine one cover the pixel (the coarse silhouette
    // is a polygon inside the true outline), minus a 2-pixel border.
    r.mask = intersect(coverage(scene, kWidth, kHeight, 2), coverage(truthScene, kWidth, kHeight, 2, true));
    scene.shading = Shading::Phong;
    r.phong = render(scene, kWidth, kHeight);
    scene.shading = Shading::Gouraud;
    r.gouraud = render(scene, kWidth, kHeight);
    return r;
  }

  Errors measure(const std::string& name, Scene scene, int n) {
    scene.subdivisions = n;
    const Renders r = renderAgainstTruth(scene);
    const Image &truth = r.truth, &mask = r.mask, &phong = r.phong, &gouraud = r.gouraud;
    Errors e{compareImages(phong, truth, 16, &mask), compareImages(gouraud, truth, 16, &mask)};
    std::printf("[%s N=%d] Phong: mean %.3f max %d over16 %.3f%% | Gouraud: mean %.3f max %d over16 %.3f%%\n",
                name.c_str(), n, e.phong.meanDifference, e.phong.maxDifference, 100 * e.phong.shareOver,
                e.gouraud.meanDifference, e.gouraud.maxDifference, 100 * e.gouraud.shareOver);
    const double maxMean = n <= 16 ? 3.0 : 1.0;
    if (e.phong.meanDifference > maxMean || e.phong.shareOver > kPhongMaxShare)
      ADD_FAILURE() << name << ": Phong too far from the ground truth; "
                    << writeFailureImages(name + "_phong", phong, truth);
    if (!(2 * e.phong.meanDifference < e.gouraud.meanDifference &&
          10 * std::max(e.phong.shareOver, 1e-4) < e.gouraud.shareOver))
      ADD_FAILURE() << name << ": Phong not clearly better than Gouraud; "
                    << writeFailureImages(name + "_gouraud", gouraud, truth);
    return e;
  }
  // What Phong cannot remove at moderate N is the coarse mesh's geometric error: its facets lie
  // inside the true surface, so the lit points differ slightly (measured mean 2.7 steps at N = 16
  // and 0.76 at N = 32 for the default scene, falling about as 1/N²). Allowed: mean <= 3 steps at
  // N = 16 and <= 1 at N = 32, at most 0.1% of pixels off by more than 16. "Far better than
  // Gouraud": Gouraud's mean is at least twice Phong's and its share of pixels off by more than
  // 16 at least ten times Phong's (measured: 16% against 0% for the default scene at N = 16).
  static constexpr double kPhongMaxShare = 0.001;
};

TEST_F(PhongAccuracy, DefaultSceneAtModerateN) {
  measure("accuracy_default", defaultScene(), 16);
  measure("accuracy_default", defaultScene(), 32);
}

TEST_F(PhongAccuracy, ShinySceneAtModerateN) {
  measure("accuracy_shiny", shinyScene(), 16);
  measure("accuracy_shiny", shinyScene(), 32);
}

// The brightest pixel of an image within the mask.
int peak(const Image& image, const Image& mask, int c) {
  int best = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (mask.pixel(x, y)[0]) best = std::max(best, channel(image, x, y, c));
  return best;
}

TEST_F(PhongAccuracy, CoarseMeshHighlightIsLostByGouraudAndKeptByPhong) {
  Scene scene = shinyScene();
  scene.material.diffuse = {0.3, 0.3, 0.3};  // so that the highlight stands out
  scene.subdivisions = 8;
  const Renders r = renderAgainstTruth(scene);
  const Image &truth = r.truth, &mask = r.mask, &phong = r.phong, &gouraud = r.gouraud;
  // Green: the white light's specular and diffuse only (no coloured light to confuse it).
  const int truthPeak = peak(truth, mask, 1), phongPeak = peak(phong, mask, 1),
            gouraudPeak = peak(gouraud, mask, 1);
  std::printf("[highlight N=8] peak green: truth %d, Phong %d, Gouraud %d\n", truthPeak, phongPeak,
              gouraudPeak);
  EXPECT_GE(truthPeak, 250) << "the scene should have a saturated highlight";
  EXPECT_GE(phongPeak, truthPeak - 8) << writeFailureImages("highlight_phong", phong, truth);
  EXPECT_LE(gouraudPeak, truthPeak - 60) << writeFailureImages("highlight_gouraud", gouraud, truth);
}

// `scene` drawn as the comparison side `side` draws it (its shading, mesh and specular model).
Scene asSide(Scene scene, SideShading side) {
  const EggLook look = lookOf(side, scene);
  scene.shading = look.shading;
  scene.subdivisions = look.subdivisions;
  scene.specularModel = look.specular;
  return scene;
}

class AnalyticAccuracy : public GlTest {
 protected:
  struct Errors {
    ImageDifference analytic, phong;
  };
  Errors measure(const std::string& name, Scene scene, int n) {
    scene.subdivisions = n;
    const Scene reference = asSide(scene, SideShading::Reference);
    const Scene analytic = asSide(scene, SideShading::Analytic), phong = asSide(scene, SideShading::Phong);
    const Image truth = render(reference, kWidth, kHeight);
    const Image mask =
        intersect(coverage(analytic, kWidth, kHeight, 2), coverage(reference, kWidth, kHeight, 2));
    const Image a = render(analytic, kWidth, kHeight), p = render(phong, kWidth, kHeight);
    const Errors e{compareImages(a, truth, 16, &mask), compareImages(p, truth, 16, &mask)};
    std::printf(
        "[%s N=%d] against the reference over %zu pixels: analytic mean %.3f max %d over16 %.3f%% | "
        "Phong mean %.3f max %d over16 %.3f%%\n",
        name.c_str(), n, e.analytic.comparedPixels, e.analytic.meanDifference, e.analytic.maxDifference,
        100 * e.analytic.shareOver, e.phong.meanDifference, e.phong.maxDifference, 100 * e.phong.shareOver);
    EXPECT_GT(e.analytic.comparedPixels, 10000u) << "the egg's interior should fill much of the image";
    if (!(e.analytic.meanDifference < e.phong.meanDifference))
      ADD_FAILURE() << name << " N=" << n
                    << ": the analytic normal is not closer to the reference than Phong; "
                    << writeFailureImages(name + "_analytic", a, truth) << "; "
                    << writeFailureImages(name + "_phong", p, truth);
    return e;
  }
};

TEST_F(AnalyticAccuracy, CloserToTheReferenceThanPhongOnACoarseMesh) {
  measure("analytic_default", defaultScene(), 8);
  measure("analytic_shiny", shinyScene(), 8);
  measure("analytic_default", defaultScene(), 16);
}

// Where the exact normal cannot help: the reference's own mesh is fine enough that the analytic
// normal and the interpolated one are the same to within a step.
TEST_F(AnalyticAccuracy, EqualsPhongOnTheReferenceMesh) {
  Scene scene = defaultScene();
  scene.subdivisions = kReferenceSubdivisions;
  const Scene analytic = asSide(scene, SideShading::Analytic), phong = asSide(scene, SideShading::Phong);
  const Image mask = coverage(analytic, kWidth, kHeight, 2);
  const ImageDifference d =
      compareImages(render(analytic, kWidth, kHeight), render(phong, kWidth, kHeight), 1, &mask);
  std::printf("[N=%d] analytic against Phong: mean %.3f max %d\n", kReferenceSubdivisions, d.meanDifference,
              d.maxDifference);
  EXPECT_LE(d.maxDifference, 1);
}

}  // namespace
}  // namespace eggshade::testing
