// The weather-map painter's canvas: the map on the CPU (R coverage, G precipitation, B type),
// painted with a round brush per channel and undone stroke by stroke. The map tiles, so a brush
// wraps around its edges as the clouds do.
#pragma once

#include <cstdint>
#include <vector>

#include "io/texture_files.h"

namespace nimbus {

struct Brush {
  int channel = 0;         // 0 coverage (R), 1 precipitation (G), 2 type (B)
  float radius = 24;       // texels, 1 to 256
  float strength = 0.25f;  // how far one dab moves a texel toward `value`, 0 to 1
  float softness = 0.5f;   // 0: hard edge; 1: fades from the centre to the rim
  float value = 1;         // what the brush paints toward, 0 to 1
};

class WeatherCanvas {
 public:
  // Starts from `map` (a readback of the generated map or a loaded weather image).
  void reset(Rgba8Image map);
  bool loaded() const { return !map_.pixels.empty(); }
  const Rgba8Image& map() const { return map_; }

  // A stroke: begin_stroke() keeps the map for undo, then dabs; end_stroke() when released.
  void begin_stroke();
  // One dab centred on (u, v) in 0..1 of the map (u east, v south, as the image's rows).
  void dab(float u, float v, const Brush& brush);
  void end_stroke() { in_stroke_ = false; }
  bool in_stroke() const { return in_stroke_; }
  // Back to the map before the last stroke; false when there is none.
  bool undo();
  size_t undo_depth() const { return undo_.size(); }

  // Bumps with every change: the demo rebuilds the frame with the new map when it moves.
  uint64_t generation() const { return generation_; }

  static constexpr size_t k_undo_levels = 32;

 private:
  Rgba8Image map_;
  std::vector<std::vector<uint8_t>> undo_;
  bool in_stroke_ = false;
  uint64_t generation_ = 0;
};

}  // namespace nimbus
