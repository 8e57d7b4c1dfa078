#version 460
// Temporal reprojection, temporal.block 4 with lightning; shared/reproject_main.glsl is the body.
#define NIMBUS_REPROJECT_BLOCK 4
#define NIMBUS_REPROJECT_LIGHTNING
#include "shared/reproject_main.glsl"
