#version 460
// Aerial-perspective froxels: over the camera's frustum (x, y = screen, z = distance, slice w
// at march.max_distance * w^2), the light the air scatters toward the camera in front of that
// distance (rgb, per unit of sunlight in space) and the mean transmittance of the path (a). The
// sunlight on the air is shadowed by the clouds (the cloud shadow map), so under an overcast the
// air glows no more around the sun than the clouds let it. The cloud trace fades its clouds with
// it. Per frame.   [Hillaire 2020, section 5.4]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 2) uniform sampler2D multiscatter_lut;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image3D aerial_out;
layout(set = 0, binding = 4) uniform sampler2D cloud_shadow_map;

// integrate_scattering (shared/atmosphere.glsl) shades its sunlight with this.
#define NIMBUS_CLOUD_SHADOWED_SCATTERING
float scattering_cloud_shadow(vec3 p_km);

#include "shared/atmosphere.glsl"
#include "shared/cloud_shadow.glsl"
#include "shared/sky.glsl"

// The cloud shadow at a point of the atmosphere's frame (km from the planet's centre), back in
// the cloud model's frame (atmosphere_position's inverse).
float scattering_cloud_shadow(vec3 p_km) {
  vec3 camera_km = vec3(0.0, camera_radius_km(), 0.0);
  return cloud_shadow(cloud_shadow_map, f.camera.position + (p_km - camera_km) * 1e3);
}

void main() {
  ivec3 size = imageSize(aerial_out);
  ivec2 column = ivec2(gl_GlobalInvocationID.xy);
  if (column.x >= size.x || column.y >= size.y) return;
  AtmosphereParams a = f.atmosphere;
  vec2 uv = (vec2(column) + 0.5) / vec2(size.xy);
  vec3 dir = camera_ray(uv * vec2(f.width, f.height), vec2(f.width, f.height));
  vec3 origin = atmosphere_position(f.camera.position, f.camera.position, f.camera.altitude_m, a);
  float max_km = f.march.max_distance_m * 1e-3;
  // Each slice's light is the one before it plus the segment between them, seen through the
  // path in front: two sub-steps a slice are ample for paths this short.
  vec3 light = vec3(0.0), transmittance = vec3(1.0);
  float t = 0.0;
  for (int z = 0; z < size.z; ++z) {
    float t_next = aerial_slice_distance((float(z) + 0.5) / float(size.z), max_km);
    vec3 segment_t;
    vec3 segment = integrate_scattering(transmittance_lut, multiscatter_lut, a,
                                        origin + dir * t, dir, f.sun.direction, t_next - t, 2,
                                        false, segment_t);
    light += transmittance * segment;
    transmittance *= segment_t;
    t = t_next;
    float mean_t = dot(transmittance, vec3(1.0 / 3.0));
    imageStore(aerial_out, ivec3(column, z), vec4(light, mean_t));
  }
}
