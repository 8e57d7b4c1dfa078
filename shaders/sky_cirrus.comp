#version 460
// Sky pass with the cirrus layer (cirrus.coverage > 0); shared/sky_main.glsl is the body.
#define NIMBUS_SKY_CIRRUS
#include "shared/sky_main.glsl"
