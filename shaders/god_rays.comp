#version 460
// Crepuscular rays [3.2.2]: a screen-space radial blur, toward the sun's screen position, of the
// sunlight the clouds let through near the sun (after Mitchell, GPU Gems 3, ch. 13). Half
// resolution; the composite adds it, scaled by the sun's colour. Zero when the sun is not in
// front of the camera.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform Frame { FrameParams f; };
layout(set = 0, binding = 1) uniform sampler2D clouds;  // full resolution, a = 1 - transmittance
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2D rays;

#include "shared/sky.glsl"

// Light source: clear sky around the sun.
float source(vec2 uv) {
  vec3 dir = camera_ray(uv * vec2(f.width, f.height), vec2(f.width, f.height));
  float near_sun = smoothstep(0.985, 1.0, dot(dir, f.sun.direction));
  return near_sun * (1.0 - textureLod(clouds, uv, 0.0).a);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(rays);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  float light = 0.0;
  if (f.god_rays.visible > 0.0) {
    vec2 uv = (vec2(pixel) + 0.5) / vec2(size);
    int samples = int(f.god_rays.samples);
    vec2 step_uv = (f.god_rays.sun_uv - uv) / float(samples);
    float weight = 1.0;
    for (int i = 0; i < samples; ++i) {
      light += source(uv) * weight;
      weight *= f.god_rays.decay;
      uv += step_uv;
    }
    light *= f.god_rays.strength / float(samples);
  }
  imageStore(rays, pixel, vec4(light));
}
