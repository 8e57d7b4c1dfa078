#version 460
// Temporal reprojection, temporal.block 4, no lightning; shared/reproject_main.glsl is the body.
#define NIMBUS_REPROJECT_BLOCK 4
#include "shared/reproject_main.glsl"
