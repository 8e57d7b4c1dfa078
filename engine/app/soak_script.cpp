#include "app/soak_script.h"

namespace nimbus {

SoakScript::SoakScript(uint32_t seed, uint32_t scene_count)
    : state_(seed * 2654435761u + 0x9e3779b9u), scene_count_(scene_count) {
  if (state_ == 0) state_ = 1;  // xorshift's one fixed point
}

uint32_t SoakScript::next() {
  state_ ^= state_ << 13;
  state_ ^= state_ >> 17;
  state_ ^= state_ << 5;
  return state_;
}

SoakEvent SoakScript::at(uint64_t frame) {
  const uint64_t in_cycle = frame % k_cycle_frames;
  if (in_cycle == 0) return {.kind = SoakEvent::BackToBase};
  if (in_cycle == k_sample_frame) return {.kind = SoakEvent::SampleMemory};
  if (in_cycle < k_events_from) return {};
  const uint32_t roll = next();
  if (roll % k_resize_odds == 0)
    return {.kind = SoakEvent::Resize, .width = 64 + next() % 97, .height = 36 + next() % 65};
  if ((roll / k_resize_odds) % k_minimise_odds == 0) return {.kind = SoakEvent::Minimise};
  if ((roll / (k_resize_odds * k_minimise_odds)) % k_scene_odds == 0 && scene_count_)
    return {.kind = SoakEvent::LoadScene, .scene = next() % scene_count_};
  return {};
}

}  // namespace nimbus
