// Renders N frames of a scene without a window and reads the last one back to the host.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/scene.h"
#include "renderer/frame_graph.h"

namespace nimbus {

class Context;

struct RenderRequest {
  Scene scene;
  uint32_t width = 1280;
  uint32_t height = 720;
  uint32_t frames = 1;
  FrameOutput output = FrameOutput::Ldr;
  bool aliasing = true;
};

struct RenderResult {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint16_t> hdr;  // RGBA half floats, when output == Hdr
  std::vector<uint8_t> ldr;   // RGBA8 sRGB, when output == Ldr
  std::string plan;           // the compiled graph, as text
};

// Called after each frame with (frames done, total).
using ProgressFn = std::function<void(uint32_t, uint32_t)>;

RenderResult render_offscreen(const Context& context, const RenderRequest& request,
                              const ProgressFn& progress = {});

}  // namespace nimbus
