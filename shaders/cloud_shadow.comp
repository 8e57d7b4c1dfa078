#version 460
// Cloud shadow map: per texel of a top-down map around the camera (shared/cloud_shadow.glsl), the
// transmittance of sunlight through the cloud layer along the sun ray that leaves the layer's
// bottom there, from the density the trace marches (shared/cloud_density.glsl). Per frame; the
// ground, the aerial perspective and the god rays read it. Its samples are not in the trace's
// counters (those measure the march).
#extension GL_KHR_shader_subgroup_vote : require
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler3D base_noise;
layout(set = 0, binding = 2) uniform sampler3D detail_noise;
layout(set = 0, binding = 3) uniform sampler2D noise_2d;
layout(set = 0, binding = 4) uniform sampler2D weather_map;
layout(set = 0, binding = 5, r32f) uniform writeonly image2D shadow_map;
layout(set = 0, binding = 6) uniform sampler2D cloud_profiles;  // renderer/profile_lut.h

#include "shared/cloud_density.glsl"
#include "shared/cloud_shadow.glsl"

// Samples along each sun ray through the layer: the map's texels are hundreds of metres, so a
// step of ~1/16 of the layer resolves what they can show.
const int k_shadow_steps = 16;

void main() {
  ivec2 size = imageSize(shadow_map);
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, size))) return;
  {
    float through = 1.0;
    if (f.sun.direction.y > 0.0) {
      vec2 xz = cloud_shadow_xz((vec2(texel) + 0.5) / vec2(size), float(size.x));
      vec3 start = vec3(xz.x, world_y_at_height(xz, f.clouds.march_bottom_m), xz.y);
      vec3 sun = f.sun.direction;
      float length_m = cloud_shadow_march_m();
      float dt = length_m / float(k_shadow_steps);
      float depth = 0.0;
      // Steps where no lane of the group finds a base shape add nothing, and are passed over by
      // a loop of base samples alone: lavapipe runs every block of a loop body on every pass,
      // whatever its lanes' branches say, so only a loop's trip count saves the detail fetch.
      // The same sums in the same order as sampling every step in full.
      int i = 0;
      for (;;) {
        Point s;
        float base = 0.0;
        for (; i < k_shadow_steps; ++i) {
          s = locate(start + sun * (float(i) + 0.5) * dt);
          // One mip coarser than the trace: the map's texels are far larger than its steps.
          base = base_at(s, 1.0);
          if (!subgroupAll(base <= 0.0)) break;
        }
        if (i >= k_shadow_steps) break;
        float density = density_from_base(s, base, 1.0);
        depth += density * (1.0 + s.weather.g * f.light.precipitation_absorption) * dt;
        ++i;
      }
      through = exp(-depth * f.clouds.extinction_per_m);
    }
    imageStore(shadow_map, texel, vec4(through));
  }
}
