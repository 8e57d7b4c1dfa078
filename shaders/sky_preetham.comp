#version 460
// Sky pass with sky.model = preetham above the horizon; shared/sky_main.glsl is the body.
#define NIMBUS_SKY_PREETHAM
#include "shared/sky_main.glsl"
