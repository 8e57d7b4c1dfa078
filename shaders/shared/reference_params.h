// Push constants of the path-traced reference (reference.comp, passes/reference_pass.h). Beside
// gpu_params.h, whose layout rules it follows (vec4s first, then scalars), so the real-time
// frame's parameter blocks stay untouched by it.
#ifndef NIMBUS_REFERENCE_PARAMS_H
#define NIMBUS_REFERENCE_PARAMS_H
#include "shared/gpu_params.h"

#ifdef __cplusplus
namespace nimbus::gpu {
#endif

struct ReferenceParams {
  // rgb: radiance of the uniform environment of the white-furnace mode (scene units); w: 1 turns
  // that mode on (no sun, no sky, no air, albedo 1: every path must return the environment).
  vec4 environment;
  uint width;
  uint height;
  uint first_sample;  // index of this dispatch's first sample (seeds; resumed runs go on from
                      // theirs)
  uint samples;       // samples per pixel this dispatch adds, 1 or more
  uint max_bounces;   // scattering events a path may have, 1 (single scattering) or more
  uint first;         // 1: the first dispatch, which ignores the previous sum
  uint sky_light;     // 1: the sky lights paths that leave the shell after scattering; 0: sun only
  // 1 / the integral over the sphere of the model's phase (cloud_phase, the larger of two HG
  // lobes: 1 without the silver lobe, more with it), so the reference's phase integrates to 1.
  float phase_scale;
};
NIMBUS_SIZE(ReferenceParams, 48)

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
