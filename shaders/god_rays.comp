#version 460
// God rays, volumetric: along each view ray, the sunlight the air would scatter toward the camera
// but the clouds' shadow takes away (single scattering, Rayleigh and Mie, through the cloud shadow
// map). The sky-view LUT holds the air's light unshadowed; the composite subtracts this from the
// sky and ground the clouds leave visible, so shafts of lit air stand between the shadows of
// clouds, and under an overcast no glow of haze surrounds the sun. Half resolution; rgb in scene
// units as the frame exposes them. Zero with god_rays.enabled off.   [3.2.2; Hillaire 2020]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(std430, set = 0, binding = 0) readonly buffer Frame { FrameParams f; };
layout(set = 0, binding = 1) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 2) uniform sampler2D sky_irradiance;  // 2 x 1: the frame's exposure
layout(set = 0, binding = 3) uniform sampler2D cloud_shadow_map;
layout(set = 0, binding = 4, rgba16f) uniform writeonly image2D rays;

#include "shared/cloud_shadow.glsl"
#include "shared/sky.glsl"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(rays);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  vec3 blocked = vec3(0.0);
  if (f.god_rays.enabled > 0.0 && f.sun.direction.y > 0.0) {
    vec2 uv = (vec2(pixel) + 0.5) / vec2(size);
    vec3 dir = camera_ray(uv * vec2(f.width, f.height), vec2(f.width, f.height));
    // The air that cloud shadows can reach: below the layer's top, to the ground or to
    // march.max_distance.
    vec2 span = shell_interval(f.camera.altitude_m, dir.y, 0.0, f.clouds.top_m);
    span.y = min(span.y, span.x + f.march.max_distance_m);
    if (span.y > span.x) {
      AtmosphereParams a = f.atmosphere;
      float cos_theta = dot(dir, f.sun.direction);
      float phase_r = rayleigh_phase(cos_theta);
      float phase_m = henyey_greenstein(cos_theta, a.mie.w);
      int steps = int(f.god_rays.samples);
      float dt = (span.y - span.x) / float(steps);
      // Interleaved-gradient dither of the first sample, per pixel: no banding; the bilinear
      // upsampling averages the grain. The same every frame: a value that changed per frame
      // would reach the loop's branches, and lavapipe compiles a shader again for every new
      // value of a uniform its branches read (resident memory then grows frame by frame).
      float dither = fract(52.9829189 * fract(dot(vec2(pixel), vec2(0.06711056, 0.00583715))));
      vec3 view_t = vec3(1.0);
      float dt_km = dt * 1e-3;
      for (int i = 0; i < steps; ++i) {
        vec3 world = f.camera.position + dir * (span.x + (float(i) + dither) * dt);
        vec3 p = atmosphere_position(world, f.camera.position, f.camera.altitude_m, a);
        float rp = length(p);
        float h = max(rp - a.shape.x, 0.0);
        vec3 density = atmosphere_densities(a, h);
        vec3 extinction = atmosphere_extinction(a, h);
        vec3 step_t = exp(-extinction * dt_km);
        float shadow = 1.0 - cloud_shadow(cloud_shadow_map, world);
        if (shadow > 0.0) {
          vec3 sun = sun_transmittance(transmittance_lut, a, rp, dot(p, f.sun.direction) / rp);
          vec3 scatter = vec3(a.rayleigh) * density.x * phase_r + vec3(a.mie.x * density.y * phase_m);
          blocked += view_t * sun * scatter * shadow * (1.0 - step_t) / max(extinction, vec3(1e-7));
        }
        view_t *= step_t;
      }
      blocked *= exposed_sunlight(sky_irradiance) * f.god_rays.strength;
    }
  }
  imageStore(rays, pixel, vec4(blocked, 1.0));
}
