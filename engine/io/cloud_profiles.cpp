#include "io/cloud_profiles.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "io/input_file.h"
#include "nimbus_profiles.h"

namespace nimbus {
namespace {
using nlohmann::json;

// The keys an object may have; anything else is a typo, reported rather than ignored.
void check_keys(const json& object, const std::set<std::string>& allowed, const std::string& at) {
  for (const auto& [key, value] : object.items())
    if (!allowed.count(key)) throw SceneError(at + ": unknown field '" + key + "'");
}

std::string shortest(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

float number_in(const json& object, const std::string& key, float lo, float hi,
                const std::string& at) {
  if (!object.contains(key)) throw SceneError(at + ": missing field '" + key + "'");
  const json& v = object.at(key);
  if (!v.is_number()) throw SceneError(at + "." + key + ": must be a number");
  const double d = v.get<double>();
  if (!(d >= lo && d <= hi))
    throw SceneError(at + "." + key + ": " + v.dump() + " is outside [" + shortest(lo) + ", " +
                     shortest(hi) + "]");
  return static_cast<float>(d);
}

const json& array_of(const json& object, const std::string& key, size_t lo, size_t hi,
                     const std::string& at) {
  if (!object.contains(key)) throw SceneError(at + ": missing field '" + key + "'");
  const json& v = object.at(key);
  if (!v.is_array()) throw SceneError(at + "." + key + ": must be an array");
  if (v.size() < lo || v.size() > hi)
    throw SceneError(at + "." + key + ": has " + std::to_string(v.size()) + " entries, allowed " +
                     std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

CloudGenus parse_genus(const json& g, const std::string& at) {
  if (!g.is_object()) throw SceneError(at + ": a genus must be an object");
  check_keys(g, {"name", "type", "points"}, at);
  CloudGenus genus;
  if (!g.contains("name") || !g.at("name").is_string() || g.at("name").get<std::string>().empty())
    throw SceneError(at + ": missing field 'name' (a non-empty string)");
  genus.name = g.at("name").get<std::string>();
  const std::string here = at + " (" + genus.name + ")";
  genus.type = number_in(g, "type", 0, 1, here);
  const json& points = array_of(g, "points", 2, k_max_profile_points, here);
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string p_at = here + ".points[" + std::to_string(i) + "]";
    if (!points[i].is_object()) throw SceneError(p_at + ": a point must be an object");
    check_keys(points[i], {"height", "density", "erosion"}, p_at);
    ProfilePoint p{number_in(points[i], "height", 0, 1, p_at),
                   number_in(points[i], "density", 0, 1, p_at),
                   number_in(points[i], "erosion", 0, 1, p_at)};
    if (i > 0 && !(p.height > genus.points.back().height))
      throw SceneError(p_at + ": heights must increase (" + json(p.height).dump() + " after " +
                       json(genus.points.back().height).dump() + ")");
    genus.points.push_back(p);
  }
  return genus;
}

// A profile's value at `height`: linear between its points, the end values beyond them.
ProfileSample evaluate(const std::vector<ProfilePoint>& points, float height) {
  if (height <= points.front().height) return {points.front().density, points.front().erosion};
  for (size_t i = 1; i < points.size(); ++i) {
    const ProfilePoint &a = points[i - 1], &b = points[i];
    if (height <= b.height) {
      const float t = (height - a.height) / (b.height - a.height);
      return {std::lerp(a.density, b.density, t), std::lerp(a.erosion, b.erosion, t)};
    }
  }
  return {points.back().density, points.back().erosion};
}

std::string embedded_table(const std::filesystem::path& relative) {
  if (relative.parent_path() != "profiles" || relative.extension() != ".json") return {};
  return std::string(nimbus::profiles::text(relative.stem().string()));
}
}  // namespace

ProfileTable parse_profile_table(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos) throw SceneError(source + ": invalid JSON: a NUL byte");
  const json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) throw SceneError(source + ": invalid JSON");
  if (!doc.is_object()) throw SceneError(source + ": a profile table must be a JSON object");
  check_keys(doc, {"description", "genera"}, source);
  ProfileTable table;
  if (doc.contains("description")) {
    if (!doc.at("description").is_string())
      throw SceneError(source + ".description: must be a string");
    table.description = doc.at("description").get<std::string>();
  }
  const json& genera = array_of(doc, "genera", 1, k_max_genera, source);
  for (size_t i = 0; i < genera.size(); ++i) {
    CloudGenus g = parse_genus(genera[i], source + ": genera[" + std::to_string(i) + "]");
    if (!table.genera.empty() && !(g.type > table.genera.back().type))
      throw SceneError(source + ": genera[" + std::to_string(i) + "] (" + g.name +
                       "): types must increase (" + json(g.type).dump() + " after " +
                       json(table.genera.back().type).dump() + ")");
    table.genera.push_back(std::move(g));
  }
  return table;
}

ProfileTable load_profile_table(const Scene& scene) {
  const std::filesystem::path relative = scene.clouds.profiles;
  const std::filesystem::path path = scene.folder / relative;
  std::error_code ec;
  const std::string shipped = embedded_table(relative);
  if (std::filesystem::exists(path, ec) || shipped.empty()) {
    std::string text;
    try {
      text = InputFile(path, "profile table", k_max_scene_file_bytes).read_all();
    } catch (const IoError& e) {
      throw SceneError(std::string("clouds.profiles: ") + e.what());
    }
    return parse_profile_table(text, "profile table '" + path.string() + "'");
  }
  return parse_profile_table(shipped, "scenes/" + relative.generic_string());
}

std::vector<std::string> shipped_profile_tables() {
  std::vector<std::string> out;
  for (std::string_view n : nimbus::profiles::names()) out.emplace_back(n);
  return out;
}

ProfileSample sample_profile_table(const ProfileTable& table, float type, float height) {
  const std::vector<CloudGenus>& g = table.genera;
  if (type <= g.front().type) return evaluate(g.front().points, height);
  if (type >= g.back().type) return evaluate(g.back().points, height);
  size_t i = 1;
  while (type > g[i].type) ++i;
  const CloudGenus &a = g[i - 1], &b = g[i];
  const float t = (type - a.type) / (b.type - a.type);
  if (a.points.size() == b.points.size()) {
    std::vector<ProfilePoint> moved(a.points.size());
    for (size_t k = 0; k < moved.size(); ++k)
      moved[k] = {std::lerp(a.points[k].height, b.points[k].height, t),
                  std::lerp(a.points[k].density, b.points[k].density, t),
                  std::lerp(a.points[k].erosion, b.points[k].erosion, t)};
    return evaluate(moved, height);
  }
  const ProfileSample pa = evaluate(a.points, height), pb = evaluate(b.points, height);
  return {std::lerp(pa.density, pb.density, t), std::lerp(pa.erosion, pb.erosion, t)};
}

}  // namespace nimbus
