#version 460
// Sky-view LUT: the sky's radiance seen from the camera's altitude in every direction (ground
// and haze below the horizon included), per unit of sunlight in space, in the camera's local
// frame: x = azimuth from the sun, y = zenith angle (shared/atmosphere.h). Per frame: it
// follows the sun and the camera's altitude. The sky pass draws from it.   [Hillaire 2020, 5.3]
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 2) uniform sampler2D multiscatter_lut;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D sky_view_out;

#include "shared/atmosphere.glsl"

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(sky_view_out);
  if (texel.x >= size.x || texel.y >= size.y) return;
  AtmosphereParams a = f.atmosphere;
  vec3 origin = atmosphere_position(f.camera.position, f.camera.position, f.camera.altitude_m, a);
  float r = origin.y;
  float horizon_zenith = acos(horizon_mu(r, a.shape.x));
  vec2 angles = sky_view_angles((vec2(texel) + 0.5) / vec2(size), horizon_zenith);
  // Local frame: the sun in the x-y plane at azimuth 0.
  float mu_s = f.sun.direction.y;
  vec3 sun_dir = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), mu_s, 0.0);
  vec3 dir = vec3(sin(angles.x) * cos(angles.y), cos(angles.x), sin(angles.x) * sin(angles.y));
  vec3 transmittance;
  vec3 sky = integrate_scattering(transmittance_lut, multiscatter_lut, a, origin, dir, sun_dir,
                                  -1.0, 32, true, transmittance);
  imageStore(sky_view_out, texel, vec4(sky, 1.0));
}
