#version 460
// Sky pass: the sky from the sky-view LUT, the sun disc through the atmosphere, the ground
// below the horizon (in the LUT too), and the cirrus layer (a 2D texture high above the
// volumetric clouds, drawn behind them).   [5.4, 5.7; Hillaire 2020]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform Frame { FrameParams f; };
layout(set = 0, binding = 1) uniform sampler2D noise_2d;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D sky_out;
layout(set = 0, binding = 3) uniform sampler2D sky_view;           // sky view lut
layout(set = 0, binding = 4) uniform sampler2D transmittance_lut;  // transmittance lut
layout(set = 0, binding = 5) uniform sampler2D sky_irradiance;     // 2 x 1: cloud bottom, top

#include "shared/sky.glsl"

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= f.width || pixel.y >= f.height) return;
  vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(f.width, f.height));
  float sunlight = exposed_sunlight(sky_irradiance);
  vec3 color =
      sky_view_radiance(sky_view, dir, sunlight) + sun_disc_radiance(transmittance_lut, dir, sunlight);

  float cirrus_coverage = f.cirrus.coverage;
  float t = cirrus_distance(f.camera.altitude_m, dir.y, f.cirrus.altitude_m);
  if (cirrus_coverage > 0.0 && t > 0.0) {
    vec3 p = f.camera.position + dir * t;
    vec2 uv = cirrus_uv(p.xz, f.wind.offset_m, f.wind.direction, f.cirrus.frequency);
    float n = textureLod(noise_2d, uv, 0.0).b;
    float alpha = saturate(remap(n, 1.0 - cirrus_coverage, 1.0, 0.0, 1.0));
    alpha *= saturate(dir.y * 8.0) * 0.7;  // thin near the horizon, never opaque
    float cos_theta = dot(dir, f.sun.direction);
    // Ice crystals: strongly forward scattering, lit by the sun at their height and the sky.
    vec3 pa = atmosphere_position(p, f.camera.position, f.camera.altitude_m, f.atmosphere);
    float rp = length(pa);
    vec3 sun = sunlight *
               sun_transmittance(transmittance_lut, f.atmosphere, rp, dot(pa, f.sun.direction) / rp);
    vec3 sky_light = texelFetch(sky_irradiance, ivec2(1, 0), 0).rgb * sunlight;
    vec3 lit = sun * (0.1 + henyey_greenstein(cos_theta, 0.6)) + sky_light;
    color = mix(color, lit, alpha);
  }
  imageStore(sky_out, ivec2(pixel), vec4(color, 1.0));
}
