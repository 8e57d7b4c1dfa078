#version 460
// Cloud trace with optimise.light_volume: clouds.comp with the light cone of every in-cloud step
// read from the light volume (light_volume.comp) in one trilinear fetch.
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_vote : require
#define NIMBUS_LIGHT_VOLUME
#include "shared/cloud_trace.glsl"
