// The preset values. Source of the classic ones: the material table of Tom McReynolds and David
// Blythe, "Programming with OpenGL: Advanced Rendering" (SIGGRAPH '97 course notes) and their book
// "Advanced Graphics Programming Using OpenGL" (Morgan Kaufmann, 2005), the table that OpenGL
// tutorials have copied since (e.g. devernay.free.fr/cours/opengl/materials.html). The table gives
// shininess as a fraction of 128; the values here are already multiplied out (0.6 -> 76.8), and
// its alpha column is dropped. Emission is 0 in every entry.
#include "app/state/viewer_presets.hpp"

namespace eggshade {

const char* const kMaterialPresetSource =
    "Classic values from McReynolds & Blythe, Advanced Graphics Programming Using OpenGL (2005) / "
    "SIGGRAPH '97 course \"Programming with OpenGL: Advanced Rendering\"; shininess = table x 128.";

namespace {

Material make(Colour ambient, Colour diffuse, Colour specular, double shininess) {
  Material m;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.emission = Colour{0, 0, 0};
  m.shininess = shininess;
  return m;
}

}  // namespace

const std::vector<MaterialPreset>& materialPresets() {
  static const std::vector<MaterialPreset> presets = {
      {"report default", Material{}},
      {"brass", make({0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725},
                     {0.992157, 0.941176, 0.807843}, 27.8974)},
      {"bronze",
       make({0.2125, 0.1275, 0.054}, {0.714, 0.4284, 0.18144}, {0.393548, 0.271906, 0.166721}, 25.6)},
      {"polished bronze",
       make({0.25, 0.148, 0.06475}, {0.4, 0.2368, 0.1036}, {0.774597, 0.458561, 0.200621}, 76.8)},
      {"chrome", make({0.25, 0.25, 0.25}, {0.4, 0.4, 0.4}, {0.774597, 0.774597, 0.774597}, 76.8)},
      {"copper",
       make({0.19125, 0.0735, 0.0225}, {0.7038, 0.27048, 0.0828}, {0.256777, 0.137622, 0.086014}, 12.8)},
      {"gold",
       make({0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648}, {0.628281, 0.555802, 0.366065}, 51.2)},
      {"silver",
       make({0.19225, 0.19225, 0.19225}, {0.50754, 0.50754, 0.50754}, {0.508273, 0.508273, 0.508273}, 51.2)},
      {"pewter", make({0.105882, 0.058824, 0.113725}, {0.427451, 0.470588, 0.541176},
                      {0.333333, 0.333333, 0.521569}, 9.84615)},
      {"emerald",
       make({0.0215, 0.1745, 0.0215}, {0.07568, 0.61424, 0.07568}, {0.633, 0.727811, 0.633}, 76.8)},
      {"jade", make({0.135, 0.2225, 0.1575}, {0.54, 0.89, 0.63}, {0.316228, 0.316228, 0.316228}, 12.8)},
      {"obsidian",
       make({0.05375, 0.05, 0.06625}, {0.18275, 0.17, 0.22525}, {0.332741, 0.328634, 0.346435}, 38.4)},
      {"pearl", make({0.25, 0.20725, 0.20725}, {1.0, 0.829, 0.829}, {0.296648, 0.296648, 0.296648}, 11.264)},
      {"ruby",
       make({0.1745, 0.01175, 0.01175}, {0.61424, 0.04136, 0.04136}, {0.727811, 0.626959, 0.626959}, 76.8)},
      {"turquoise",
       make({0.1, 0.18725, 0.1745}, {0.396, 0.74151, 0.69102}, {0.297254, 0.30829, 0.306678}, 12.8)},
      {"black plastic", make({0, 0, 0}, {0.01, 0.01, 0.01}, {0.5, 0.5, 0.5}, 32)},
      {"red plastic", make({0, 0, 0}, {0.5, 0, 0}, {0.7, 0.6, 0.6}, 32)},
      {"white plastic", make({0, 0, 0}, {0.55, 0.55, 0.55}, {0.7, 0.7, 0.7}, 32)},
      {"black rubber", make({0.02, 0.02, 0.02}, {0.01, 0.01, 0.01}, {0.4, 0.4, 0.4}, 10)},
  };
  return presets;
}

}  // namespace eggshade
