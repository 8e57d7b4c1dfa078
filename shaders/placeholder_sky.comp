#version 460
// Placeholder frame content until the cloud model lands: a sky gradient by view direction, a sun
// disc and a glow around it, in linear HDR. Samples are jittered per frame so accumulation
// anti-aliases the disc edge.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0, rgba16f) uniform writeonly image2D out_hdr;
layout(push_constant) uniform Push { SkyParams p; };

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= p.width || pixel.y >= p.height) return;
  vec2 ndc = ((vec2(pixel) + 0.5 + p.jitter) / vec2(p.width, p.height)) * 2.0 - 1.0;
  vec3 dir = normalize(p.camera_forward.xyz + ndc.x * p.camera_right.w * p.camera_right.xyz -
                       ndc.y * p.camera_up.w * p.camera_up.xyz);
  vec3 sun = p.sun_direction.xyz;
  float up = dir.y;
  vec3 zenith = vec3(0.20, 0.38, 0.80);
  vec3 horizon = vec3(0.75, 0.82, 0.95);
  vec3 ground = vec3(0.18, 0.20, 0.22);
  vec3 sky = up >= 0.0 ? mix(horizon, zenith, pow(up, 0.5)) : mix(horizon, ground, pow(-up, 0.4));
  float cos_sun = dot(dir, sun);
  sky += vec3(1.0, 0.9, 0.7) * pow(max(cos_sun, 0.0), 64.0) * 0.8;
  if (cos_sun > 0.99995) sky += vec3(40.0, 36.0, 30.0);  // the sun disc, ~0.57 degrees
  imageStore(out_hdr, ivec2(pixel), vec4(sky, 1.0));
}
