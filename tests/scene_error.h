// The one line a scene text is refused with, for the scene loader's tests; empty when it loads.
#pragma once

#include <string>

#include "io/scene.h"

namespace nimbus {

inline std::string error_of(const std::string& json) {
  try {
    parse_scene(json, "test.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace nimbus
