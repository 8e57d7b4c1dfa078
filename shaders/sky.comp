#version 460
// Sky pass: Hoffman-Preetham sky with the sun disc, ground below the horizon, and the cirrus
// layer (a 2D texture high above the volumetric clouds, drawn behind them).   [5.4, 5.7]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform Frame { FrameParams f; };
layout(set = 0, binding = 1) uniform sampler2D noise_2d;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D sky_out;

#include "shared/sky.glsl"

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= f.width || pixel.y >= f.height) return;
  vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(f.width, f.height));
  vec3 color = sky_with_sun(dir);

  float cirrus_coverage = f.cirrus.coverage;
  if (cirrus_coverage > 0.0 && dir.y > 0.0) {
    float t = ray_sphere(f.camera.altitude_m, dir.y, f.cirrus.altitude_m).y;
    vec3 p = f.camera.position + dir * t;
    // Streaks along the wind: stretch the noise 4:1 in the downwind direction.
    vec2 xz = p.xz + f.wind.offset_m * 2.0;
    vec2 along = f.wind.direction, across = vec2(-along.y, along.x);
    vec2 uv = vec2(dot(xz, along) * 0.25, dot(xz, across)) * f.cirrus.frequency;
    float n = textureLod(noise_2d, uv, 0.0).b;
    float alpha = saturate(remap(n, 1.0 - cirrus_coverage, 1.0, 0.0, 1.0));
    alpha *= saturate(dir.y * 8.0) * 0.7;  // thin near the horizon, never opaque
    float cos_theta = dot(dir, f.sun.direction);
    // Ice crystals: strongly forward scattering, lit by sun and sky.
    vec3 lit = f.sun.radiance * (0.1 + henyey_greenstein(cos_theta, 0.6)) + f.sky.ambient_top;
    color = mix(color, lit, alpha);
  }
  imageStore(sky_out, ivec2(pixel), vec4(color, 1.0));
}
