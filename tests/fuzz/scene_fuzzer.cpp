// libFuzzer entry point: any bytes as the text of a scene file. The loader's contract is that it
// either returns a scene or throws SceneError with one line beginning with the file's name; any
// other exception, a crash, a sanitizer report or a hang is a bug. A scene it accepts must also
// survive its own save: parsing scene_to_json(scene) gives a scene that saves to the same JSON.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "io/scene.h"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scene_fuzzer: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string origin = "fuzz.json";
  nimbus::Scene scene;
  try {
    scene = nimbus::parse_scene(text, origin);
  } catch (const nimbus::SceneError& e) {
    const std::string message = e.what();
    if (message.rfind(origin + ": ", 0) != 0) fail("an error without the file's name", message);
    if (message.find('\n') != std::string::npos) fail("an error of more than one line", message);
    return 0;
  }
  const std::string saved = nimbus::scene_to_json(scene);
  try {
    if (nimbus::scene_to_json(nimbus::parse_scene(saved, "saved")) != saved)
      fail("a saved scene loads differently", saved);
  } catch (const nimbus::SceneError& e) {
    fail("a saved scene does not load", std::string(e.what()) + "\n" + saved);
  }
  return 0;
}
