// Sky colour toward a direction, shared by the sky pass and the cloud pass's aerial perspective.
// Needs `f` (FrameParams) in scope: reads f.camera, f.sun and f.sky.   [5.7, 7.1]
#ifndef NIMBUS_SKY_GLSL
#define NIMBUS_SKY_GLSL
#include "shared/cloud_math.h"

// The sky without the sun disc; below the horizon, ground/ocean lit by sun and sky, fading into
// the horizon haze.
vec3 sky_without_sun(vec3 dir) {
  vec3 sun_dir = f.sun.direction;
  vec3 horizon = sky_radiance(normalize(vec3(dir.x, 0.0, dir.z) + vec3(0, 1e-3, 0)), sun_dir,
                              f.sun.radiance, 0.76);
  if (dir.y >= 0.0) return sky_radiance(dir, sun_dir, f.sun.radiance, 0.76);
  vec3 irradiance = f.sun.radiance * max(sun_dir.y, 0.0) / k_pi + f.sky.ambient_top;
  vec3 ground = f.sky.ground * irradiance;
  // Aerial perspective: the ground fades into the horizon colour near the horizon.
  float haze = exp(-(-dir.y) * 40.0);
  return mix(ground, horizon, haze);
}

vec3 sky_with_sun(vec3 dir) {
  vec3 sky = sky_without_sun(dir);
  float cos_sun = dot(dir, f.sun.direction);
  // The sun disc, with a soft limb; its radiance dwarfs the sky, as it should.
  float disc = smoothstep(f.sun.cos_disc_radius, mix(f.sun.cos_disc_radius, 1.0, 0.3), cos_sun);
  if (dir.y > -0.01) sky += f.sun.radiance * disc * 2000.0;
  return sky;
}

// Camera ray through pixel centre + offset.
vec3 camera_ray(vec2 pixel, vec2 size) {
  vec2 ndc = (pixel / size) * 2.0 - 1.0;
  return normalize(f.camera.forward + ndc.x * f.camera.tan_half_fov_x * f.camera.right -
                   ndc.y * f.camera.tan_half_fov_y * f.camera.up);
}

#endif
