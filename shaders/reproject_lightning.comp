#version 460
// Temporal reprojection, block 2 with lightning; shared/reproject_main.glsl is the body.
#define NIMBUS_REPROJECT_BLOCK 2
#define NIMBUS_REPROJECT_LIGHTNING
#include "shared/reproject_main.glsl"
