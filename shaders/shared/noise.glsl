// Tileable procedural noise for baking the cloud volumes [4.5, 6.1]. Every function takes a
// `period` in lattice cells and wraps its lattice coordinates, so a texture that covers exactly
// one period tiles seamlessly under repeat sampling.
#ifndef NIMBUS_NOISE_GLSL
#define NIMBUS_NOISE_GLSL

// PCG-style 3D integer hash (Jarzynski & Olano 2020, "Hash Functions for GPU Rendering").
uvec3 pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

vec3 hash33(ivec3 cell, uint seed) {
  return vec3(pcg3d(uvec3(cell) + uvec3(seed, seed * 7u, seed * 13u))) * (1.0 / 4294967295.0);
}

ivec3 wrap(ivec3 cell, int period) { return ((cell % period) + period) % period; }

// Gradient (Perlin) noise with quintic fade, in [-1, 1] roughly.
float perlin(vec3 p, int period, uint seed) {
  ivec3 i = ivec3(floor(p));
  vec3 f = fract(p);
  vec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float result = 0.0;
  float corners[8];
  for (int c = 0; c < 8; ++c) {
    ivec3 o = ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    vec3 g = normalize(hash33(wrap(i + o, period), seed) * 2.0 - 1.0 + 1e-6);
    corners[c] = dot(g, f - vec3(o));
  }
  float x00 = mix(corners[0], corners[1], u.x), x10 = mix(corners[2], corners[3], u.x);
  float x01 = mix(corners[4], corners[5], u.x), x11 = mix(corners[6], corners[7], u.x);
  result = mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
  return result * 1.5;
}

// fBm of Perlin noise: octaves double the frequency (and the period) and halve the amplitude;
// result in [0, 1].
float perlin_fbm(vec3 p, int period, int octaves, uint seed) {
  float sum = 0.0, amplitude = 0.5, norm = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * perlin(p, period, seed + uint(o));
    norm += amplitude;
    p *= 2.0;
    period *= 2;
    amplitude *= 0.5;
  }
  return clamp(sum / norm * 0.5 + 0.5, 0.0, 1.0);
}

// Inverted Worley (cellular) noise: 1 at feature points, falling to 0 a cell away.
float worley_inverted(vec3 p, int period, uint seed) {
  ivec3 i = ivec3(floor(p));
  vec3 f = fract(p);
  float nearest = 1e9;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) {
        ivec3 o = ivec3(x, y, z);
        vec3 feature = vec3(o) + hash33(wrap(i + o, period), seed);
        vec3 d = feature - f;
        nearest = min(nearest, dot(d, d));
      }
  return 1.0 - clamp(sqrt(nearest), 0.0, 1.0);
}

// Worley fBm at three octaves, weights 0.625 / 0.25 / 0.125.   [6.1]
float worley_fbm(vec3 p, int period, uint seed) {
  return 0.625 * worley_inverted(p, period, seed) +
         0.25 * worley_inverted(p * 2.0, period * 2, seed + 17u) +
         0.125 * worley_inverted(p * 4.0, period * 4, seed + 31u);
}

#endif
