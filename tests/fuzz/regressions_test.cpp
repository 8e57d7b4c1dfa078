// Every input the scene fuzzer (tests/fuzz/scene_fuzzer.cpp) turned up, kept in
// tests/fuzz/regressions/ and held to the fuzzer's contract as an ordinary GPU-free test: the
// file is refused with one SceneError line that begins with its name (what `nimbus render
// --scene FILE` prints before exiting with code 2), or it loads and survives its own save.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/scene.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;

TEST(FuzzRegressions, EachIsRefusedCleanlyOrRoundTrips) {
  const fs::path dir = fs::path(NIMBUS_SOURCE_DIR) / "tests/fuzz/regressions";
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++cases;
    const std::string name = entry.path().string();
    try {
      const Scene scene = load_scene(entry.path());
      const std::string saved = scene_to_json(scene);
      EXPECT_EQ(scene_to_json(parse_scene(saved, "saved")), saved) << name;
    } catch (const SceneError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(name + ": ", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_GT(cases, 0) << "no regression cases in " << dir;
}

}  // namespace
}  // namespace nimbus
