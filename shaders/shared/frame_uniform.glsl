// The frame's parameters (FrameParams, gpu_params.h) as `f`: the uniform buffer at set 0,
// binding 0 (the pass declares it with uniform_read).
//
// Included by every shader that reads the frame's parameters.
// A uniform buffer, not a storage buffer: lavapipe (Mesa 22.3) reads a uniform at an offset
// that is the same for every lane once for all 8 of them, and a storage buffer's value lane by
// lane. The sky, the reprojection and the cloud shadow map took 2.2-3x as long reading a
// storage buffer (146, 153 and 72 ms against 66, 63 and 30 ms at 1280x720).
//
// Indexed by a zero the compiler cannot see (the dispatch's depth in groups less one, capped at
// 0 for a deeper dispatch): lavapipe specialises a shader on the uniform
// values at constant offsets that its branches read ("uniform inlining"), and where that drops
// enough code it compiles the shader again at every frame's bind without freeing the old copy,
// so resident memory grows by 150-300 KiB a frame (tests/soak_test.cpp catches it). At an offset
// known only at run time it cannot inline them; the lanes still share the one read.
#ifndef NIMBUS_FRAME_UNIFORM_GLSL
#define NIMBUS_FRAME_UNIFORM_GLSL
layout(set = 0, binding = 0) uniform Frame { FrameParams frame_params[1]; };
#define f frame_params[min(int(gl_NumWorkGroups.z) - 1, 0)]
#endif
