// Colour helpers shared by the post-processing shaders.
#ifndef NIMBUS_COLOR_GLSL
#define NIMBUS_COLOR_GLSL

// Hable's Uncharted 2 filmic curve (Hable, "Filmic Tonemapping Operators", GDC 2010), with his
// published constants: shoulder A, linear B, angle C, toe D, toe numerator E, denominator F.
vec3 hable_partial(vec3 x) {
  const float A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
  return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

vec3 hable_tonemap(vec3 color, float white_point) {
  // Hable multiplies by an exposure bias of 2 before the curve.
  return hable_partial(2.0 * color) / hable_partial(vec3(white_point));
}

// IEC 61966-2-1 sRGB transfer function, linear -> encoded.
vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

#endif
