// A small image checker for the window tests: region differences, coverage and colour centroids
// of PNG captures, with exit status 0 when the stated condition holds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/image.hpp"

using eggshade::Image;

namespace {

// The default scene's background (0.08, 0.08, 0.1) written as 8-bit values.
constexpr int kBackground[3] = {20, 20, 26};

struct Region {
  int x = 0, y = 0, w = 0, h = 0;
};

Image crop(const Image& image, Region r) {
  if (r.w <= 0) r = {0, 0, image.width, image.height};
  if (r.x < 0 || r.y < 0 || r.x + r.w > image.width || r.y + r.h > image.height)
    throw std::runtime_error("region outside the " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image");
  Image out(r.w, r.h);
  for (int y = 0; y < r.h; ++y)
    for (int x = 0; x < r.w; ++x)
      for (int c = 0; c < 4; ++c) out.pixel(x, y)[c] = image.pixel(r.x + x, r.y + y)[c];
  return out;
}

Region region(char** argv, int at) {
  return {std::atoi(argv[at]), std::atoi(argv[at + 1]), std::atoi(argv[at + 2]), std::atoi(argv[at + 3])};
}

bool isBackground(const std::uint8_t* p) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(p[c]) - kBackground[c]) > 24) return false;
  return true;
}

// The difference view's colour scale as docs/viewer.md documents it, written here again.
void documentedHeat(int h, std::uint8_t out[3]) {
  const int stops[][4] = {{0, 0, 0, 0},       {51, 40, 0, 120},   {102, 170, 0, 140},
                          {153, 240, 40, 40}, {204, 255, 180, 0}, {255, 255, 255, 255}};
  for (int k = 1; k < 6; ++k)
    if (h <= stops[k][0]) {
      const int span = stops[k][0] - stops[k - 1][0], t = h - stops[k - 1][0];
      for (int i = 0; i < 3; ++i)
        out[i] = static_cast<std::uint8_t>(
            (stops[k - 1][i + 1] * (span - t) + stops[k][i + 1] * t + span / 2) / span);
      return;
    }
}

int largestChannelDifference(const std::uint8_t* p, const std::uint8_t* q) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
  return d;
}

int usage() {
  std::fprintf(
      stderr,
      "usage: window_image_check size A.png\n"
      "       window_image_check differ A.png B.png X Y W H MIN_SHARE   (exit 0: share of pixels\n"
      "                          differing by more than 16 in the region >= MIN_SHARE)\n"
      "       window_image_check same A.png B.png X Y W H MAX_SHARE     (exit 0: share <= MAX_SHARE)\n"
      "       window_image_check identical A.png AX AY B.png BX BY W H [MAX_STEP MAX_SHARE] (exit 0:\n"
      "                          A's W x H pixels at AX AY equal B's at BX BY in every channel, or\n"
      "                          differ by at most MAX_STEP on at most MAX_SHARE of them; prints the\n"
      "                          share differing and the largest difference)\n"
      "       window_image_check coverage A.png X Y W H                 (prints non-background pixels)\n"
      "       window_image_check centroid A.png X Y W H                 (prints red and blue x centroids)\n"
      "       window_image_check colour A.png R G B X Y W H             (prints the pixels within 12 of\n"
      "                          R G B in each channel)\n"
      "       window_image_check pixel A.png X Y                        (prints R G B)\n"
      "       window_image_check probe PROBE.json SHADING MAX_STEPS     (exit 0: a hit in SHADING whose\n"
      "                          written pixel is within MAX_STEPS of round(clamp(total)*255) in\n"
      "                          each channel; prints the largest difference, expected_pixel's, the mode, "
      "u)\n"
      "       window_image_check layout LAYOUT.json WHAT [MARGIN]        (prints X Y W H, whole pixels,\n"
      "                          grown by MARGIN and kept inside the window: WHAT is egg (all regions'),\n"
      "                          eggN (region N's), panel, probe_window, dialog, w:NAME (a widget the\n"
      "                          viewer names, e.g. w:menu.file), text:TEXT (a text on the canvas, e.g.\n"
      "                          text:Gouraud), or free (the window right of the panel); exit 1 when\n"
      "                          it is not shown)\n"
      "       window_image_check json FILE POINTER                      (prints the value at a JSON "
      "pointer,\n"
      "                          an array one element a line; exit 1 when missing or null)\n"
      "       window_image_check highlights A.png X Y W H [MIN]         (prints near-white pixels: all\n"
      "                          channels MIN (default 235) or more)\n"
      "       window_image_check heat LEFT.png RIGHT.png GAIN W H X Y OUT.png (the heat map of |left - "
      "right|\n"
      "                          by the documented scale, placed at X Y in a W x H black image)\n"
      "       window_image_check diffstats LEFT.png RIGHT.png ON_BLACK.png ON_WHITE.png (prints egg pixels,\n"
      "                          mean, max, share over 4 and over 16 of |left - right|; the egg's pixels "
      "are\n"
      "                          those more than half covered, from the egg drawn on black and on white)\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string command = argv[1];
  try {
    if (command == "size" && argc == 3) {
      const Image a = eggshade::readPng(argv[2]);
      std::printf("%d %d\n", a.width, a.height);
      return 0;
    }
    if ((command == "differ" || command == "same") && argc == 9) {
      const Region r = region(argv, 4);
      const Image a = crop(eggshade::readPng(argv[2]), r), b = crop(eggshade::readPng(argv[3]), r);
      const eggshade::ImageDifference d = eggshade::compareImages(a, b, 16);
      const double limit = std::atof(argv[8]);
      std::printf("%s: share over 16 = %.5f (limit %.5f), mean = %.3f, max = %d\n", command.c_str(),
                  d.shareOver, limit, d.meanDifference, d.maxDifference);
      return command == "differ" ? (d.shareOver >= limit ? 0 : 1) : (d.shareOver <= limit ? 0 : 1);
    }
    if (command == "identical" && (argc == 10 || argc == 12)) {
      const Image a = crop(eggshade::readPng(argv[2]),
                           {std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[8]), std::atoi(argv[9])});
      const Image b = crop(eggshade::readPng(argv[5]),
                           {std::atoi(argv[6]), std::atoi(argv[7]), std::atoi(argv[8]), std::atoi(argv[9])});
      const eggshade::ImageDifference d = eggshade::compareImages(a, b, 0);
      std::printf("identical: %.5f of the pixels differ, mean = %.3f, max = %d\n", d.shareOver,
                  d.meanDifference, d.maxDifference);
      const int maxStep = argc == 12 ? std::atoi(argv[10]) : 0;
      const double maxShare = argc == 12 ? std::atof(argv[11]) : 0.0;
      return d.maxDifference <= maxStep && d.shareOver <= maxShare ? 0 : 1;
    }
    if (command == "coverage" && argc == 7) {
      const Image a = crop(eggshade::readPng(argv[2]), region(argv, 3));
      long count = 0;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) count += !isBackground(a.pixel(x, y));
      std::printf("%ld\n", count);
      return 0;
    }
    if (command == "colour" && argc == 10) {
      // Pixels within 12 of (R, G, B) in every channel, in the region: a plot's curve of that colour.
      const Image a = crop(eggshade::readPng(argv[2]), region(argv, 6));
      const int want[3] = {std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5])};
      long count = 0;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
          const std::uint8_t* p = a.pixel(x, y);
          count += std::abs(p[0] - want[0]) <= 12 && std::abs(p[1] - want[1]) <= 12 &&
                   std::abs(p[2] - want[2]) <= 12;
        }
      std::printf("%ld\n", count);
      return 0;
    }
    if (command == "centroid" && argc == 7) {
      const Region r = region(argv, 3);
      const Image a = crop(eggshade::readPng(argv[2]), r);
      // Weighted by how much a channel stands out over the other two: where each light shines.
      double red = 0, redX = 0, blue = 0, blueX = 0;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
          const std::uint8_t* p = a.pixel(x, y);
          const double wr = std::max(0, int(p[0]) - std::max(int(p[1]), int(p[2])));
          const double wb = std::max(0, int(p[2]) - std::max(int(p[0]), int(p[1])));
          red += wr, redX += wr * (r.x + x), blue += wb, blueX += wb * (r.x + x);
        }
      std::printf("%.1f %.1f\n", red > 0 ? redX / red : -1.0, blue > 0 ? blueX / blue : -1.0);
      return 0;
    }
    if (command == "pixel" && argc == 5) {
      const Image a = eggshade::readPng(argv[2]);
      const std::uint8_t* p = a.pixel(std::atoi(argv[3]), std::atoi(argv[4]));
      std::printf("%d %d %d\n", p[0], p[1], p[2]);
      return 0;
    }
    if (command == "layout" && (argc == 4 || argc == 5)) {
      // The viewer's EGGSHADE_LAYOUT_LOG file: where it drew the panel and the egg.
      std::ifstream in(argv[2]);
      const nlohmann::json j = nlohmann::json::parse(in);
      const std::string what = argv[3];
      const double margin = argc == 5 ? std::atof(argv[4]) : 0;
      const double width = j.at("window").at(0).get<double>(), height = j.at("window").at(1).get<double>();
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      auto add = [&](const nlohmann::json& r) {
        if (r.is_null()) return;
        const double x = r.at(0).get<double>(), y = r.at(1).get<double>();
        x0 = std::min(x0, x), y0 = std::min(y0, y);
        x1 = std::max(x1, x + r.at(2).get<double>()), y1 = std::max(y1, y + r.at(3).get<double>());
      };
      if (what == "egg") {
        for (const auto& region : j.at("regions")) add(region.at("egg"));
      } else if (what.rfind("egg", 0) == 0) {
        add(j.at("regions").at(std::stoul(what.substr(3))).at("egg"));
      } else if (what == "panel" || what == "probe_window" || what == "dialog") {
        add(j.at(what));
      } else if (what.rfind("w:", 0) == 0) {  // a named widget: w:menu.file, w:dialog.discard
        const auto& widgets = j.at("widgets");
        if (!widgets.contains(what.substr(2))) return 1;
        add(widgets.at(what.substr(2)));
      } else if (what.rfind("text:", 0) == 0) {  // a text on the canvas: text:Gouraud
        const auto& texts = j.at("canvas_texts");
        const auto found = std::find_if(texts.begin(), texts.end(), [&](const nlohmann::json& t) {
          return t.at("text") == what.substr(5);
        });
        if (found == texts.end()) return 1;
        add(found->at("rect"));
      } else if (what == "free") {
        const nlohmann::json& panel = j.at("panel");
        const double left = panel.is_null() ? 0 : panel.at(0).get<double>() + panel.at(2).get<double>() + 1;
        add(nlohmann::json::array({left, 0, width - left, height}));
      } else {
        return usage();
      }
      if (x1 <= x0 || y1 <= y0) return 1;
      const int left = std::max(0, int(std::floor(x0 - margin))),
                top = std::max(0, int(std::floor(y0 - margin)));
      const int right = std::min(int(width), int(std::ceil(x1 + margin)));
      const int bottom = std::min(int(height), int(std::ceil(y1 + margin)));
      std::printf("%d %d %d %d\n", left, top, right - left, bottom - top);
      return 0;
    }
    if (command == "json" && argc == 4) {
      // One value of a JSON file (a JSON pointer such as /toasts or /overflow/panel): strings as
      // they are, arrays one element a line, other values as JSON; exit 1 when missing or null.
      std::ifstream in(argv[2]);
      const nlohmann::json j = nlohmann::json::parse(in);
      const nlohmann::json::json_pointer pointer(argv[3]);
      if (!j.contains(pointer) || j.at(pointer).is_null()) return 1;
      const nlohmann::json& v = j.at(pointer);
      auto print = [](const nlohmann::json& e) {
        std::printf("%s\n", e.is_string() ? e.get<std::string>().c_str() : e.dump().c_str());
      };
      if (v.is_array())
        for (const auto& e : v) print(e);
      else
        print(v);
      return 0;
    }
    if (command == "highlights" && (argc == 7 || argc == 8)) {
      const Image a = crop(eggshade::readPng(argv[2]), region(argv, 3));
      const int least = argc == 8 ? std::atoi(argv[7]) : 235;
      int count = 0;
      for (std::size_t k = 0; k < a.rgba.size(); k += 4)
        count += a.rgba[k] >= least && a.rgba[k + 1] >= least && a.rgba[k + 2] >= least;
      std::printf("%d\n", count);
      return 0;
    }
    if (command == "heat" && argc == 10) {
      const Image a = eggshade::readPng(argv[2]), b = eggshade::readPng(argv[3]);
      const int gain = std::atoi(argv[4]), x0 = std::atoi(argv[7]), y0 = std::atoi(argv[8]);
      Image out(std::atoi(argv[5]), std::atoi(argv[6]));
      for (std::size_t k = 3; k < out.rgba.size(); k += 4) out.rgba[k] = 255;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
          if (x0 + x >= out.width || y0 + y >= out.height) continue;
          documentedHeat(std::min(255, gain * largestChannelDifference(a.pixel(x, y), b.pixel(x, y))),
                         out.pixel(x0 + x, y0 + y));
        }
      eggshade::writePng(argv[9], out);
      return 0;
    }
    if (command == "diffstats" && argc == 6) {
      const Image a = eggshade::readPng(argv[2]), b = eggshade::readPng(argv[3]);
      const Image black = eggshade::readPng(argv[4]), white = eggshade::readPng(argv[5]);
      std::size_t pixels = 0, over4 = 0, over16 = 0;
      double sum = 0;
      int max = 0;
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
          // On black the egg's share alpha shows as alpha*E, on white as alpha*E + (1 - alpha)*255.
          const double alpha = 1.0 - (int(white.pixel(x, y)[0]) - int(black.pixel(x, y)[0])) / 255.0;
          if (alpha <= 0.53) continue;
          const int d = largestChannelDifference(a.pixel(x, y), b.pixel(x, y));
          ++pixels, sum += d, max = std::max(max, d), over4 += d > 4, over16 += d > 16;
        }
      if (!pixels) return 1;
      std::printf("%zu %.6f %d %.6f %.6f\n", pixels, sum / pixels, max, double(over4) / pixels,
                  double(over16) / pixels);
      return 0;
    }
    if (command == "probe" && argc == 5) {
      // The viewer's EGGSHADE_PROBE_LOG file: the breakdown against the pixel it read back.
      std::ifstream in(argv[2]);
      const nlohmann::json j = nlohmann::json::parse(in);
      if (!j.at("hit").get<bool>()) {
        std::printf("no hit\n");
        return 1;
      }
      int total = 0, expected = 0;
      for (int c = 0; c < 3; ++c) {
        const double t = std::clamp(j.at("total").at(c).get<double>(), 0.0, 1.0);
        const int pixel = j.at("pixel").at(c).get<int>();
        total = std::max(total, std::abs(pixel - int(std::lround(t * 255))));
        expected = std::max(expected, std::abs(pixel - j.at("expected_pixel").at(c).get<int>()));
      }
      const std::string shading = j.at("shading").get<std::string>();
      std::printf("%d %d %s %.6f\n", total, expected, shading.c_str(), j.at("u").get<double>());
      return shading == argv[3] && total <= std::atoi(argv[4]) ? 0 : 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "window_image_check: %s\n", e.what());
    return 2;
  }
  return usage();
}
