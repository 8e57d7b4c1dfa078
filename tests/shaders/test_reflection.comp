#version 460
// Never dispatched: its interface exercises the reflection parser (tests/shader_bindings_test.cpp)
// with what the real shaders do not use: a matrix, an array and a nested struct in the push
// constants, a descriptor array in set 1, a texel buffer, a write-only storage buffer.
layout(local_size_x = 1) in;
struct Inner {
  vec2 a;
  float b;
};
layout(push_constant) uniform Push {
  mat4 m;       // 0..64
  float f[3];   // 64..76 (std430: stride 4)
  Inner inner;  // 80..92 (aligned to 8, declared 12 bytes, occupies 16)
  uint last;    // 96..100
} p;
layout(set = 1, binding = 0) uniform sampler2D pair[2];
layout(set = 0, binding = 3) uniform samplerBuffer texels;
layout(set = 0, binding = 1) writeonly buffer Out {
  vec4 value;
} result;
void main() {
  result.value = p.m[0] * p.f[1] + vec4(p.inner.a, p.inner.b, float(p.last)) +
                 texture(pair[0], vec2(0)) + texture(pair[1], vec2(0)) + texelFetch(texels, 0);
}
