// Lightning on the CPU: when each bolt strikes (a seeded schedule), how bright its flash is at a
// time after the strike (the envelope), where it stands, and the FrameParams block the trace and
// the reprojection read. Everything is a function of the scene keys and the scene time only, so
// a frame's flashes are the same in every run and at every frame rate.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "io/scene.h"
#include "shared/gpu_params.h"

namespace nimbus {

// A flash lasts this long after its strike (s) and is exactly dark after it; strikes of one bolt
// are at least this far apart, so a bolt has one flash at a time.
inline constexpr double k_flash_s = 0.3;

// Brightness of a flash `t` seconds after its strike, in [0, 1]: a first stroke that rises in
// 4 ms, 1 to 3 weaker restrikes 25-50 ms apart (the flicker; `strike` seeds their number, times
// and strengths), each decaying with a 50 ms time constant, and a dim continuing glow; 0 before
// the strike and from k_flash_s on.
float flash_envelope(double t, uint32_t strike);

// One strike of a bolt: when, where (world metres, inside the cloud shell) and its seed.
struct Strike {
  double time_s = 0;
  glm::vec3 position{0.0f};
  uint32_t seed = 0;
};

// The latest strike of bolt `bolt` (0 .. NIMBUS_MAX_BOLTS - 1) at or before `time_s`. Each bolt
// strikes once per slot of NIMBUS_MAX_BOLTS * 60 / rate_per_min seconds, at a seeded time within
// it, at a seeded point of the disc of lightning.radius_km around the cell centre, 20-50% of
// the way up the cloud shell (where charge separates inside a storm cloud).
Strike latest_strike(const Scene& scene, uint32_t bolt, double time_s);

// Linear RGB of a black body at `kelvin`, scaled to luminance 1 (Planck's law at 610, 550 and
// 465 nm: a tint, not colorimetry).
glm::vec3 blackbody_color(float kelvin);

// The lightning block of FrameParams at the scene's time (all zero when lightning is off). The
// previous frame's intensities are this frame's until link_previous() sets them.
gpu::LightningBlock make_lightning_block(const Scene& scene);

}  // namespace nimbus
