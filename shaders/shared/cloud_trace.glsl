// The cloud trace's shader body, compiled twice: clouds.comp (the light cone per step) and
// clouds_light_volume.comp (NIMBUS_LIGHT_VOLUME: the cone read from the light volume, with one
// binding more). Everything else a scene switches is a specialisation constant (below).
#ifndef NIMBUS_CLOUD_TRACE_GLSL
#define NIMBUS_CLOUD_TRACE_GLSL
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TRACE_GROUP_X, local_size_y = NIMBUS_TRACE_GROUP_Y) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler3D base_noise;
layout(set = 0, binding = 2) uniform sampler3D detail_noise;
layout(set = 0, binding = 3) uniform sampler2D noise_2d;
layout(set = 0, binding = 4) uniform sampler2D weather_map;
// Read-write, as depth_out (binding 8): the clear's dispatch adds its rows to what the march's
// began.
layout(set = 0, binding = 5, rgba16f) uniform image2D cloud_out;
layout(set = 0, binding = 6, rgba16f) uniform image2D debug_out;
layout(set = 0, binding = 7) buffer Counters { CloudCounters counters; };
layout(set = 0, binding = 8, r32f) uniform image2D depth_out;
#ifdef NIMBUS_LIGHT_VOLUME
layout(set = 0, binding = 9) uniform sampler3D light_volume;  // light_volume.comp
#define NIMBUS_ATMOSPHERE_BINDING 10
#else
#define NIMBUS_ATMOSPHERE_BINDING 9
#endif
// The atmosphere (passes/cloud_trace_pass.h, CloudAtmosphere), after the light volume if any.
layout(set = 0, binding = NIMBUS_ATMOSPHERE_BINDING) uniform sampler2D transmittance_lut;
layout(set = 0, binding = NIMBUS_ATMOSPHERE_BINDING + 1) uniform sampler2D sky_irradiance;
layout(set = 0, binding = NIMBUS_ATMOSPHERE_BINDING + 2) uniform sampler3D aerial_perspective;
layout(set = 0, binding = NIMBUS_ATMOSPHERE_BINDING + 3) uniform sampler2D cloud_profiles;

// Specialisation constants, set by passes/cloud_trace_pass.h from the scene the graph is built
// from (the graph is rebuilt when it changes): lavapipe runs both sides of most branches, so a
// switch read from the frame would still pay for the code it turns off; as a constant the code
// is not in the pipeline. The defaults are never used.
layout(constant_id = 0) const uint k_flags = 0u;           // FrameParams.flags: NIMBUS_OPT_* bits
layout(constant_id = 1) const bool k_lightning = false;    // lightning.enabled: flashes possible
layout(constant_id = 2) const bool k_profiles = false;     // FrameParams.profiles != 0
// Tests: without the height term that darkens cloud bases, for the single-scattering comparison
// with the path-traced reference (FrameSettings.flat_bases).
layout(constant_id = 3) const bool k_flat_bases = false;
// Rows of cells whose rays cannot meet the cloud layer (passes/frame_rows.h): this pipeline
// writes them what a ray that misses the shell writes, and has none of the march's code.
layout(constant_id = 4) const bool k_clear = false;
// `nimbus bench`: every counted fetch taken twice, to price the fetches where they stand
// (cloud_fetch in cloud_density.glsl; FrameSettings.fetch_twice).
layout(constant_id = 5) const bool k_fetch_twice = false;
layout(push_constant) uniform Push { DispatchRows rows; };
#define NIMBUS_FLAGS k_flags
#define NIMBUS_PROFILES k_profiles
#define NIMBUS_FETCH_TWICE k_fetch_twice

#include "shared/sky.glsl"

#include "shared/cloud_density.glsl"

// Sunlight (scene units) at a point of the march: through the atmosphere above that point, so
// clouds high up keep the sun after it has set on the ground, and redden before the ground does.
vec3 sun_at(vec3 world, float sunlight) {
  vec3 p = atmosphere_position(world, f.camera.position, f.camera.altitude_m, f.atmosphere);
  float r = length(p);
  return sunlight * sun_transmittance(transmittance_lut, f.atmosphere, r, dot(p, f.sun.direction) / r);
}

// Sky light on the cloud at relative height h: the mean radiance around the layer's bottom
// (sky, haze and ground; texel 0 of the sky irradiance) rising to the sky's above its top
// (texel 1). The march fetches both once per ray, not once per step.
vec3 ambient_at(vec3 bottom, vec3 top, float h, float sunlight) {
  return mix(bottom, top, h) * sunlight * f.light.ambient;
}

// The part of that sky light a sample inside the cloud still sees: the cloud around it hides the
// sky. The march knows one optical depth at a sample, `tau` toward the sun, and takes it for the
// depth toward the sky too: exp(-k tau), k = light.ambient_occlusion in [0, 4] (0: the open
// sky's light everywhere, which the path-traced reference measures as the largest single excess
// of light in shadowed bases and thick layers, docs/quality.md; 1 the default).
float sky_visibility(float tau) { return exp(-f.keys.light_ambient_occlusion * tau); }

// Aerial perspective: the cloud (premultiplied colour, alpha) at `distance_m` seen through the
// air in front of it, from the froxels at this pixel's uv.
vec3 through_air(vec3 color, float alpha, vec2 uv, float distance_m, float sunlight) {
  float w = aerial_slice_unit(distance_m, f.march.max_distance_m);
  // Slice z's centre lies at w = (z + 0.5) / size: nearer than the first centre, fade to none.
  float size = float(textureSize(aerial_perspective, 0).z);
  vec4 air = textureLod(aerial_perspective, vec3(uv, w), 0.0);
  float near = saturate(w * size * 2.0);
  vec3 light = air.rgb * sunlight * near;
  float t = mix(1.0, air.a, near);
  return color * t + light * alpha;
}

// The light cone's samples the march takes itself per lit step: all seven (cloud_density.glsl),
// or with the light volume the first k_cone_near, the rest read from the volume in one trilinear
// fetch of the cone baked around the camera (light_volume.comp). Two shaders, not a run-time
// branch: lavapipe runs both sides of a branch, so the cone would cost every step anyway.
uint n_volume = 0u;  // light-volume reads (CloudCounters.volume_samples)
#ifdef NIMBUS_LIGHT_VOLUME
const int k_cone_count = k_cone_near;
float far_light_depth(vec3 world, float h) {
  ++n_volume;
  vec3 uvw = light_volume_uvw(world.xz - f.camera.position.xz, h, f.march.max_distance_m,
                              vec3(textureSize(light_volume, 0)));
  float depth = textureLod(light_volume, uvw, 0.0).r;
  // NIMBUS_FETCH_TWICE: as cloud_fetch (cloud_density.glsl), but the volume holds optical
  // depths in metres, floats that can pass 2 and are never negative. Wrapped by hand: the
  // volume is clamped, and a shifted read past a face would read the face, cheaper than a read.
  if (NIMBUS_FETCH_TWICE) {
    float again = textureLod(light_volume, fract(uvw + 0.37), 0.0).r;
    if (again < 0.0) depth = again;
  }
  return depth;
}
#else
const int k_cone_count = 7;
float far_light_depth(vec3 world, float h) { return 0.0; }
#endif

// Light a sample scatters toward the viewer per unit of the light reaching the cloud, through
// optical depth `tau` toward the light at angle `cos_theta` (phase = cloud_phase there): single
// scattering and the multiple-scattering octaves, all from the one tau, with the phase scaled to
// integrate to 1 (f.phase_scale; octave 0's factor serves them all), plus the isotropic lobe
// (light.multiple_scattering, 0 by default since the octaves; docs/quality.md measures what 2,
// the older model, costs in shadowed bases). The sun's light and the flashes' alike.
float scattered_energy(float tau, float cos_theta, float phase) {
  float energy = octave_scattering(tau, cos_theta, phase, f.light.powder, f.keys.light_soft_beer,
                                   f.light.eccentricity, f.light.silver_intensity,
                                   f.light.silver_spread, f.keys.light_octaves,
                                   f.keys.light_octave_extinction,
                                   f.keys.light_octave_contribution,
                                   f.keys.light_octave_eccentricity) *
                 f.phase_scale;
  energy += f.light.multiple_scattering * multiple_scattering(tau);
  return energy;
}

// ---- lightning (renderer/lightning.h) ---------------------------------------------------------
// Rockstar's storms (RDR2, SIGGRAPH 2019): the bolts are point lights whose light the march
// in-scatters as it does the sun's. Only in a scene with lightning (k_lightning: without it the
// pipeline has none of this code) and while a flash is lit (f.lightning.lit).

// How much of the flash a bolt gives: the weather map at the bolt must say storm (coverage times
// precipitation over ~0.3; both ~0.8 in a thunderstorm, under 0.2 in fair-weather cumulus). Once
// per ray and bolt.
vec4 bolt_gates() {
  vec4 gates = vec4(0.0);
  for (int k = 0; k < NIMBUS_MAX_BOLTS; ++k) {
    Point s = locate(f.lightning.bolts[k].xyz);
    gates[k] = smoothstep(0.15, 0.35, saturate(s.weather.r * f.clouds.coverage) * s.weather.g);
  }
  return gates;
}

// Light of a bolt's channel spreads over this radius (m): the inverse square stays finite at it.
const float k_bolt_radius_m = 150.0;
// Flash light reaches a sample through the cloud after many scatterings, mostly forward (g ~
// 0.85): diffusing, it is lost far more slowly than Beer's law along the straight line would
// have it (exp(-60) for a bolt 1 km inside a storm cloud of 60/km). The optical depth toward the
// bolt is scaled by this: 0.03 lets a bolt light ~2 km of dense cloud round it; range 0.01 (the
// whole cell glows evenly) to 0.1 (a tight glow round the bolt).
const float k_flash_diffusion = 0.03;

// In-scattered flash light (scene units, before absorption) at `world` seen along `dir`: per lit
// bolt, its intensity / (d^2 + r^2), faded to 0 at f.lightning.reach_m, through the optical
// depth of 3 base-shape samples (coarse mip) on the segment to the bolt, scattered as the sun's
// light is (the same phase function, octaves and isotropic lobe).
vec3 flash_light(vec3 world, vec3 dir, vec4 gates) {
  vec3 sum = vec3(0.0);
  float reach2 = f.lightning.reach_m * f.lightning.reach_m;
  for (int k = 0; k < NIMBUS_MAX_BOLTS; ++k) {
    vec4 bolt = f.lightning.bolts[k];
    vec3 to = bolt.xyz - world;
    float d2 = dot(to, to);
    float window = 1.0 - d2 / reach2;
    if (bolt.w * gates[k] <= 0.0 || window <= 0.0) continue;
    float depth = 0.0;
    for (int i = 0; i < 3; ++i) depth += base_at(locate(world + to * ((float(i) + 0.5) / 3.0)), 2.0);
    float d = sqrt(d2);
    float tau = depth * f.clouds.density * d / 3.0 * f.clouds.extinction_per_m * k_flash_diffusion;
    float cos_theta = dot(dir, to / max(d, 1.0));
    float phase = cloud_phase(cos_theta, f.light.eccentricity, f.light.silver_intensity,
                              f.light.silver_spread);
    float energy = scattered_energy(tau, cos_theta, phase);
    sum += bolt.w * gates[k] * window * window / (d2 + k_bolt_radius_m * k_bolt_radius_m) * energy;
  }
  return sum * f.lightning.color;
}

// Light a lit step at `world` (relative height h, optical depth tau_light toward the sun,
// absorption `absorb`) scatters toward the viewer along `dir`, per unit of its opacity.
vec3 step_radiance(vec3 world, float h, float tau_light, float absorb, vec3 dir, float cos_theta,
                   float phase, float sunlight, vec3 ambient_bottom, vec3 ambient_top, bool flash,
                   vec4 gates) {
  float energy = scattered_energy(tau_light, cos_theta, phase);
  // Bases get less in-scattered light than tops (Schneider 2017's height term).
  float vertical = pow(saturate(remap(h, 0.07, 0.24, 0.25, 1.0)), 0.8);
  if (k_flat_bases) vertical = 1.0;
  vec3 ambient = ambient_at(ambient_bottom, ambient_top, h, sunlight) * sky_visibility(tau_light);
  vec3 radiance = (sun_at(world, sunlight) * energy * vertical + ambient) / absorb;
  if (flash) radiance += flash_light(world, dir, gates) / absorb;
  return radiance;
}

// Empty-space skipping: a cheap sample (the base shape `base` at t) at double the step until
// one finds cloud, then a step back and full samples from there.   [7.4]
void empty_space_step(float base, float dt, float span_start, inout float t, inout bool in_cloud,
                      inout int empty_run) {
  if (base <= 0.0) {
    t += 2.0 * dt;
  } else {
    in_cloud = true;
    empty_run = 0;
    t = max(t - dt, span_start);
  }
}

// The ray's start within its first step, in [0, 1) steps, before the frame's jitter.   [8.3]
// White noise per traced cell: an integer hash of the cell (Wellons' "lowbias32" finaliser),
// uncorrelated between any two cells. Each of the block^2 positions a frame traces in turn adds
// its share of a step (f.frame's position in the cycle / block^2), so the rays of one square
// start a quarter step apart (block 2), and a pixel's own samples still cover the step evenly
// through the jitter. Not interleaved gradient noise (Jimenez 2014): of the full-resolution pixel
// it folds into diagonal stripes on the sparse grid a frame traces; of the cell, cells two apart
// along a row get offsets only 0.11 of a step apart, and where few steps cross a layer the
// temporal pipeline drew that as horizontal streaks (the default 1280x720 render's left cloud,
// the altocumulus of the genera gallery). PSNR against the converged references moves by
// -0.16 to +0.39 dB (docs/benchmarks.md, seventh round).
float ray_start_dither(uvec2 cell) {
  uint cycle = f.temporal.trace_scale * f.temporal.trace_scale;
  uint h = cell.x * 1973u + cell.y * 9277u + 26699u;
  h = (h ^ (h >> 16u)) * 0x7feb352du;
  h = (h ^ (h >> 15u)) * 0x846ca68bu;
  h ^= h >> 16u;
  float noise = float(h >> 8u) * (1.0 / 16777216.0);
  return fract(noise + float(f.frame % cycle) / float(cycle));
}

// Cheap lighting's light cone, re-used: where the ray's transmittance has fallen below
// k_shadowed_transmittance, the step's light reaches the viewer through at most that much, and a
// lit step takes the optical depth toward the sun of the lit step before it, its own cone
// marched only every k_shadowed_cone_every-th step of a run of lit steps. The default frame: 10%
// fewer loop passes (640x360), PSNR against the converged reference within 0.1 dB (320x180).
// Every 2nd step below 0.3 lost 0.2 dB, every 4th below 0.3 1.4 dB, every 8th below 0.2 0.7-1.1
// dB, every 2nd step everywhere 9 dB.
const float k_shadowed_transmittance = 0.15;
const int k_shadowed_cone_every = 4;
// Does a lit step at transmittance `transmittance`, the `run`-th of consecutive lit steps (0 the
// first), re-use the last cone's optical depth instead of marching its own?
bool reuses_cone(float transmittance, int run) {
  return enabled(NIMBUS_OPT_CHEAP_LIGHTING) && run > 0 && transmittance < k_shadowed_transmittance &&
         run % k_shadowed_cone_every != 0;
}

// Passes through the march loop (CloudCounters.passes).
uint n_passes = 0u;

// What the trace writes for a cell: the cloud (premultiplied colour, alpha), its distance (m; 0
// without cloud) and the debug view's values (optical depth / 1000 m, transmittance, steps, the
// largest optical depth toward the sun). A ray that misses the shell writes
// store_cell(cell, vec4(0.0), 0.0, vec4(0.0, 1.0, 0.0, 0.0)), as the clear pipeline does.
void store_cell(uvec2 cell, vec4 cloud, float distance_m, vec4 debug) {
  imageStore(cloud_out, ivec2(cell), cloud);
  imageStore(depth_out, ivec2(cell), vec4(distance_m));
  imageStore(debug_out, ivec2(cell), debug);
}

// The part of the ray from `origin` along `dir` the march crosses (march_interval), about the
// Earth's centre under the world's origin, where height_of measures the density's heights: the
// camera can stand kilometres off the origin (camera.east_km, north_km), and about a centre
// under the camera the shell's heights would differ from the density's by ~d^2 / 2R at d from
// the origin (80 m at 32 km, more than the band's margin of one LUT texel in a 10 km shell).
vec2 cloud_march_span(vec3 origin, vec3 dir) {
  float altitude = height_of(origin);
  vec3 up = (origin + vec3(0.0, k_earth_radius_m, 0.0)) / (altitude + k_earth_radius_m);
  return march_interval(altitude, dot(dir, up), f.clouds.bottom_m, f.clouds.top_m,
                        f.clouds.march_bottom_m, f.clouds.march_top_m, f.march.max_distance_m);
}

void main() {
  uvec2 cell = gl_GlobalInvocationID.xy + uvec2(0, rows.first_row);
  uvec2 trace_size =
      (uvec2(f.width, f.height) + f.temporal.trace_scale - 1u) / f.temporal.trace_scale;
  if (cell.x >= trace_size.x || cell.y >= trace_size.y) return;
  if (k_clear) {
    store_cell(cell, vec4(0.0), 0.0, vec4(0.0, 1.0, 0.0, 0.0));
    return;
  }
  uvec2 pixel = min(cell * f.temporal.trace_scale +
                        uvec2(f.temporal.trace_offset_x, f.temporal.trace_offset_y),
                    uvec2(f.width, f.height) - 1u);
  vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(f.width, f.height));
  vec3 origin = f.camera.position;
  vec2 span = cloud_march_span(origin, dir);

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  float sunlight = exposed_sunlight(sky_irradiance);
  float depth_weight = 0.0, depth_sum = 0.0, debug_density = 0.0, debug_light = 0.0;
  // Early termination: the ray ends once this little light gets through.   [7.1]
  float end_transmittance =
      enabled(NIMBUS_OPT_EARLY_TERMINATION) ? f.keys.march_end_transmittance : 0.0;
  if (span.y > span.x) {
    float length_m = span.y - span.x;
    // Adaptive steps: horizon rays are longest and get the most steps.   [7.2]
    float steps = enabled(NIMBUS_OPT_ADAPTIVE_STEPS)
                      ? mix(f.march.min_steps, f.march.max_steps,
                            saturate(length_m / f.march.horizon_length_m))
                      : f.march.max_steps;
    float dt = length_m / steps;
    // Start inside the first step: a dither per traced cell plus the frame's Halton jitter.
    float offset = fract(ray_start_dither(cell) + (enabled(NIMBUS_OPT_JITTER) ? f.march.jitter : 0.0));
    float t = span.x + offset * dt;

    float cos_theta = dot(dir, f.sun.direction);
    float phase = cloud_phase(cos_theta, f.light.eccentricity, f.light.silver_intensity,
                              f.light.silver_spread);
    float sigma = f.clouds.extinction_per_m;
    bool in_cloud = !enabled(NIMBUS_OPT_EMPTY_SPACE_SKIPPING);
    int empty_run = 0;
    int guard = int(steps) * 2 + 8;
    vec3 ambient_bottom = texelFetch(sky_irradiance, ivec2(0, 0), 0).rgb;
    vec3 ambient_top = texelFetch(sky_irradiance, ivec2(1, 0), 0).rgb;
    bool flash = k_lightning && f.lightning.lit > 0.0;
    vec4 gates = flash ? bolt_gates() : vec4(0.0);

    // The march and each lit step's light cone share one sampling loop that takes one density
    // sample per pass (empty space aside, which has a loop of its own below): with `cone` < 0
    // the next step along the ray, else cone sample `cone` of the step held in the lit_* values.
    // lavapipe runs a loop's whole body for its 8 lanes while any lane is still in it, so a step with its cone inside cost eight samples wherever one lane of eight
    // needed them (and on every cheap, empty-space step); here the group pays one sample a pass,
    // the lanes in cloud taking more passes. The same samples, in the same order, as a step
    // followed by its cone: the picture is unchanged.
    int cone = -1;
    vec3 lit_world = vec3(0.0);
    float lit_h = 0.0, lit_density = 0.0, lit_absorb = 1.0, lit_depth = 0.0;
    // The optical depth toward the sun of the last marched cone, and how many lit steps in a row
    // the ray has taken (reuses_cone).
    float cone_depth = 0.0;
    int lit_run = 0;
    // A lit step whose light is not yet added (its radiance, the octaves, the sun through the
    // atmosphere and the sky light, is much of a pass's cost): where it is, its optical depth
    // toward the sun, its absorption, the transmittance in front of it and its opacity. lavapipe
    // (Mesa 22.3) runs every block of a loop's body on every pass, whatever its lanes' branches
    // say (a loop's body, too, at least once), so lighting inside the sampling loop costs every
    // pass, though each lane ends a lit step once in 8 passes. Instead the sampling loop holds
    // each lane's last lit step and is left by all lanes at once when some lane is about to end
    // another one; the held steps are lit outside it, and the sampling goes on. In the default
    // frame the light is paid on about one pass in twenty, and the trace went from 223 to 197 ms
    // at 640x360. The same sums in the same order, so the picture is unchanged.
    bool held = false;
    vec3 held_world = vec3(0.0);
    float held_h = 0.0, held_tau = 0.0, held_absorb = 1.0, held_front = 0.0, held_opacity = 0.0;
    bool marching = true;
    while (marching) {
      // While every lane of the group is in empty space, a loop of cheap samples alone (the
      // weather and the base shape; the same samples the loop below would take): the full loop
      // would run its detail fetch and its bookkeeping for none of them (197 -> 186 ms).   [7.4]
      for (;;) {
        if (!subgroupAll(cone < 0 && !in_cloud)) break;
        if (!(t < span.y && guard-- > 0)) {
          marching = false;
          break;
        }
        ++n_passes;
        ++n_steps;
        ++n_cheap;
        empty_space_step(base_at(locate(origin + dir * t), 0.0), dt, span.x, t, in_cloud,
                         empty_run);
      }
      for (;;) {
        // With cheap lighting a lit step ends on its cone's last pass, or on its own pass where it
        // re-uses the last cone; without it every step is lit on its own pass.
        bool ending = !enabled(NIMBUS_OPT_CHEAP_LIGHTING) || cone == k_cone_count - 1 ||
                      (cone < 0 && in_cloud && reuses_cone(transmittance, lit_run));
        if (subgroupAny(held && ending) || subgroupAll(cone < 0 && !in_cloud)) break;
        bool stepping = cone < 0;
        if (stepping && !(t < span.y && guard-- > 0)) {
          marching = false;
          break;
        }
        ++n_passes;
        if (stepping) ++n_steps;
        vec3 world = stepping ? origin + dir * t : cone_point(lit_world, cone);
        float lod = stepping ? 0.0 : cone_lod(cone);
        Point s = locate(world);
        // One base fetch serves both the cheap sample and the full one (same point, same mip).
        float base = base_at(s, lod);
        if (stepping && !in_cloud) {
          ++n_cheap;
          empty_space_step(base, dt, span.x, t, in_cloud, empty_run);
          continue;
        }
        float density = density_from_base(s, base, lod);
        if (stepping) {
          lit_world = world;
          lit_h = s.h;
          lit_density = density;
          // Precipitation absorbs more: rain clouds are darker.   [5.6]
          lit_absorb = 1.0 + s.weather.g * f.light.precipitation_absorption;
          lit_depth = 0.0;
          bool reuse = density > 0.0 && reuses_cone(transmittance, lit_run);
          lit_run = density > 0.0 ? lit_run + 1 : 0;
          if (reuse) lit_depth = cone_depth;
          // Cheap lighting: no cone where the step found no cloud.   [7.3]
          if (enabled(NIMBUS_OPT_CHEAP_LIGHTING) && density > 0.0 && !reuse) {
            cone = 0;
            continue;
          }
          // Without it every step is lit and the lanes march their cones in lock-step: the cone
          // inline, so that a step takes one pass (the same samples and sums as the cone
          // passes).
          if (!enabled(NIMBUS_OPT_CHEAP_LIGHTING)) {
            for (int i = 0; i < k_cone_count; ++i) lit_depth += cone_sample(world, i);
            lit_depth += far_light_depth(world, s.h);
          }
        } else {
          ++n_light;
          lit_depth += density * cone_length(cone);
          if (++cone < k_cone_count) continue;
          cone = -1;
          lit_depth += far_light_depth(lit_world, lit_h);
          cone_depth = lit_depth;
        }
        // The step at t is sampled and its cone summed: hold it for its light.
        if (lit_density > 0.0) {
          empty_run = 0;
          float tau_light = lit_depth * sigma * lit_absorb;
          float step_transmittance = exp(-sigma * lit_density * dt);
          held = true;
          held_world = lit_world;
          held_h = lit_h;
          held_tau = tau_light;
          held_absorb = lit_absorb;
          held_front = transmittance;
          held_opacity = 1.0 - step_transmittance;
          depth_sum += transmittance * (1.0 - step_transmittance) * t;
          depth_weight += transmittance * (1.0 - step_transmittance);
          transmittance *= step_transmittance;
          debug_density += lit_density * dt;
          debug_light = max(debug_light, tau_light);
          if (transmittance < end_transmittance) {
            marching = false;
            break;
          }
        } else if (enabled(NIMBUS_OPT_EMPTY_SPACE_SKIPPING) && ++empty_run >= 4) {
          in_cloud = false;
        }
        t += dt;
      }
      if (held) {
        vec3 radiance = step_radiance(held_world, held_h, held_tau, held_absorb, dir, cos_theta,
                                      phase, sunlight, ambient_bottom, ambient_top, flash, gates);
        color += held_front * radiance * held_opacity;
        held = false;
      }
    }
  }

  // An early-terminated ray stands for the whole cloud behind its end: the light it would still
  // have gathered is taken to be like the light so far (premultiplied colour / (1 - T)), as if
  // the cloud went on the same (march.end_transmittance 0.05 instead of 0.01: 11% less trace
  // at 1280x720, PSNR against the converged reference -0.5 to +0.7 dB, 320x180; at 0.03 the
  // extrapolation was worth 0.4-0.5 dB). Then, and below 1% in any ray, the cloud hides the
  // background:
  // else the sun's disc, thousands of times the sky, shines through an overcast as a white dot.
  if (transmittance < end_transmittance) color /= 1.0 - transmittance;
  if (transmittance < max(end_transmittance, 0.01)) transmittance = 0.0;
  // Aerial perspective: distant clouds fade into the air in front of them.
  float alpha = 1.0 - transmittance;
  float distance_m = 0.0;
  if (depth_weight > 0.0) {
    distance_m = depth_sum / depth_weight;
    color = through_air(color, alpha, (vec2(pixel) + 0.5) / vec2(f.width, f.height), distance_m,
                        sunlight);
  }
  store_cell(cell, vec4(color, alpha), distance_m,
             vec4(debug_density * 1e-3, transmittance, float(n_steps), debug_light));
  // One atomic per subgroup and counter, not per invocation.
  uint rays = subgroupAdd(span.y > span.x ? 1u : 0u), steps = subgroupAdd(n_steps),
       density = subgroupAdd(n_density), cheap = subgroupAdd(n_cheap),
       light = subgroupAdd(n_light), passes = subgroupAdd(n_passes),
       subgroup_passes = subgroupMax(n_passes) * gl_SubgroupSize, volume = subgroupAdd(n_volume);
  if (subgroupElect()) {
    atomicAdd(counters.rays, rays);
    atomicAdd(counters.steps, steps);
    atomicAdd(counters.density_samples, density);
    atomicAdd(counters.cheap_samples, cheap);
    atomicAdd(counters.light_samples, light);
    atomicAdd(counters.passes, passes);
    atomicAdd(counters.subgroup_passes, subgroup_passes);
    atomicAdd(counters.volume_samples, volume);
  }
}
#endif
