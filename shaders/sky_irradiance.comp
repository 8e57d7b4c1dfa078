#version 460
// Sky light at the cloud layer, per unit of sunlight in space: texel 0 the mean radiance of the
// whole sphere seen from the layer's bottom (the sky above, haze and sunlit ground below: what
// a cloud base gathers), texel 1 the mean radiance of the sky above the layer's top. The cloud
// trace's ambient light runs between them with height; the cirrus takes texel 1.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 2) uniform sampler2D multiscatter_lut;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D irradiance_out;

#include "shared/atmosphere.glsl"

const int k_rows = 8, k_columns = 8, k_steps = 16;

void main() {
  int texel = int(gl_GlobalInvocationID.x);
  if (texel > 1 || gl_GlobalInvocationID.y > 0u) return;
  AtmosphereParams a = f.atmosphere;
  bool top = texel == 1;
  float altitude_km = (top ? f.clouds.top_m : f.clouds.bottom_m) * 1e-3;
  vec3 origin = vec3(0.0, a.shape.x + altitude_km, 0.0);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < k_rows; ++i) {
    // Equal solid angle per row: uniform in the zenith cosine (the upper half for the top).
    float u = (float(i) + 0.5) / float(k_rows);
    float cos_z = top ? u : 1.0 - 2.0 * u;
    float sin_z = sqrt(max(1.0 - cos_z * cos_z, 0.0));
    for (int j = 0; j < k_columns; ++j) {
      float phi = 2.0 * k_pi * (float(j) + 0.5) / float(k_columns);
      vec3 dir = vec3(sin_z * cos(phi), cos_z, sin_z * sin(phi));
      vec3 transmittance;
      sum += integrate_scattering(transmittance_lut, multiscatter_lut, a, origin, dir,
                                  f.sun.direction, -1.0, k_steps, true, transmittance);
    }
  }
  imageStore(irradiance_out, ivec2(texel, 0), vec4(sum / float(k_rows * k_columns), 1.0));
}
