// `nimbus demo --soak SEED`: the events a soak run drives through the demo, from a seeded
// generator, so a failing run can be repeated exactly. The run is a series of cycles of
// k_cycle_frames frames; each starts back at the base size and scene, samples the resident
// memory once the rebuilt frame has settled (every sample is taken in the same state, so they
// compare), then resizes, minimises and reloads scenes at random.
#pragma once

#include <cstdint>

namespace nimbus {

struct SoakEvent {
  enum Kind { None, BackToBase, SampleMemory, Resize, Minimise, LoadScene };
  Kind kind = None;
  uint32_t width = 0, height = 0;  // Resize: 64 to 160 by 36 to 100
  uint32_t scene = 0;              // LoadScene: index into the shipped scenes
};

class SoakScript {
 public:
  static constexpr uint64_t k_cycle_frames = 200;
  static constexpr uint64_t k_sample_frame = 30;   // in the cycle: base state since frame 0
  static constexpr uint64_t k_events_from = 40;    // in the cycle: random events from here
  static constexpr uint32_t k_resize_odds = 25;    // 1 in 25 frames resizes,
  static constexpr uint32_t k_minimise_odds = 80;  // 1 in 80 minimises (restored 3 frames on),
  static constexpr uint32_t k_scene_odds = 60;     // 1 in 60 loads another shipped scene

  SoakScript(uint32_t seed, uint32_t scene_count);
  // The event of `frame`; call once per frame, in order.
  SoakEvent at(uint64_t frame);

 private:
  uint32_t next();  // xorshift32: the same sequence on every platform
  uint32_t state_;
  uint32_t scene_count_;
};

}  // namespace nimbus
