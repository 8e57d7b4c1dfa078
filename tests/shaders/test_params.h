// Parameters of the GPU test shaders, shared by C++ and GLSL like shaders/shared/gpu_params.h.
#ifndef NIMBUS_TEST_PARAMS_H
#define NIMBUS_TEST_PARAMS_H
#include "shared/gpu_params.h"
#ifdef __cplusplus
namespace nimbus::gpu {
#endif

struct TestParams {
  vec4 value;
  uint width;
  uint height;
};
NIMBUS_SIZE(TestParams, 24)

#ifdef __cplusplus
}  // namespace nimbus::gpu
#endif
#endif
