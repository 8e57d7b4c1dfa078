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

// ---- noise baking ------------------------------------------------------------------------

// bake_base_noise.comp, bake_detail_noise.comp, bake_noise_2d.comp: level 0 of a tiling texture.
struct NoiseBakeParams {
  uint size;  // texels along each axis (the texture covers exactly one noise period)
  uint seed;
};
NIMBUS_SIZE(NoiseBakeParams, 8)

// downsample_3d.comp: mip level `level` (size `size`) as the 2x2x2 mean of level - 1.
struct DownsampleParams {
  uint size_x;
  uint size_y;
  uint size_z;
  uint level;
};
NIMBUS_SIZE(DownsampleParams, 16)

// weather.comp: coverage / precipitation / type from tiling noise.   [5.3]
struct WeatherParams {
  vec4 bias;  // x coverage, y precipitation, z type: added before clamping, each in [-1, 1]
  uint size;
  uint seed;
  float cells;  // noise cells across the map, [1, 64]
  float pad;
};
NIMBUS_SIZE(WeatherParams, 32)

// ---- frame parameters (uniform buffer, std140) ---------------------------------------------

// Optimisation switches (FrameParams.flags), all on by default.   [7.1-7.4]
#define NIMBUS_OPT_EARLY_TERMINATION 1u
#define NIMBUS_OPT_ADAPTIVE_STEPS 2u
#define NIMBUS_OPT_EMPTY_SPACE_SKIPPING 4u
#define NIMBUS_OPT_CHEAP_SAMPLING 8u
#define NIMBUS_OPT_CHEAP_LIGHTING 16u
#define NIMBUS_OPT_JITTER 32u
#define NIMBUS_OPT_TEMPORAL 64u  // quarter-resolution trace + reprojection   [8.2]
#define NIMBUS_OPT_GOD_RAYS 128u

// Debug views (FrameParams.debug_view / CompositeParams.debug_view).
#define NIMBUS_VIEW_NONE 0u
#define NIMBUS_VIEW_BASE_NOISE 1u
#define NIMBUS_VIEW_DETAIL_NOISE 2u
#define NIMBUS_VIEW_WEATHER 3u
#define NIMBUS_VIEW_DENSITY 4u
#define NIMBUS_VIEW_TRANSMITTANCE 5u
#define NIMBUS_VIEW_STEPS 6u
#define NIMBUS_VIEW_LIGHT_DENSITY 7u

// Everything the sky, cloud and composite passes read. Units: metres; world frame x east, y up,
// z south; the camera stands above (0, 0) at its altitude; the earth's centre is (0, -R, 0).
struct FrameParams {
  vec4 camera_position;  // xyz; w: altitude above ground
  vec4 camera_right;     // xyz; w: tan(fov_y / 2) * aspect
  vec4 camera_up;        // xyz; w: tan(fov_y / 2)
  vec4 camera_forward;   // xyz; w: unused
  vec4 sun_direction;    // xyz toward the sun; w: cos of the sun disc's angular radius
  vec4 sun_radiance;     // rgb: sunlight after the atmosphere (reddens at low sun)
  vec4 ambient_top;      // rgb: sky light on cloud tops (zenith sky)
  vec4 ambient_bottom;   // rgb: light on cloud bases (horizon sky and ground bounce)
  vec4 shell;            // x bottom, y top (m above ground), z max march distance, w haze distance
  vec4 wind;             // xy: cloud offset (x, z) at this time; z: skew at the top; w: updraft
  vec4 wind_direction;   // xy: unit (x, z) downwind; zw: unused
  vec4 cloud;            // x coverage scale, y density scale, z extinction per metre, w erosion
  vec4 light;            // x HG g, y silver intensity, z silver spread, w powder strength
  vec4 light2;           // x ambient strength, y precipitation absorption, z light cone (m),
                         // w multiple-scattering strength
  vec4 noise_scale;      // 1 / period (m) of: x base, y detail, z weather map, w curl
  vec4 noise2;           // x curl strength (m), y cirrus altitude, z cirrus coverage, w 1 / cirrus period
  vec4 march;            // x min steps, y max steps, z horizon ray length (m), w: unused
  vec4 ground;           // rgb: ground / ocean albedo; w: unused
  // The previous frame's camera and wind, kept from when that frame was rendered (not
  // recomputed), for reprojection.
  vec4 prev_camera_position;
  vec4 prev_camera_right;
  vec4 prev_camera_up;
  vec4 prev_camera_forward;
  vec4 prev_wind;        // xy: the previous frame's cloud offset
  vec4 temporal;         // x: history blend of a traced pixel, y: clip box size (sigmas),
                         // z: 1 when history exists, w: unused
  vec4 god_rays;         // x strength, y decay per sample, z samples, w: sun on screen (0/1)
  vec4 sun_screen;       // xy: the sun's position in uv; zw: unused
  vec2 jitter;           // x: ray-start offset in steps, [0, 1); y: unused
  uint flags;            // NIMBUS_OPT_* bits
  uint debug_view;       // NIMBUS_VIEW_*
  uint width;            // full-resolution output
  uint height;
  uint frame;
  uint trace_scale;      // 1: every pixel traced; 2: one pixel of each 2x2 block
  uint trace_offset_x;   // the block's pixel traced this frame, rotating over 4 frames
  uint trace_offset_y;
  uint pad0;
  uint pad1;
};
NIMBUS_SIZE(FrameParams, 464)
NIMBUS_OFFSET(FrameParams, ground, 272)
NIMBUS_OFFSET(FrameParams, prev_camera_position, 288)
NIMBUS_OFFSET(FrameParams, sun_screen, 400)
NIMBUS_OFFSET(FrameParams, jitter, 416)
NIMBUS_OFFSET(FrameParams, flags, 424)
NIMBUS_OFFSET(FrameParams, frame, 440)
NIMBUS_OFFSET(FrameParams, trace_offset_y, 452)

// Work counted by the cloud pass (storage buffer), to check what each optimisation saves.
struct CloudCounters {
  uint rays;             // pixels whose ray crossed the shell
  uint steps;            // march iterations
  uint density_samples;  // full density evaluations (with detail noise)
  uint cheap_samples;    // base-only evaluations
  uint light_samples;    // light-cone samples
  uint pad0;
  uint pad1;
  uint pad2;
};
NIMBUS_SIZE(CloudCounters, 32)

// composite.comp
struct CompositeParams {
  vec4 god_ray_color;  // rgb: sunlight the rays carry; w: unused
  uint width;
  uint height;
  uint debug_view;
  uint pad;
};
NIMBUS_SIZE(CompositeParams, 32)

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
  uint raw;  // 1: debug views, already in [0, 1]: sRGB-encode only
  uint pad0;
  uint pad1;
  uint pad2;
};
NIMBUS_SIZE(TonemapParams, 32)

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
