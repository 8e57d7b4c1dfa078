#version 460
// Composite, the picture (no debug view); shared/composite_main.glsl is the body.
#include "shared/composite_main.glsl"
