#version 460
// Composite of a debug view (--debug-view); shared/composite_main.glsl is the body.
#define NIMBUS_COMPOSITE_DEBUG
#include "shared/composite_main.glsl"
