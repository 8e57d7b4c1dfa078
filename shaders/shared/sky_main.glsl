// The sky pass's body (sky.comp and its variants include it): the sky from the sky-view LUT, the
// sun disc through the atmosphere, the ground below the horizon (in the LUT too) with the clouds'
// shadows on it, and the cirrus layer (a 2D texture high above the volumetric clouds, drawn
// behind them).   [5.4, 5.7; Hillaire 2020]
//
// The scene's sky model and whether it has cirrus are compile-time switches, not branches on
// frame parameters: lavapipe (Mesa 22.3) executes both sides of a branch, even one whose
// condition is the same for the whole frame, so a Preetham sky and a cirrus layer each cost
// every frame that does not draw them. The graph is rebuilt whenever either changes
// (passes/sky_pass.h picks the variant):
//   NIMBUS_SKY_PREETHAM   sky.model = preetham above the horizon
//   NIMBUS_SKY_CIRRUS     cirrus.coverage > 0
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
// Whether this pipeline draws the ground (passes/sky_pass.h): lavapipe runs the ground's code in
// every pixel it is compiled into (a loop's body runs once even with no lane in it), so the rows
// above the horizon are drawn by a pipeline without it.
layout(constant_id = 0) const bool k_ground = true;
layout(push_constant) uniform Push { DispatchRows rows; };
#include "shared/frame_uniform.glsl"
// Read-write: the ground's dispatch adds its rows to the image the sky's dispatch began.
layout(set = 0, binding = 1, rgba16f) uniform image2D sky_out;
layout(set = 0, binding = 2) uniform sampler2D sky_view;           // sky view lut
layout(set = 0, binding = 3) uniform sampler2D transmittance_lut;  // transmittance lut
layout(set = 0, binding = 4) uniform sampler2D sky_irradiance;     // 2 x 1: cloud bottom, top
layout(set = 0, binding = 5) uniform sampler2D cloud_shadow_map;   // cloud_shadow.comp
#ifdef NIMBUS_SKY_CIRRUS
layout(set = 0, binding = 6) uniform sampler2D noise_2d;  // the cirrus' texture (last: only here)
#endif

#include "shared/cloud_shadow.glsl"
#include "shared/sky.glsl"

#ifdef NIMBUS_SKY_PREETHAM
#include "shared/preetham.h"

// sky.model = preetham: the Perez/Preetham sky (shared/preetham.h) above the horizon at
// sky.turbidity, in scene units, faded out as the sun sets (the model ends at the horizon).
vec3 preetham_radiance(vec3 dir, float sunlight) {
  float theta_s = acos(clamp(f.sun.direction.y, -1.0, 1.0));
  float gamma = acos(clamp(dot(dir, f.sun.direction), -1.0, 1.0));
  vec3 xyY = preetham_xyY(f.keys.sky_turbidity, theta_s, max(dir.y, 0.0), gamma);
  float day = smoothstep(-0.1, 0.02, f.sun.direction.y);
  return max(xyY_to_linear_srgb(xyY), vec3(0.0)) * k_preetham_scale * sunlight * day;
}
#endif

// Midpoint samples of the air between the camera and the ground (ground_light). The air's
// densities fall off over 1.2 km (Mie) and 8 km (Rayleigh), smoothly along any ray to the ground:
// 12 samples and 1 gave the same 320x180 default frame within 0.01 dB, 4 keep a margin.
const int k_ground_steps = 4;

// The ground's light beyond what the sky-view LUT holds (its ground term, shared/atmosphere.glsl,
// is the ground sunlit everywhere), seen through the air in front: less the sunlight the clouds'
// shadows keep from it, plus the sky's light on it (the LUT has none; a flat ground sees the
// upper half of the sphere the sky irradiance averages, so about 2 pi times that mean radiance).
// Zero where the ray misses the ground.
vec3 ground_light(vec3 dir, float sunlight) {
  if (!k_ground) return vec3(0.0);
  vec2 hit = ray_sphere(f.camera.altitude_m, dir.y, 0.0);
  bool on_ground = dir.y < 0.0 && hit.x <= hit.y;
  vec3 light = vec3(0.0);
  // A loop of 0 or 1 trips (lavapipe runs its body once even where no lane is on the ground, so
  // it saves nothing there: k_ground is what keeps the ground's cost out of the sky's rows).
  for (int once = on_ground ? 1 : 0; once > 0; --once) {
    vec3 ground = f.camera.position + dir * (hit.x > 0.0 ? hit.x : hit.y);
    float shade = 1.0 - cloud_shadow(cloud_shadow_map, ground);
    AtmosphereParams a = f.atmosphere;
    vec3 up = normalize(atmosphere_position(ground, f.camera.position, f.camera.altitude_m, a));
    float mu_s = dot(up, f.sun.direction);
    vec3 sun = transmittance_lookup(transmittance_lut, a, a.shape.x, mu_s) * saturate(mu_s);
    vec3 sky = 2.0 * k_pi * texelFetch(sky_irradiance, ivec2(0, 0), 0).rgb;
    // The air between camera and ground, integrated (a ratio of two transmittance-LUT lookups
    // loses all precision on grazing rays, the long ones near the horizon).
    vec3 depth = vec3(0.0);
    float dt_km = distance(ground, f.camera.position) * 1e-3 / float(k_ground_steps);
    for (int i = 0; i < k_ground_steps; ++i) {
      vec3 p = mix(f.camera.position, ground, (float(i) + 0.5) / float(k_ground_steps));
      vec3 pa = atmosphere_position(p, f.camera.position, f.camera.altitude_m, a);
      depth += atmosphere_extinction(a, max(length(pa) - a.shape.x, 0.0)) * dt_km;
    }
    vec3 view_t = exp(-depth);
    light = view_t * (sky - sun * shade) * (a.shape.z / k_pi) * sunlight;
  }
  return light;
}

#ifdef NIMBUS_SKY_CIRRUS
// The sky's colour `color` behind the cirrus layer toward `dir`, with the layer over it.
vec3 over_cirrus(vec3 color, vec3 dir, float sunlight) {
  float cirrus_coverage = f.cirrus.coverage;
  float t = cirrus_distance(f.camera.altitude_m, dir.y, f.cirrus.altitude_m);
  if (cirrus_coverage <= 0.0 || t <= 0.0) return color;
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
  return mix(color, lit, alpha);
}
#endif

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy + uvec2(0, rows.first_row);
  if (pixel.x >= f.width || pixel.y >= f.height) return;
  vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(f.width, f.height));
  float sunlight = exposed_sunlight(sky_irradiance);
  vec3 color =
      sky_view_radiance(sky_view, dir, sunlight) + sun_disc_radiance(transmittance_lut, dir, sunlight);
  color = max(color + ground_light(dir, sunlight), vec3(0.0));
#ifdef NIMBUS_SKY_PREETHAM
  if (dir.y >= 0.0)
    color = preetham_radiance(dir, sunlight) + sun_disc_radiance(transmittance_lut, dir, sunlight);
#endif
#ifdef NIMBUS_SKY_CIRRUS
  color = over_cirrus(color, dir, sunlight);
#endif
  imageStore(sky_out, ivec2(pixel), vec4(color, 1.0));
}
