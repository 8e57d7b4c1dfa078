#version 460
// Sky pass with sky.model = preetham and the cirrus layer; shared/sky_main.glsl is the body.
#define NIMBUS_SKY_PREETHAM
#define NIMBUS_SKY_CIRRUS
#include "shared/sky_main.glsl"
