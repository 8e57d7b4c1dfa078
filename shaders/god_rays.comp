#version 460
// God rays, volumetric: along each view ray, the sunlight the air would scatter toward the camera
// but the clouds' shadow takes away (single scattering, Rayleigh and Mie, through the cloud shadow
// map). The sky-view LUT holds the air's light unshadowed; the composite subtracts this from the
// sky and ground the clouds leave visible, so shafts of lit air stand between the shadows of
// clouds, and under an overcast no glow of haze surrounds the sun. 1/8 x 1/2 resolution
// (passes/god_rays_pass.h says why); rgb in scene units as the frame exposes them. Zero with
// god_rays.enabled off.   [3.2.2; Hillaire 2020]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 2) uniform sampler2D sky_irradiance;  // 2 x 1: the frame's exposure
layout(set = 0, binding = 3) uniform sampler2D cloud_shadow_map;
layout(set = 0, binding = 4, rgba16f) uniform writeonly image2D rays;

#include "shared/cloud_shadow.glsl"
#include "shared/sky.glsl"

// Samples per knot: the air's terms (densities, extinction, the sun's transmittance, a LUT fetch
// and five exponentials) are evaluated every k_knot_samples samples and interpolated linearly
// between, the cloud shadow at every sample. Over a knot's span (4 samples of at most 1/32 of
// march.max_distance, ~5 km at the default 40 km) the air's density changes by a few per cent and
// the sun's transmittance less; the shadow map's texels change from sample to sample.
const int k_knot_samples = 4;

// One view ray's per-ray constants.
struct GodRay {
  vec3 dir;        // unit, world
  float start_m;   // where the marched span starts along dir
  float dt_m;      // sample spacing
  float dither;    // first sample's offset, in samples
  vec3 origin_km;  // the camera in the atmosphere's frame
  float phase_r;
  float phase_m;
};

// The air at sample index i (fractional positions allowed) along the ray: `source` the sunlight
// it scatters toward the camera per km of path (phase, scattering, the sun's transmittance),
// `extinction` per km.
void air_at(GodRay ray, float i, out vec3 source, out vec3 extinction) {
  AtmosphereParams a = f.atmosphere;
  vec3 p = ray.origin_km + ray.dir * ((ray.start_m + (i + ray.dither) * ray.dt_m) * 1e-3);
  float rp = length(p);
  float h = max(rp - a.shape.x, 0.0);
  vec3 density = atmosphere_densities(a, h);
  extinction = vec3(a.rayleigh) * density.x + vec3(a.mie.x + a.mie.y) * density.y +
               vec3(a.ozone) * density.z;
  vec3 sun = sun_transmittance(transmittance_lut, a, rp, dot(p, f.sun.direction) / rp);
  source = sun * (vec3(a.rayleigh) * density.x * ray.phase_r + vec3(a.mie.x * density.y * ray.phase_m));
}

// A sample's weight without the cloud shadow: what the air at it adds toward the camera seen
// through `view_t`, integrated exactly over the sample's step for constant source and
// extinction (Hillaire 2020, eq. 11 onward).
vec3 sample_weight(vec3 view_t, vec3 source, vec3 extinction, float dt_km) {
  return view_t * source * (1.0 - exp(-extinction * dt_km)) / max(extinction, vec3(1e-7));
}

// The sunlit air along the ray the clouds' shadow takes away, per unit of exposed sunlight.
// Knot k sits at sample k * k_knot_samples; the view transmittance advances from knot to knot
// through the extinction interpolated between them, as the samples see it.
vec3 shadowed_air(GodRay ray, int steps) {
  float dt_km = ray.dt_m * 1e-3;
  vec3 source, extinction;
  air_at(ray, 0.0, source, extinction);
  vec3 view_t = vec3(1.0);
  vec3 weight = sample_weight(view_t, source, extinction, dt_km);
  vec3 blocked = vec3(0.0);
  int knots = (steps + k_knot_samples - 1) / k_knot_samples;
  for (int k = 0; k < knots; ++k) {
    vec3 next_source, next_extinction;
    air_at(ray, float((k + 1) * k_knot_samples), next_source, next_extinction);
    // Sum of the interpolated extinction over the knot's samples, times dt.
    vec3 depth = (float(k_knot_samples) * extinction +
                  0.5 * float(k_knot_samples - 1) * (next_extinction - extinction)) * dt_km;
    vec3 next_view_t = view_t * exp(-depth);
    vec3 next_weight = sample_weight(next_view_t, next_source, next_extinction, dt_km);
    for (int j = 0; j < k_knot_samples; ++j) {
      int i = k * k_knot_samples + j;
      vec3 world = f.camera.position + ray.dir * (ray.start_m + (float(i) + ray.dither) * ray.dt_m);
      float shadow = (1.0 - cloud_shadow(cloud_shadow_map, world)) * float(i < steps);
      blocked += mix(weight, next_weight, float(j) / float(k_knot_samples)) * shadow;
    }
    extinction = next_extinction;
    view_t = next_view_t;
    weight = next_weight;
  }
  return blocked;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(rays);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  vec3 blocked = vec3(0.0);
  if (f.god_rays.enabled > 0.0 && f.sun.direction.y > 0.0) {
    vec2 uv = (vec2(pixel) + 0.5) / vec2(size);
    GodRay ray;
    ray.dir = camera_ray(uv * vec2(f.width, f.height), vec2(f.width, f.height));
    // The air that cloud shadows can reach: below the layer's top, to the ground or to
    // march.max_distance.
    vec2 span = shell_interval(f.camera.altitude_m, ray.dir.y, 0.0, f.clouds.top_m);
    span.y = min(span.y, span.x + f.march.max_distance_m);
    if (span.y > span.x) {
      int steps = int(f.god_rays.samples);
      float cos_theta = dot(ray.dir, f.sun.direction);
      ray.phase_r = rayleigh_phase(cos_theta);
      ray.phase_m = henyey_greenstein(cos_theta, f.atmosphere.mie.w);
      ray.start_m = span.x;
      ray.dt_m = (span.y - span.x) / float(steps);
      ray.origin_km = atmosphere_position(f.camera.position, f.camera.position,
                                          f.camera.altitude_m, f.atmosphere);
      // Interleaved-gradient dither of the first sample, per pixel: no banding; the bilinear
      // upsampling averages the grain. The same every frame: a value that changed per frame
      // would reach the loop's branches, and lavapipe compiles a shader again for every new
      // value of a uniform its branches read (resident memory then grows frame by frame).
      ray.dither = fract(52.9829189 * fract(dot(vec2(pixel), vec2(0.06711056, 0.00583715))));
      blocked = shadowed_air(ray, steps) * exposed_sunlight(sky_irradiance) * f.god_rays.strength;
    }
  }
  imageStore(rays, pixel, vec4(blocked, 1.0));
}
