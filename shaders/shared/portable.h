// Lets one header of functions compile as GLSL and as C++ (with GLM), so the CPU tests exercise
// exactly the code the shaders run. Write functions with NIMBUS_FN, constants with NIMBUS_CONST,
// and only use what both languages have (vec2/3/4, dot, mix, clamp, exp, sqrt, pow, ...).
#ifndef NIMBUS_PORTABLE_H
#define NIMBUS_PORTABLE_H

#ifdef __cplusplus
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>
#define NIMBUS_FN inline
#define NIMBUS_CONST inline constexpr
namespace nimbus::gpu {
using glm::abs;
using glm::acos;
using glm::clamp;
using glm::cos;
using glm::dot;
using glm::exp;
using glm::length;
using glm::log;
using glm::max;
using glm::min;
using glm::mix;
using glm::normalize;
using glm::pow;
using glm::smoothstep;
using glm::sqrt;
using glm::step;
using glm::tan;
using uint = uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
}  // namespace nimbus::gpu
#else
#define NIMBUS_FN
#define NIMBUS_CONST const
#endif

#endif
