#version 460
// Temporal reprojection, block 2 (the default), no lightning; shared/reproject_main.glsl is the body.
#define NIMBUS_REPROJECT_BLOCK 2
#include "shared/reproject_main.glsl"
