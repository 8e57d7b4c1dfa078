#version 460
// Cloud trace: march each camera ray through the cloud shell, front to back, with the Nubis
// density and lighting model. Output: rgb = in-scattered light (premultiplied), a = 1 -
// transmittance, and the transmittance-weighted distance of the cloud (for reprojection).
// With f.temporal.trace_scale = 2 (or 4) it traces one pixel of every 2x2 (4x4) block into a
// quarter-size (1/16-size) image, the pixel given by f.temporal.trace_offset_x/y (rotating over
// 4 or 16 frames)   [8.2]. Each
// optimisation of the thesis is a switch in f.flags; with all of them off the picture is the same, only slower.
// [6.3-6.7, 7.1-7.4]
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_vote : require
#include "shared/cloud_trace.glsl"
