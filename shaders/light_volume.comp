#version 460
// Light volume: the light cone of the cloud trace (light_density, shared/cloud_density.glsl),
// evaluated once per texel of a low-resolution box over the cloud layer around the camera
// (mapping in shared/cloud_math.h), so an in-cloud step of the trace reads its optical depth
// toward the sun with one trilinear fetch instead of seven density samples. r = sum(density *
// length) toward the sun in metres, exactly what the cone returns at the texel's centre.
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_VOLUME_GROUP_X, local_size_y = NIMBUS_VOLUME_GROUP_Y,
       local_size_z = NIMBUS_VOLUME_GROUP_Z) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler3D base_noise;
layout(set = 0, binding = 2) uniform sampler3D detail_noise;
layout(set = 0, binding = 3) uniform sampler2D noise_2d;
layout(set = 0, binding = 4) uniform sampler2D weather_map;
layout(set = 0, binding = 5, r32f) uniform writeonly image3D light_volume;
layout(set = 0, binding = 6) buffer Counters { CloudCounters counters; };
layout(set = 0, binding = 7) uniform sampler2D cloud_profiles;  // renderer/profile_lut.h

// `nimbus bench`: every counted fetch taken twice (cloud_fetch in cloud_density.glsl).
layout(constant_id = 0) const bool k_fetch_twice = false;
#define NIMBUS_FETCH_TWICE k_fetch_twice
#include "shared/cloud_density.glsl"

void main() {
  ivec3 size = imageSize(light_volume);
  ivec3 texel = ivec3(gl_GlobalInvocationID);
  if (all(lessThan(texel, size))) {
    vec3 g = vec3(texel) / vec3(max(size - 1, ivec3(1)));
    float radius = f.march.max_distance_m;
    vec2 offset = vec2(light_volume_unwarp(g.x * 2.0 - 1.0, radius),
                       light_volume_unwarp(g.z * 2.0 - 1.0, radius));
    vec2 xz = f.camera.position.xz + offset;
    float height = mix(f.clouds.bottom_m, f.clouds.top_m, g.y);
    vec3 world = vec3(xz.x, world_y_at_height(xz, height), xz.y);
    imageStore(light_volume, texel, vec4(light_density_from(world, k_cone_near)));
  }
  // One atomic per subgroup, not per invocation.
  uint density = subgroupAdd(n_density), cheap = subgroupAdd(n_cheap),
       light = subgroupAdd(n_light);
  if (subgroupElect()) {
    atomicAdd(counters.density_samples, density);
    atomicAdd(counters.cheap_samples, cheap);
    atomicAdd(counters.light_samples, light);
  }
}
