// The linear (HDR) frame of a scene as floats, for GPU tests that measure light rather than
// compare bytes: every pixel traced (temporal off), read back from the half-float output.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/packing.hpp>

#include <vector>

#include "gpu_test_support.h"
#include "renderer/renderer.h"

namespace nimbus::testing {

// One renderer for the whole test binary, with validation and synchronization validation on.
inline Renderer& hdr_renderer() {
  static Renderer r(validated_context());
  return r;
}

inline double luminance(glm::vec3 c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

struct Hdr {
  uint32_t w = 0, h = 0;
  std::vector<glm::vec3> pixels;
  glm::vec3 at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * w + x]; }
  // Mean luminance of the columns [x0, x1).
  double columns(uint32_t x0, uint32_t x1) const {
    double sum = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = x0; x < x1; ++x) sum += luminance(at(x, y));
    return sum / (double(h) * (x1 - x0));
  }
};

// The linear frame after `frames` frames.
inline Hdr render_hdr(Scene scene, uint32_t w, uint32_t h, uint32_t frames = 1) {
  scene.temporal.enabled = false;
  RenderResult r = hdr_renderer().render({.frame = {.scene = scene, .width = w, .height = h},
                                          .frames = frames,
                                          .output = FrameOutput::Hdr});
  Hdr out{w, h, {}};
  for (size_t i = 0; i < size_t(w) * h; ++i)
    out.pixels.emplace_back(glm::unpackHalf1x16(r.hdr[i * 4]),
                            glm::unpackHalf1x16(r.hdr[i * 4 + 1]),
                            glm::unpackHalf1x16(r.hdr[i * 4 + 2]));
  return out;
}

}  // namespace nimbus::testing
