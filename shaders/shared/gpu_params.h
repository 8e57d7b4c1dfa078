// Parameter structs shared by C++ and GLSL: the single source of truth for everything pushed or
// uploaded to a shader. GLSL includes this file directly; C++ includes it and checks every size
// and offset with static_assert, so a reordered member fails the build instead of the picture.
//
// Layout rules: push constants use std430 and uniform buffers std140. The push-constant structs
// hold only vec4, vec2, float and uint, vec4s first, then vec2s, then scalars, so both rules give
// the C++ layout. FrameParams (a uniform buffer) is made of named blocks, one per concern, each a
// NIMBUS_BLOCK (16-byte aligned in C++, as std140 aligns a struct) of 16-byte rows: a vec3 and a
// float, a vec4, two vec2s or four scalars. Every field's offset is asserted below.
#ifndef NIMBUS_GPU_PARAMS_H
#define NIMBUS_GPU_PARAMS_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>
#define NIMBUS_SIZE(T, bytes) static_assert(sizeof(T) == (bytes), #T " size differs from GLSL");
#define NIMBUS_OFFSET(T, member, bytes) \
  static_assert(offsetof(T, member) == (bytes), #T "." #member " offset differs from GLSL");
#define NIMBUS_BLOCK(name) struct alignas(16) name
#define NIMBUS_UINT_CONSTANT(name, value) inline constexpr uint32_t name = value;
#else
#define NIMBUS_SIZE(T, bytes)
#define NIMBUS_OFFSET(T, member, bytes)
#define NIMBUS_BLOCK(name) struct name
#define NIMBUS_UINT_CONSTANT(name, value) const uint name = value;
#endif

#include "shared/scene_table.h"

// ---- lists shared by the shaders and the program ---------------------------------------------
// Each list is written once, here; the constants below and the C++ tables (the scene switches
// and debug view names, renderer/frame_params.h) are generated from it.

// Switches the shaders read from FrameParams.flags, one row each:
//   X(NAME, group, key, bit, "benchmark row")
// NIMBUS_OPT_NAME is the flag; the scene switch `group.key` sets it. A row with a benchmark name
// is one of the optimisations: `nimbus bench` measures each alone, in this order, then all but
// temporal reprojection, then all. The first six are the thesis's [7.1-7.4, 8.2]; the light
// volume (the light cone baked once per frame, light_volume.comp) is Nimbus's own. It also picks
// the trace's shader (clouds_light_volume), so the graph is built from it.
// clang-format off
#define NIMBUS_SWITCHES(X) \
  X(CHEAP_SAMPLING, optimise, cheap_sampling, 8u, "cheap sampling") \
  X(CHEAP_LIGHTING, optimise, cheap_lighting, 16u, "cheap lighting") \
  X(TEMPORAL, temporal, enabled, 64u, "temporal reprojection") \
  X(ADAPTIVE_STEPS, optimise, adaptive_steps, 2u, "adaptive steps") \
  X(EARLY_TERMINATION, optimise, early_termination, 1u, "early termination") \
  X(EMPTY_SPACE_SKIPPING, optimise, empty_space_skipping, 4u, "empty-space skipping") \
  X(LIGHT_VOLUME, optimise, light_volume, 256u, "light volume") \
  X(JITTER, march, jitter, 32u, "") \
  X(GOD_RAYS, god_rays, enabled, 128u, "")

// Debug views (FrameParams.debug_view, CompositeParams.debug_view): X(NAME, name, value), the
// values 0, 1, 2, ... in order. NIMBUS_VIEW_NAME is the value; `--debug-view` takes the name
// with '-' for '_' (base-noise), the demo shows it with spaces.
#define NIMBUS_DEBUG_VIEWS(X) \
  X(NONE, none, 0u) \
  X(BASE_NOISE, base_noise, 1u) \
  X(DETAIL_NOISE, detail_noise, 2u) \
  X(WEATHER, weather, 3u) \
  X(DENSITY, density, 4u) \
  X(TRANSMITTANCE, transmittance, 5u) \
  X(STEPS, steps, 6u) \
  X(LIGHT_DENSITY, light_density, 7u)
// clang-format on

#define NIMBUS_SWITCH_CONSTANT(NAME, group, key, bit, bench) \
  NIMBUS_UINT_CONSTANT(NIMBUS_OPT_##NAME, bit)
#define NIMBUS_VIEW_CONSTANT(NAME, name, value) NIMBUS_UINT_CONSTANT(NIMBUS_VIEW_##NAME, value)
NIMBUS_SWITCHES(NIMBUS_SWITCH_CONSTANT)
NIMBUS_DEBUG_VIEWS(NIMBUS_VIEW_CONSTANT)
#undef NIMBUS_VIEW_CONSTANT
#undef NIMBUS_SWITCH_CONSTANT

#ifdef __cplusplus
namespace nimbus::gpu {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uint = uint32_t;
#endif

// Workgroup size of every 2D image pass.
#define NIMBUS_TILE 8
// The cloud trace's workgroup (defines, so a build can try another: -DNIMBUS_TRACE_GROUP_X=..,
// -DNIMBUS_TRACE_GROUP_Y=.., each on its own).
// Measured on lavapipe at 640x360 (CPU ms/frame, docs/benchmarks.md): 8x8, 16x8, 32x4 and 16x4
// within 4% of each other; 4x16 2x and 2x32 3.5x slower (lavapipe's 8-wide SIMD rows half or
// quarter full).
#ifndef NIMBUS_TRACE_GROUP_X
#define NIMBUS_TRACE_GROUP_X 8
#endif
#ifndef NIMBUS_TRACE_GROUP_Y
#define NIMBUS_TRACE_GROUP_Y 8
#endif

// Workgroup size of every 3D image pass (the light volume, the noise bakes and their mips): a
// row of 8 along x, 8 rows along y, one slice. lavapipe fills its 8-wide SIMD rows along x, so a
// 4x4x4 group ran half of its lanes empty: the light volume at 1280x720 (106x16x106 texels)
// took 35 ms with 4x4x4, 18.2-19.6 ms with 8x8x1, 8x1x8, 16x4x1, 64x1x1 or 8x4x2.
#define NIMBUS_VOLUME_GROUP_X 8
#define NIMBUS_VOLUME_GROUP_Y 8
#define NIMBUS_VOLUME_GROUP_Z 1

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

// fetch_probe.comp (nimbus bench): `fetches` trilinear fetches per invocation from a 3D volume,
// along a straight walk (coherent, as a ray march reads) or at hashed positions (random);
// fetch_probe_2d.comp: bilinear ones from a 2D texture along the walk's xy (`random` unused).
struct FetchProbeParams {
  vec4 step;     // xyz: texture-space step between one walk's fetches; w unused
  vec2 spacing;  // texture-space offset between neighbouring invocations' walks (x, y)
  uint width;    // invocations along x and y; the sums buffer holds width * height floats
  uint height;
  uint fetches;  // per invocation
  uint random;   // 0: coherent walk, 1: hashed positions
  float lod;     // mip level fetched (0: full size; 2: a 128^3 volume's 32^3 level)
  uint pad0;
};
NIMBUS_SIZE(FetchProbeParams, 48)

// weather.comp: coverage / precipitation / type from tiling noise.   [5.3]
struct WeatherParams {
  vec4 bias;  // x coverage, y precipitation, z type: added before clamping, each in [-1, 1]
  uint size;
  uint seed;
  float cells;  // noise cells across the map, [1, 64]
  uint row;     // first row written: 0 for the map, a state's band in the weather-state atlas
};
NIMBUS_SIZE(WeatherParams, 32)

// weather_blend.comp: the weather map between two states of the weather-state atlas (state i in
// rows [i * size, (i + 1) * size)).
struct WeatherBlendParams {
  uint size;       // texels a side of each state's map and of the blended map
  uint from_row;   // first atlas row of the state being replaced
  uint to_row;     // first atlas row of the state arriving
  float progress;  // of the transition, [0, 1]: 0 is the first state exactly, 1 the second
  uint seed;       // of the growing edge's noise
  float cells;     // noise cells across the map, [1, 64]
  float pad0;
  float pad1;
};
NIMBUS_SIZE(WeatherBlendParams, 32)

// ---- frame parameters (uniform buffer, std140) ---------------------------------------------
// Everything the sky, cloud, reprojection and god-ray passes read, in named blocks. Units:
// metres; world frame x east, y up, z south; the camera stands above (0, 0) at its altitude; the
// earth's centre is (0, -R, 0).

// A camera: position and view basis. The previous frame's camera is one too.
NIMBUS_BLOCK(CameraBlock) {
  vec3 position;         // world position (m)
  float altitude_m;      // height above the ground
  vec3 right;            // unit
  float tan_half_fov_x;  // tan(fov_y / 2) * aspect
  vec3 up;               // unit
  float tan_half_fov_y;  // tan(fov_y / 2)
  vec3 forward;          // unit
  float pad0;
};
NIMBUS_SIZE(CameraBlock, 64)
NIMBUS_OFFSET(CameraBlock, position, 0)
NIMBUS_OFFSET(CameraBlock, altitude_m, 12)
NIMBUS_OFFSET(CameraBlock, right, 16)
NIMBUS_OFFSET(CameraBlock, tan_half_fov_x, 28)
NIMBUS_OFFSET(CameraBlock, up, 32)
NIMBUS_OFFSET(CameraBlock, tan_half_fov_y, 44)
NIMBUS_OFFSET(CameraBlock, forward, 48)
NIMBUS_OFFSET(CameraBlock, pad0, 60)

// The sun, after the atmosphere.
NIMBUS_BLOCK(SunBlock) {
  vec3 direction;         // unit, toward the sun
  float cos_disc_radius;  // cos of the sun disc's angular radius
  vec3 radiance;          // sunlight after the atmosphere (reddens at low sun)
  float pad0;
};
NIMBUS_SIZE(SunBlock, 32)
NIMBUS_OFFSET(SunBlock, direction, 0)
NIMBUS_OFFSET(SunBlock, cos_disc_radius, 12)
NIMBUS_OFFSET(SunBlock, radiance, 16)
NIMBUS_OFFSET(SunBlock, pad0, 28)

// The cloud layer.   [5.1-5.5]
NIMBUS_BLOCK(CloudBlock) {
  float bottom_m;          // shell bottom above the ground
  float top_m;             // shell top above the ground
  float coverage;          // scales the weather map's coverage, [0, 2]
  float density;           // scales the density, [0, 10]
  float extinction_per_m;  // extinction at density 1
  float erosion;           // how much detail noise erodes the edges, [0, 1]
  // The heights the cloud trace and the cloud shadow map march (m above ground): the band of the
  // shell where the genus profiles can put cloud (renderer/occupied_band.h,
  // optimise.occupied_band), else the shell itself.
  float march_bottom_m;
  float march_top_m;
};
NIMBUS_SIZE(CloudBlock, 32)
NIMBUS_OFFSET(CloudBlock, bottom_m, 0)
NIMBUS_OFFSET(CloudBlock, top_m, 4)
NIMBUS_OFFSET(CloudBlock, coverage, 8)
NIMBUS_OFFSET(CloudBlock, density, 12)
NIMBUS_OFFSET(CloudBlock, extinction_per_m, 16)
NIMBUS_OFFSET(CloudBlock, erosion, 20)
NIMBUS_OFFSET(CloudBlock, march_bottom_m, 24)
NIMBUS_OFFSET(CloudBlock, march_top_m, 28)

// Wind: where it has carried the clouds at this frame's time, and at the previous frame's.   [6.5]
NIMBUS_BLOCK(WindBlock) {
  vec2 offset_m;       // cloud offset (x, z) at this time
  vec2 direction;      // unit (x, z) downwind
  float skew_m;        // how far tops lean downwind of their bases
  float rise_m;        // how far the updraft has lifted the noise by this time
  vec2 prev_offset_m;  // the previous frame's cloud offset, kept from when it was rendered
};
NIMBUS_SIZE(WindBlock, 32)
NIMBUS_OFFSET(WindBlock, offset_m, 0)
NIMBUS_OFFSET(WindBlock, direction, 8)
NIMBUS_OFFSET(WindBlock, skew_m, 16)
NIMBUS_OFFSET(WindBlock, rise_m, 20)
NIMBUS_OFFSET(WindBlock, prev_offset_m, 24)

// The baked noise volumes: texture coordinates per metre (1 / period).   [5.2]
NIMBUS_BLOCK(NoiseBlock) {
  float base_frequency;    // 1 / base volume period (1/m)
  float detail_frequency;  // 1 / detail volume period (1/m)
  float curl_frequency;    // 1 / curl noise period (1/m)
  float curl_strength_m;   // how far curl noise pushes detail samples
};
NIMBUS_SIZE(NoiseBlock, 16)
NIMBUS_OFFSET(NoiseBlock, base_frequency, 0)
NIMBUS_OFFSET(NoiseBlock, detail_frequency, 4)
NIMBUS_OFFSET(NoiseBlock, curl_frequency, 8)
NIMBUS_OFFSET(NoiseBlock, curl_strength_m, 12)

// The weather map.   [5.3]
NIMBUS_BLOCK(WeatherBlock) {
  float frequency;  // 1 / weather map period (1/m)
  float pad0;
  float pad1;
  float pad2;
};
NIMBUS_SIZE(WeatherBlock, 16)
NIMBUS_OFFSET(WeatherBlock, frequency, 0)
NIMBUS_OFFSET(WeatherBlock, pad0, 4)
NIMBUS_OFFSET(WeatherBlock, pad1, 8)
NIMBUS_OFFSET(WeatherBlock, pad2, 12)

// The high cirrus layer.   [5.4]
NIMBUS_BLOCK(CirrusBlock) {
  float altitude_m;  // height of the layer above the ground
  float coverage;    // [0, 1]; 0: no cirrus
  float frequency;   // 1 / cirrus texture period (1/m)
  float pad0;
};
NIMBUS_SIZE(CirrusBlock, 16)
NIMBUS_OFFSET(CirrusBlock, altitude_m, 0)
NIMBUS_OFFSET(CirrusBlock, coverage, 4)
NIMBUS_OFFSET(CirrusBlock, frequency, 8)
NIMBUS_OFFSET(CirrusBlock, pad0, 12)

// Cloud lighting.   [6.6-6.7]
NIMBUS_BLOCK(LightBlock) {
  float eccentricity;              // Henyey-Greenstein g of the main lobe
  float silver_intensity;          // strength of the silver-lining lobe
  float silver_spread;             // width of the silver-lining lobe
  float powder;                    // strength of the powder darkening
  float ambient;                   // scale of the sky light on the clouds
  float precipitation_absorption;  // extra absorption per unit precipitation
  float cone_length_m;             // length of the light cone toward the sun
  float multiple_scattering;       // strength of the isotropic multiple-scattering lobe
};
NIMBUS_SIZE(LightBlock, 32)
NIMBUS_OFFSET(LightBlock, eccentricity, 0)
NIMBUS_OFFSET(LightBlock, silver_intensity, 4)
NIMBUS_OFFSET(LightBlock, silver_spread, 8)
NIMBUS_OFFSET(LightBlock, powder, 12)
NIMBUS_OFFSET(LightBlock, ambient, 16)
NIMBUS_OFFSET(LightBlock, precipitation_absorption, 20)
NIMBUS_OFFSET(LightBlock, cone_length_m, 24)
NIMBUS_OFFSET(LightBlock, multiple_scattering, 28)

// The ray march.   [6.3, 7.2, 8.3]
NIMBUS_BLOCK(MarchBlock) {
  float min_steps;         // steps of the shortest (zenith) rays
  float max_steps;         // steps of the longest (horizon) rays
  float horizon_length_m;  // shell length along a horizontal ray: adaptive steps' reference
  float max_distance_m;    // rays stop marching after this distance
  float pad2;
  float jitter;            // this frame's ray-start offset in steps, [0, 1)
  float pad0;
  float pad1;
};
NIMBUS_SIZE(MarchBlock, 32)
NIMBUS_OFFSET(MarchBlock, min_steps, 0)
NIMBUS_OFFSET(MarchBlock, max_steps, 4)
NIMBUS_OFFSET(MarchBlock, horizon_length_m, 8)
NIMBUS_OFFSET(MarchBlock, max_distance_m, 12)
NIMBUS_OFFSET(MarchBlock, pad2, 16)
NIMBUS_OFFSET(MarchBlock, jitter, 20)
NIMBUS_OFFSET(MarchBlock, pad0, 24)
NIMBUS_OFFSET(MarchBlock, pad1, 28)

// The temporal pipeline: which pixels are traced and how they join the history.   [8.2]
NIMBUS_BLOCK(TemporalBlock) {
  float blend;           // weight of this frame's sample in a traced pixel's running mean
  float clip_sigma;      // history is clipped to the mean +- this many deviations
  float has_history;     // 1 when the previous frame's result exists, else 0
  uint trace_scale;      // 1: every pixel traced; 2 or 4: one pixel of each 2x2 or 4x4 block
  uint trace_offset_x;   // the block's pixel traced this frame, rotating over 4 or 16 frames
  uint trace_offset_y;
  // Frames for which nothing but the camera's direction and the wind changed the picture (0
  // while the sun, the camera's position, the weather over time or a flash changes it): from
  // trace_scale^2 on (every pixel traced since), the reprojection may keep a still pixel's
  // history unclipped.
  uint steady_frames;
  uint pad0;
};
NIMBUS_SIZE(TemporalBlock, 32)
NIMBUS_OFFSET(TemporalBlock, blend, 0)
NIMBUS_OFFSET(TemporalBlock, clip_sigma, 4)
NIMBUS_OFFSET(TemporalBlock, has_history, 8)
NIMBUS_OFFSET(TemporalBlock, trace_scale, 12)
NIMBUS_OFFSET(TemporalBlock, trace_offset_x, 16)
NIMBUS_OFFSET(TemporalBlock, trace_offset_y, 20)
NIMBUS_OFFSET(TemporalBlock, steady_frames, 24)
NIMBUS_OFFSET(TemporalBlock, pad0, 28)

// Crepuscular rays: the cloud shadows in the air (god_rays.comp).   [3.2.2]
NIMBUS_BLOCK(GodRaysBlock) {
  float strength;  // how much of the shadowed air's light is taken away (1 physical)
  float samples;   // samples along each view ray (whole)
  float enabled;   // 1 when god_rays.enabled, else 0
  float pad0;
  vec4 pad1;
};
NIMBUS_SIZE(GodRaysBlock, 32)
NIMBUS_OFFSET(GodRaysBlock, strength, 0)
NIMBUS_OFFSET(GodRaysBlock, samples, 4)
NIMBUS_OFFSET(GodRaysBlock, enabled, 8)
NIMBUS_OFFSET(GodRaysBlock, pad0, 12)
NIMBUS_OFFSET(GodRaysBlock, pad1, 16)

// The atmosphere (shared/atmosphere.h): push constants of the LUT bakes and a block of
// FrameParams. Units km and 1/km; derived from the sky.* keys in renderer/frame_params.cpp.
struct AtmosphereParams {
  vec4 rayleigh;  // xyz: Rayleigh scattering at the ground (1/km); w: scale height (km)
  vec4 mie;       // x: Mie scattering, y: Mie absorption at the ground (1/km); z: scale height (km); w: phase g
  vec4 ozone;     // xyz: ozone absorption at the layer's peak (1/km); w: peak altitude (km)
  vec4 shape;     // x: planet radius, y: atmosphere top radius (km); z: ground albedo; w: ozone half-width (km)
};
NIMBUS_SIZE(AtmosphereParams, 64)
NIMBUS_OFFSET(AtmosphereParams, rayleigh, 0)
NIMBUS_OFFSET(AtmosphereParams, mie, 16)
NIMBUS_OFFSET(AtmosphereParams, ozone, 32)
NIMBUS_OFFSET(AtmosphereParams, shape, 48)

// Lightning (renderer/lightning.h): up to NIMBUS_MAX_BOLTS point lights inside the cloud, each
// with this frame's flash and the previous frame's (for the reprojection). All zero unless
// lightning.enabled; `lit` is the trace's one branch, so a frame without a flash costs nothing.
#define NIMBUS_MAX_BOLTS 4
NIMBUS_BLOCK(LightningBlock) {
  vec4 bolts[NIMBUS_MAX_BOLTS];  // xyz: world position (m) of bolt k's latest strike; w: its
                                 // radiant intensity now (irradiance at 1 m; 0 when dark)
  vec4 prev_intensity;           // bolt k's w at the previous frame (kept by link_previous)
  vec3 color;                    // the flash's colour, linear RGB of luminance 1
  float lit;                     // 1 when any bolt is lit this frame, else 0
  float reach_m;                 // beyond this distance a bolt's light is left out (and fades to it)
  float changed;                 // 1 when any bolt's intensity differs from the previous frame's
  float pad0;
  float pad1;
};
NIMBUS_SIZE(LightningBlock, 112)
NIMBUS_OFFSET(LightningBlock, bolts, 0)
NIMBUS_OFFSET(LightningBlock, prev_intensity, 64)
NIMBUS_OFFSET(LightningBlock, color, 80)
NIMBUS_OFFSET(LightningBlock, lit, 92)
NIMBUS_OFFSET(LightningBlock, reach_m, 96)
NIMBUS_OFFSET(LightningBlock, changed, 100)
NIMBUS_OFFSET(LightningBlock, pad0, 104)
NIMBUS_OFFSET(LightningBlock, pad1, 108)

// Every Number, Integer and Switch scene key as the scene file has it (a switch as 0 or 1), under
// its flattened name: `clouds.coverage` is `keys.clouds_coverage`, `time_s` is `keys.time_s`.
// Generated from the key table, so a shader that needs a key as-is reads it here with no C++
// change; the blocks above carry what the CPU derives (units, directions, colours). Scalars only:
// std140 packs them at 4-byte steps in table order, and the block is padded to 16 bytes.
//
// NIMBUS_GPU_SCENE_KEYS expands NIMBUS_GPU_KEY(name, path) once per such key, `path` being the
// Scene member (clouds.coverage): the struct below, its C++ fill (renderer/frame_params.cpp) and
// the layout test define NIMBUS_GPU_KEY and expand it. (No variadic macros: GLSL has none.)
#define NIMBUS_GPU_KEY_AS_Number(name, path) NIMBUS_GPU_KEY(name, path)
#define NIMBUS_GPU_KEY_AS_Integer(name, path) NIMBUS_GPU_KEY(name, path)
#define NIMBUS_GPU_KEY_AS_Switch(name, path) NIMBUS_GPU_KEY(name, path)
#define NIMBUS_GPU_KEY_AS_Text(name, path)
#define NIMBUS_GPU_KEY_AS_Choice(name, path)
#define NIMBUS_GPU_KEY_ROW(group, member, Type, label, unit, lo, hi, def, meaning) \
  NIMBUS_GPU_KEY_AS_##Type(group##_##member, group.member)
#define NIMBUS_GPU_KEY_ROW_TOP(group, member, Type, label, unit, lo, hi, def, meaning) \
  NIMBUS_GPU_KEY_AS_##Type(member, member)
#define NIMBUS_GPU_KEY_GROUP(group, Struct, title) NIMBUS_SCENE_KEYS_##group(NIMBUS_GPU_KEY_ROW)
#define NIMBUS_GPU_KEY_TOP(group, title) NIMBUS_SCENE_KEYS_##group(NIMBUS_GPU_KEY_ROW_TOP)
#define NIMBUS_GPU_SCENE_KEYS NIMBUS_SCENE_GROUPS(NIMBUS_GPU_KEY_GROUP, NIMBUS_GPU_KEY_TOP)

#define NIMBUS_GPU_KEY(name, path) float name;
NIMBUS_BLOCK(SceneKeys) { NIMBUS_GPU_SCENE_KEYS };
#undef NIMBUS_GPU_KEY

// sky.model's choices (scene_table.h), as FrameParams.sky_model holds them.
#define NIMBUS_SKY_MODEL_ATMOSPHERE 0u
#define NIMBUS_SKY_MODEL_PREETHAM 1u

struct FrameParams {
  CameraBlock camera;
  CameraBlock prev_camera;  // kept from when the previous frame was rendered, for reprojection
  SunBlock sun;
  CloudBlock clouds;
  WindBlock wind;
  NoiseBlock noise;
  WeatherBlock weather;
  CirrusBlock cirrus;
  LightBlock light;
  MarchBlock march;
  TemporalBlock temporal;
  GodRaysBlock god_rays;
  uint flags;       // NIMBUS_OPT_* bits
  uint debug_view;  // NIMBUS_VIEW_*
  uint width;       // full-resolution output
  uint height;
  uint frame;
  uint sky_model;  // NIMBUS_SKY_MODEL_*: sky.model
  float phase_scale;  // the cloud phase's factor: 1 / its integral with light.normalised_phase, else 1
  uint profiles;      // 1: clouds.profiles names a table, sampled from the profile LUT; 0: classic
  AtmosphereParams atmosphere;
  LightningBlock lightning;
  SceneKeys keys;  // last, so adding a key moves no other field
};
NIMBUS_SIZE(FrameParams, 608 + sizeof(SceneKeys))
NIMBUS_OFFSET(FrameParams, camera, 0)
NIMBUS_OFFSET(FrameParams, prev_camera, 64)
NIMBUS_OFFSET(FrameParams, sun, 128)
NIMBUS_OFFSET(FrameParams, clouds, 160)
NIMBUS_OFFSET(FrameParams, wind, 192)
NIMBUS_OFFSET(FrameParams, noise, 224)
NIMBUS_OFFSET(FrameParams, weather, 240)
NIMBUS_OFFSET(FrameParams, cirrus, 256)
NIMBUS_OFFSET(FrameParams, light, 272)
NIMBUS_OFFSET(FrameParams, march, 304)
NIMBUS_OFFSET(FrameParams, temporal, 336)
NIMBUS_OFFSET(FrameParams, god_rays, 368)
NIMBUS_OFFSET(FrameParams, flags, 400)
NIMBUS_OFFSET(FrameParams, debug_view, 404)
NIMBUS_OFFSET(FrameParams, width, 408)
NIMBUS_OFFSET(FrameParams, height, 412)
NIMBUS_OFFSET(FrameParams, frame, 416)
NIMBUS_OFFSET(FrameParams, sky_model, 420)
NIMBUS_OFFSET(FrameParams, phase_scale, 424)
NIMBUS_OFFSET(FrameParams, profiles, 428)
NIMBUS_OFFSET(FrameParams, atmosphere, 432)
NIMBUS_OFFSET(FrameParams, lightning, 496)
NIMBUS_OFFSET(FrameParams, keys, 608)

// Work counted by the cloud pass (storage buffer), to check what each optimisation saves.
struct CloudCounters {
  uint rays;             // pixels whose ray crossed the shell
  uint steps;            // march iterations
  uint density_samples;  // full density evaluations (with detail noise)
  uint cheap_samples;    // base-only evaluations
  uint light_samples;    // light-cone samples (each a density or cheap sample, counted there too)
  // Passes through the march loop (one density sample each, clouds.comp; a step and its whole
  // cone with optimise.cheap_lighting off): summed over the invocations, and over the
  // subgroups of the largest count in each, times the subgroup's size. A SIMD device pays for
  // the second; passes / subgroup_passes is the share of its lanes doing work.
  uint passes;
  uint subgroup_passes;
  // Reads of the light volume by the trace (optimise.light_volume): one trilinear fetch each,
  // standing for the cone's far samples.
  uint volume_samples;
};
NIMBUS_SIZE(CloudCounters, 32)

// sky*.comp, clouds*.comp and reproject.comp: the first row of the frame (or of the trace's cells)
// this dispatch draws (passes/frame_rows.h: the rows on either side of the horizon are drawn by
// two pipelines).
struct DispatchRows {
  uint first_row;
  uint pad0;
  uint pad1;
  uint pad2;
};
NIMBUS_SIZE(DispatchRows, 16)

// composite.comp
struct CompositeParams {
  uint width;
  uint height;
  uint debug_view;
  uint pad;
};
NIMBUS_SIZE(CompositeParams, 16)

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
