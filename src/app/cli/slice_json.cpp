// IntensitySlice → the keys docs/command-line.md lists for `eggshade slice`.
#include "app/cli/slice_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/json_text.hpp"

namespace eggshade {
namespace {

nlohmann::ordered_json steps(const Colour& c) { return {c.x * 255.0, c.y * 255.0, c.z * 255.0}; }

nlohmann::ordered_json curveJson(const SliceCurve& curve, const std::string& side) {
  nlohmann::ordered_json out;
  out["side"] = side;
  out["shading"] = toString(curve.look.shading);
  out["specular"] = toString(curve.look.specular);
  out["subdivisions"] = curve.look.subdivisions;
  nlohmann::ordered_json values = nlohmann::ordered_json::array();
  // To a thousandth of a step: what an interpolated value can mean for 8-bit pixels.
  const auto rounded = [](double v) { return std::round(v * 1000) / 1000; };
  for (const glm::dvec3& v : curve.values) values.push_back({rounded(v.x), rounded(v.y), rounded(v.z)});
  out["values"] = values;
  out["on_egg"] = curve.onEgg;
  return out;
}

}  // namespace

std::string sliceJson(const IntensitySlice& slice, const SliceSource& source, const std::string& leftName,
                      const std::string& rightName) {
  const glm::dvec2 origin(source.viewport.x, source.viewport.y);
  const auto at = [&](const glm::dvec2& p) { return nlohmann::ordered_json{p.x + origin.x, p.y + origin.y}; };
  nlohmann::ordered_json out;
  out["layout"] = source.layout;
  out["region"] = source.region;
  out["view"] = {source.viewport.x, source.viewport.y, source.viewport.width, source.viewport.height};
  out["from"] = at(slice.line.from);
  out["to"] = at(slice.line.to);
  nlohmann::ordered_json t = nlohmann::ordered_json::array(), pixels = nlohmann::ordered_json::array();
  for (const SliceSample& s : slice.samples)
    t.push_back(s.t), pixels.push_back({s.pixel.x + source.viewport.x, s.pixel.y + source.viewport.y});
  out["t"] = t;
  out["pixels"] = pixels;
  out["left"] = curveJson(slice.left, leftName);
  out["right"] = curveJson(slice.right, rightName);
  out["reference"] = curveJson(slice.reference, "reference");
  out["subdivisions"] = slice.subdivisions;
  nlohmann::ordered_json crossings = nlohmann::ordered_json::array();
  for (const SliceCrossing& c : slice.crossings) {
    nlohmann::ordered_json j;
    j["t"] = c.t;
    j["at"] = at(c.at);
    j["silhouette"] = c.silhouette;
    j["vertices"] = {c.vertices[0], c.vertices[1]};
    j["vertex_colours"] = {steps(c.vertexColours[0]), steps(c.vertexColours[1])};
    j["along"] = c.along;
    j["colour"] = steps(c.colour);
    crossings.push_back(j);
  }
  out["crossings"] = crossings;
  return jsonText(out);
}

}  // namespace eggshade
