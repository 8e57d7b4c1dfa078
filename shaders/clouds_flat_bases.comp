#version 460
// Cloud trace without the height term that darkens cloud bases (Schneider 2017): the march's
// single scattering is then the physical one, which tests/reference_test.cpp compares with the
// path-traced reference (FrameSettings::flat_bases). Not used by any command.
#extension GL_KHR_shader_subgroup_arithmetic : require
#define NIMBUS_FLAT_BASES
#include "shared/cloud_trace.glsl"
