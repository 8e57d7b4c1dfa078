#version 460
// Multiple-scattering LUT (psi_ms of Hillaire 2020, section 5.5): at each altitude and sun
// cosine, the second-order light that isotropic scattering gathers from the whole sphere, summed
// over all orders as the geometric series L2 / (1 - f_ms). Depends on the atmosphere only.
#include "shared/atmosphere.glsl"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(set = 0, binding = 0) uniform sampler2D transmittance_lut;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D multiscatter_out;
layout(push_constant) uniform Push { AtmosphereParams a; };

const int k_directions = 8;  // 8 x 8 directions over the sphere, stratified
const int k_steps = 20;

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(multiscatter_out);
  if (texel.x >= size.x || texel.y >= size.y) return;
  vec2 unit = vec2(texel) / vec2(size - 1);
  float mu_s = unit.x * 2.0 - 1.0;
  float r = a.shape.x + unit.y * (a.shape.y - a.shape.x);
  r = clamp(r, a.shape.x + 0.001, a.shape.y - 0.001);
  vec3 origin = vec3(0.0, r, 0.0);
  vec3 sun_dir = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), mu_s, 0.0);
  const float isotropic = 1.0 / (4.0 * k_pi);

  vec3 second_order = vec3(0.0), transfer = vec3(0.0);
  for (int i = 0; i < k_directions; ++i) {
    for (int j = 0; j < k_directions; ++j) {
      float cos_z = 1.0 - 2.0 * (float(i) + 0.5) / float(k_directions);
      float phi = 2.0 * k_pi * (float(j) + 0.5) / float(k_directions);
      float sin_z = sqrt(max(1.0 - cos_z * cos_z, 0.0));
      vec3 dir = vec3(sin_z * cos(phi), cos_z, sin_z * sin(phi));
      float mu = cos_z;
      float t_ground = distance_to_ground(r, mu, a.shape.x);
      float t_end = t_ground >= 0.0 ? t_ground : distance_to_sphere_exit(r, mu, a.shape.y);
      float dt = t_end / float(k_steps);
      vec3 view_t = vec3(1.0), light = vec3(0.0), gathered = vec3(0.0);
      for (int s = 0; s < k_steps; ++s) {
        vec3 p = origin + dir * ((float(s) + 0.5) * dt);
        float rp = length(p);
        float h = max(rp - a.shape.x, 0.0);
        vec3 density = atmosphere_densities(a, h);
        vec3 scattering = vec3(a.rayleigh) * density.x + vec3(a.mie.x * density.y);
        vec3 extinction = atmosphere_extinction(a, h);
        vec3 sun = sun_transmittance(transmittance_lut, a, rp, dot(p, sun_dir) / rp);
        vec3 step_t = exp(-extinction * dt);
        vec3 integral = view_t * (1.0 - step_t) / max(extinction, vec3(1e-7));
        light += integral * scattering * sun * isotropic;
        gathered += integral * scattering;  // unit isotropic light scattered once more
        view_t *= step_t;
      }
      if (t_ground >= 0.0) {
        vec3 p = origin + dir * t_ground;
        float mu_g = dot(normalize(p), sun_dir);
        light += view_t * transmittance_lookup(transmittance_lut, a, a.shape.x, mu_g) *
                 saturate(mu_g) * a.shape.z / k_pi;
      }
      // Uniform directions: the sphere's integral with the isotropic phase is the mean.
      second_order += light / float(k_directions * k_directions);
      transfer += gathered / float(k_directions * k_directions);
    }
  }
  vec3 psi = second_order / max(vec3(1.0) - transfer, vec3(1e-3));
  imageStore(multiscatter_out, texel, vec4(psi, 1.0));
}
