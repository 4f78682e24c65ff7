// ProbeResult → the JSON keys of the contract and the extra keys docs/command-line.md lists.
#include "app/cli/probe_json.hpp"

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "core/json_text.hpp"

namespace eggshade {
namespace {

nlohmann::ordered_json toJson(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

// The lobe's numbers (docs/command-line.md, probe's lobe object): degrees, and factors from 0 to 1.
nlohmann::ordered_json lobeJson(const SpecularLobe& lobe) {
  nlohmann::ordered_json out;
  out["light"] = lobe.light;
  out["incidence_deg"] = lobe.incidence;
  out["angles_deg"] = lobe.angles;
  out["phong"] = lobe.phong;
  out["blinn"] = lobe.blinn;
  out["diffuse"] = lobe.diffuse;
  out["view_deg"] = lobe.viewAngle;
  out["at_view"] = {{"phong", lobe.phongAtView}, {"blinn", lobe.blinnAtView}};
  nlohmann::ordered_json corners = nlohmann::ordered_json::array();
  for (const LobeCorner& c : lobe.corners)
    corners.push_back({{"from_mirror_deg", c.fromMirror}, {"phong", c.phong}, {"blinn", c.blinn}});
  out["vertex_samples"] = corners;
  return out;
}

}  // namespace

std::string probeJson(const FramePlan& plan, int x, int y, const std::optional<ProbeResult>& probe,
                      const std::array<int, 3>& px, const std::optional<SpecularLobe>& lobe) {
  const nlohmann::ordered_json pixel = {px[0], px[1], px[2]};
  const ViewRegion* region = plan.regionAt(x, y);
  const Shading shading = probe ? probe->shading : region ? region->look.shading : Shading::Phong;
  const bool blinn = (probe ? probe->specular : plan.lighting.specularModel) == SpecularModel::Blinn;
  nlohmann::ordered_json out;
  out["hit"] = probe.has_value();
  // Beyond the contract's keys, on hits and misses alike: how the pixel was drawn.
  out["shading"] = toString(shading);
  out["terms"] = termsName(plan.lighting.terms);
  if (probe) {
    out["u"] = probe->u;
    out["v"] = probe->v;
    out["position"] = toJson(probe->position);
    out["normal"] = toJson(probe->normal);
    nlohmann::ordered_json lights = nlohmann::ordered_json::array();
    for (const LightContribution& c : probe->lighting.lights) {
      nlohmann::ordered_json l;
      l["index"] = c.index;
      l["distance"] = c.distance;
      l["attenuation"] = c.attenuation;
      l["n_dot_l"] = c.nDotL;
      l["ambient"] = toJson(c.ambient);
      l["diffuse"] = toJson(c.diffuse);
      l["specular"] = toJson(c.specular);
      l["l"] = toJson(c.toLight);
      l[blinn ? "h" : "r"] = toJson(c.specularVector);
      l[blinn ? "n_dot_h" : "r_dot_v"] = c.specularBase;
      lights.push_back(l);
    }
    out["lights"] = lights;
    out["total"] = toJson(probe->lighting.total);
    out["pixel"] = pixel;
    // What explains the pixel in each mode.
    const glm::ivec3 expected(glm::round(probe->shaded * 255.0));
    out["expected_pixel"] = {expected.x, expected.y, expected.z};
    out["surface_normal"] = toJson(probe->surfaceNormal);
    out["emission"] = toJson(probe->lighting.emission);
    out["global_ambient"] = toJson(probe->lighting.globalAmbient);
    if (lobe) out["lobe"] = lobeJson(*lobe);
  } else {
    out["pixel"] = pixel;
  }
  return jsonText(out);
}

}  // namespace eggshade
