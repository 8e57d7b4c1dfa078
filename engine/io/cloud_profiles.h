// Cloud-genus profile tables: per genus, where it sits on the weather map's type channel and how
// its density and its detail erosion change over relative height in the cloud shell. A table is
// a JSON file (scenes/profiles/*.json, docs/cloud-model.md); renderer/profile_lut.h bakes it
// into the texture the shaders sample.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/scene.h"

namespace nimbus {

// One control point of a profile: at relative height `height` in [0, 1] (0 the shell's bottom),
// the height gradient `density` in [0, 1] and the erosion multiplier `erosion` in [0, 1]
// (scales clouds.erosion: 0 smooth, 1 the scene's erosion). Linear in between.
struct ProfilePoint {
  float height = 0, density = 0, erosion = 1;
};

// A genus: its name, its type (position on the weather map's B channel, [0, 1]) and 2 to
// k_max_profile_points control points in increasing height.
struct CloudGenus {
  std::string name;
  float type = 0;
  std::vector<ProfilePoint> points;
};

// 1 to k_max_genera genera in increasing type.
struct ProfileTable {
  std::string description;
  std::vector<CloudGenus> genera;
};

constexpr size_t k_max_genera = 16;
constexpr size_t k_max_profile_points = 16;

// Parses and checks a table; `source` names it in messages. Throws SceneError naming the source
// and the field: not JSON, a missing or unknown field, a value out of range, heights or types
// not increasing, too few or too many genera or points.
ProfileTable parse_profile_table(const std::string& json, const std::string& source);

// The table a scene names in clouds.profiles: the file relative to the scene's folder, or, for a
// shipped scene (no folder) or a path that is not there, the shipped table `profiles/NAME.json`.
// Throws SceneError when there is none or it is not a valid table. Only for a non-empty key.
ProfileTable load_profile_table(const Scene& scene);

// The names of the shipped tables (scenes/profiles/*.json without the extension).
std::vector<std::string> shipped_profile_tables();

// The table's profile at `type` in [0, 1], at `height` in [0, 1]: (density, erosion). Between
// two genera with the same number of points the points themselves move (a layer rises rather
// than fading out in one place and in at another, as the classic gradients do); otherwise the
// two profiles' values blend. Outside the first and last genus, the nearest one.
struct ProfileSample {
  float density, erosion;
};
ProfileSample sample_profile_table(const ProfileTable& table, float type, float height);

}  // namespace nimbus
