// Parameter structs shared by C++ and GLSL: the single source of truth for everything pushed or
// uploaded to a shader. GLSL includes this file directly; C++ includes it and checks every size
// and offset with static_assert, so a reordered member fails the build instead of the picture.
//
// Layout rules: push constants use std430 and uniform buffers std140. Only vec4, vec2, float,
// int and uint appear, vec4s first, then vec2s, then scalars, so both rules give the C++ layout.
#ifndef NIMBUS_GPU_PARAMS_H
#define NIMBUS_GPU_PARAMS_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>
namespace nimbus::gpu {
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using uint = uint32_t;
#define NIMBUS_SIZE(T, bytes) static_assert(sizeof(T) == (bytes), #T " size differs from GLSL");
#define NIMBUS_OFFSET(T, member, bytes) \
  static_assert(offsetof(T, member) == (bytes), #T "." #member " offset differs from GLSL");
#else
#define NIMBUS_SIZE(T, bytes)
#define NIMBUS_OFFSET(T, member, bytes)
#endif

// Workgroup size of every 2D image pass.
#define NIMBUS_TILE 8

// placeholder_sky.comp: a sky gradient with a sun disc, drawn until the cloud model lands.
struct SkyParams {
  vec4 sun_direction;   // xyz: unit vector toward the sun (world, y up)
  vec4 camera_right;    // xyz: camera basis; w: tan(fov_y / 2) * aspect
  vec4 camera_up;       // w: tan(fov_y / 2)
  vec4 camera_forward;  // w: unused
  vec2 jitter;          // sub-pixel offset of this frame's samples, in pixels, [-0.5, 0.5)
  uint width;
  uint height;
};
NIMBUS_SIZE(SkyParams, 80)
NIMBUS_OFFSET(SkyParams, jitter, 64)
NIMBUS_OFFSET(SkyParams, width, 72)

// blur.comp: 3x3 tent filter.
struct BlurParams {
  uint width;
  uint height;
};
NIMBUS_SIZE(BlurParams, 8)

// accumulate.comp: running mean over frames, history = mix(history, current, weight).
struct AccumulateParams {
  float weight;  // 1 / (frame + 1) for a plain mean; 1 on the first frame
  uint width;
  uint height;
};
NIMBUS_SIZE(AccumulateParams, 12)

// tonemap.comp: exposure, Hable/Uncharted 2 filmic curve, sRGB encoding.
struct TonemapParams {
  float exposure;     // linear multiplier, (0, 100]
  float white_point;  // linear value mapped to white, Hable's W = 11.2
  uint width;
  uint height;
};
NIMBUS_SIZE(TonemapParams, 16)

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
