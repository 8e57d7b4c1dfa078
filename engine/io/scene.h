// Scenes: JSON files of named parameters. Every parameter has a documented unit, range and
// default in one table (scene_table.h); `nimbus scene-keys` prints it as Markdown for
// docs/scenes.md.
// A scene can be three lines, and a typo, a wrong type or an out-of-range value is an error that
// names the file, the key and the range.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shared/scene_table.h"

namespace nimbus {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One member per row of the key table (scene_table.h), grouped as the keys are; defaults,
// units and ranges live there too, and scene_defaults() fills them in.
#define NIMBUS_SCENE_TYPE_Number float
#define NIMBUS_SCENE_TYPE_Integer float  // whole numbers are floats: the shaders read them so
#define NIMBUS_SCENE_TYPE_Switch bool
#define NIMBUS_SCENE_TYPE_Text std::string
#define NIMBUS_SCENE_TYPE_Choice std::string
#define NIMBUS_SCENE_MEMBER(group, member, Type, ...) NIMBUS_SCENE_TYPE_##Type member{};
#define NIMBUS_SCENE_STRUCT(group, Struct, title)  \
  struct Struct {                                  \
    NIMBUS_SCENE_KEYS_##group(NIMBUS_SCENE_MEMBER) \
  } group{};
#define NIMBUS_SCENE_TOP(group, title) NIMBUS_SCENE_KEYS_##group(NIMBUS_SCENE_MEMBER)

struct WeatherState;  // below: it holds a Scene::Weather

struct Scene {
  std::string description;
  std::filesystem::path folder;  // where the scene file is: relative paths resolve from here
  NIMBUS_SCENE_GROUPS(NIMBUS_SCENE_STRUCT, NIMBUS_SCENE_TOP)
  // The scene file's "weather_states" (io/weather_states.h): empty, the weather.* keys alone.
  std::vector<WeatherState> weather_states;
};

// One entry of a scene's "weather_states": the weather map it begins to blend in at `at_s` (in
// full weather.transition_s later; the first state holds from the start). `weather` is the scene's
// weather.* keys with the state's own fields over them; an `image` in it is the map, else the other
// fields generate one.
struct WeatherState {
  float at_s = 0;
  Scene::Weather weather;
};

#undef NIMBUS_SCENE_TOP
#undef NIMBUS_SCENE_STRUCT
#undef NIMBUS_SCENE_MEMBER
#undef NIMBUS_SCENE_TYPE_Text
#undef NIMBUS_SCENE_TYPE_Choice
#undef NIMBUS_SCENE_TYPE_Switch
#undef NIMBUS_SCENE_TYPE_Integer
#undef NIMBUS_SCENE_TYPE_Number

enum class SceneKeyType { Number, Integer, Switch, Text };

struct SceneKey {
  std::string key;    // dotted path: "sun.elevation_deg"
  std::string group;  // the key's group in the table: "sun" (the prefix; "time" for time_s)
  std::string label;  // short human name: "elevation"
  SceneKeyType type;
  std::string unit;
  double min, max;           // Number, Integer
  double default_number;     // Number, Integer
  bool default_switch;       // Switch
  std::string default_text;  // Text
  std::string description;
  std::vector<std::string> choices = {};  // a Text key must be one of these (a Choice row)
};

// Every key a scene may set, in documentation order.
const std::vector<SceneKey>& scene_keys();

// The key groups in documentation order, with a title for panels ("god_rays": "God rays").
struct SceneKeyGroup {
  std::string name;
  std::string title;
};
const std::vector<SceneKeyGroup>& scene_key_groups();

// Every key at its documented default.
Scene scene_defaults();

// Parses scene JSON over the defaults; `origin` names the source in errors. Every problem is a
// SceneError beginning "ORIGIN: ": invalid JSON (numbers beyond a double, like 1e309, too), a
// key given twice (in one object, or nested and dotted), an unknown key, a wrong type, a value
// outside its range.
Scene parse_scene(std::string_view json_text, const std::string& origin);

// Applies `--set key=value` overrides in order, over a loaded scene. VALUE is read as JSON
// (0.3, true, "text"); a value that is not JSON is taken as text, so `weather.image=w.png` needs
// no quotes. Every value passes the same checks, with the same messages, as the key in a file;
// errors begin "--set: ". A relative text path is taken from the working directory.
void apply_overrides(Scene& scene, const std::vector<std::string>& overrides);

// A scene file is a regular file of at most this many bytes (the shipped ones are under 2 KiB):
// anything else is refused before it is read.
constexpr uint64_t k_max_scene_file_bytes = 1 << 20;

// Reads and parses a scene file; throws SceneError naming the file when it is missing,
// unreadable, a folder, a FIFO or device, larger than k_max_scene_file_bytes, or a bad scene.
Scene load_scene(const std::filesystem::path& path);
// The scene used when none is given (scenes/cumulus.json, embedded at build time).
Scene default_scene();
// An embedded shipped scene by name ("rain"); throws SceneError listing the names if unknown.
Scene embedded_scene(const std::string& name);
std::vector<std::string> embedded_scene_names();

// The scene as it stands at `frame` of its camera path (camera moved, time advanced).
Scene scene_at_frame(const Scene& scene, uint64_t frame);

// The scene as JSON with every key (for saving from the demo, and round-trip tests).
std::string scene_to_json(const Scene& scene);

// The field behind a key, for editors (the demo's panels); null if the key is of another type.
float* scene_number(Scene& scene, const std::string& key);
bool* scene_switch(Scene& scene, const std::string& key);
std::string* scene_text(Scene& scene, const std::string& key);

// Markdown table of scene_keys(), for docs.
std::string scene_keys_markdown();

// A key's range and default as the docs write them ("0 – 2", "4 – 512, whole", "true / false").
std::string scene_key_range(const SceneKey& key);
std::string scene_key_default(const SceneKey& key);
// What an editor shows on hover: the meaning, then the key, its range with the unit, and its
// default, e.g. "scales the weather map's coverage\nclouds.coverage: 0 – 2 x, default 1".
std::string scene_key_tooltip(const SceneKey& key);

}  // namespace nimbus
