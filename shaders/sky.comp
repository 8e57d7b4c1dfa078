#version 460
// Sky pass, the atmosphere's sky without cirrus (the default); shared/sky_main.glsl is the body.
#include "shared/sky_main.glsl"
