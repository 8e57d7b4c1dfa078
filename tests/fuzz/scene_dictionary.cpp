// Writes the libFuzzer dictionary of the scene format from the key table (scene_table.h), so
// the fuzzer knows every group and key name, each key's range ends, and JSON's tokens without a
// second list to keep in step. Usage: scene_dictionary OUTPUT.dict
#include <cstdio>
#include <initializer_list>

#include "shared/scene_table.h"

namespace {

// One dictionary entry: the text in double quotes, a JSON string's own quotes escaped.
void entry(std::FILE* out, const char* text, bool json_string) {
  std::fprintf(out, json_string ? "\"\\\"%s\\\"\"\n" : "\"%s\"\n", text);
}

void number(std::FILE* out, double v) {
  std::fprintf(out, "\"%.9g\"\n", v);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: scene_dictionary OUTPUT.dict\n");
    return 2;
  }
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out) {
    std::perror(argv[1]);
    return 1;
  }
#define NIMBUS_DICT_KEY(group, member, Type, label, unit, min, max, def, meaning) \
  entry(out, #member, true);                                                      \
  entry(out, #group "." #member, true);                                           \
  number(out, min);                                                               \
  number(out, max);
#define NIMBUS_DICT_GROUP(group, Struct, title) \
  entry(out, #group, true);                     \
  NIMBUS_SCENE_KEYS_##group(NIMBUS_DICT_KEY)
#define NIMBUS_DICT_TOP(group, title) NIMBUS_SCENE_KEYS_##group(NIMBUS_DICT_KEY)
  NIMBUS_SCENE_GROUPS(NIMBUS_DICT_GROUP, NIMBUS_DICT_TOP)
  entry(out, "description", true);
  entry(out, "weather_states", true);  // the one list: objects of weather.* fields and at_s
  entry(out, "at_s", true);
  for (const char* token : {"{", "}", "[", "]", ":", ",", "true", "false", "null", "-0", "1e309",
                            "1e-400", "0.5", "\\\\u0000", "\\\\n"})
    entry(out, token, false);
  return std::fclose(out) == 0 ? 0 : 1;
}
