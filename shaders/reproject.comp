#version 460
// Temporal reprojection [8.2]: the full-resolution clouds from this frame's samples (one pixel of
// every s x s block, s = f.temporal.trace_scale: 2 or 4) and the previous frame's result (a history image).
//
// For each pixel: find where its cloud was last frame (the cloud's depth along this frame's
// ray, moved back by the wind, projected with the previous frame's camera), fetch the history
// there, clip it to the box of this frame's nearby samples (so cloud edges that moved leave no
// trail), then blend in this frame's sample where this pixel was traced. Off-screen or first
// frame: the upsampled current samples alone. A static view converges to the mean of each
// pixel's jittered samples, i.e. to the full-resolution image.
//
// The block size and whether the scene has lightning are specialisation constants (set by
// passes/reprojection_pass.h from the graph's scene), not branches on frame parameters: lavapipe
// (Mesa 22.3) executes both sides of a branch even when the whole frame takes one, so block 2
// paid for block 4's 9-tap Catmull-Rom and every scene for the flash test.
#include "shared/gpu_params.h"

layout(local_size_x = NIMBUS_TILE, local_size_y = NIMBUS_TILE) in;
layout(constant_id = 0) const uint k_block = 2u;         // temporal.block, 2 or 4 (trace_scale)
layout(constant_id = 1) const bool k_lightning = false;  // lightning.enabled
// Rows where no ray meets the cloud layer (passes/frame_rows.h): this pipeline clears them, and
// has none of the reprojection's code.
layout(constant_id = 2) const bool k_clear = false;
layout(push_constant) uniform Push { DispatchRows rows; };
#include "shared/frame_uniform.glsl"
layout(set = 0, binding = 1) uniform sampler2D current;        // 1/s resolution
layout(set = 0, binding = 2) uniform sampler2D current_depth;  // 1/s resolution
layout(set = 0, binding = 3) uniform sampler2D history;        // previous frame, full resolution
// Read-write: the clear's dispatch adds its rows to the image the reprojection's began.
layout(set = 0, binding = 4, rgba16f) uniform image2D result;

#include "shared/sky.glsl"

// The clip box where a flash changed the light (deviations of this frame's samples nearby).
const float k_flash_clip_sigma = 0.5;
// Motion (pixels per frame) under which a pixel's content counts as still, fading to moving at
// the second: the history is clipped fully from there on. The default wind (10 m/s, 30 frames a
// second) moves clouds a few km away ~0.01-0.05 px a frame at 320x180 and 4x that at 1280x720,
// so near clouds at high resolution are clipped as before; a pan moves content several pixels.
const vec2 k_still_px = vec2(0.05, 0.25);

// Where a world point appeared on the previous frame's screen, in uv; z < 0 when behind it.
vec3 previous_uv(vec3 world) {
  vec3 d = world - f.prev_camera.position;
  float z = dot(d, f.prev_camera.forward);
  vec2 ndc = vec2(dot(d, f.prev_camera.right) / (z * f.prev_camera.tan_half_fov_x),
                  -dot(d, f.prev_camera.up) / (z * f.prev_camera.tan_half_fov_y));
  return vec3(ndc * 0.5 + 0.5, z);
}

// The history at uv, Catmull-Rom filtered (9 bilinear fetches): bilinear fetches blur a bit at
// every frame's resampling, which block 4, whose pixels are each refreshed only once in 16
// frames, would pile up under motion.
vec4 history_sharp(vec2 uv) {
  vec2 size = vec2(textureSize(history, 0));
  vec2 pos = uv * size;
  vec2 c1 = floor(pos - 0.5) + 0.5;
  vec2 t = pos - c1;
  vec2 w0 = t * (-0.5 + t * (1.0 - 0.5 * t));
  vec2 w1 = 1.0 + t * t * (-2.5 + 1.5 * t);
  vec2 w2 = t * (0.5 + t * (2.0 - 1.5 * t));
  vec2 w3 = t * t * (-0.5 + 0.5 * t);
  vec2 w12 = w1 + w2;
  vec2 u0 = (c1 - 1.0) / size, u12 = (c1 + w2 / w12) / size, u3 = (c1 + 2.0) / size;
  vec2 xs[3] = vec2[3](vec2(u0.x, w0.x), vec2(u12.x, w12.x), vec2(u3.x, w3.x));
  vec2 ys[3] = vec2[3](vec2(u0.y, w0.y), vec2(u12.y, w12.y), vec2(u3.y, w3.y));
  vec4 sum = vec4(0.0);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      sum += textureLod(history, vec2(xs[i].x, ys[j].x), 0.0) * (xs[i].y * ys[j].y);
  return sum;
}

// Did the lightning at `world` change since the previous frame (a flash starting, flickering or
// ending)? Its light is in the history but not in this frame's samples, or the other way round:
// there the history would leave a ghost of the flash for tens of frames.
bool lightning_changed_at(vec3 world) {
  if (f.lightning.changed <= 0.0) return false;
  for (int k = 0; k < NIMBUS_MAX_BOLTS; ++k)
    if (f.lightning.bolts[k].w != f.lightning.prev_intensity[k] &&
        distance(world, f.lightning.bolts[k].xyz) < f.lightning.reach_m)
      return true;
  return false;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) + ivec2(0, rows.first_row);
  ivec2 size = ivec2(f.width, f.height);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  if (k_clear) {
    imageStore(result, pixel, vec4(0.0));
    return;
  }
  ivec2 offset = ivec2(f.temporal.trace_offset_x, f.temporal.trace_offset_y);
  ivec2 quarter_size = textureSize(current, 0);
  const int scale = int(k_block);  // f.temporal.trace_scale: & (scale - 1) is the remainder
  ivec2 cell = (pixel - offset) / scale;
  bool traced = all(equal((pixel - offset) & (scale - 1), ivec2(0))) &&
                all(greaterThanEqual(pixel, offset));

  // This frame's estimate: the exact sample where traced, else bilinear between samples (which
  // sit at scale * cell + offset + 0.5 in full-resolution pixels).
  vec2 quarter_uv = ((vec2(pixel - offset) / float(scale)) + 0.5) / vec2(quarter_size);
  vec4 now = traced ? texelFetch(current, cell, 0) : textureLod(current, quarter_uv, 0.0);
  float depth = traced ? texelFetch(current_depth, cell, 0).r : textureLod(current_depth, quarter_uv, 0.0).r;

  // Neighbourhood of this frame's samples: mean and spread of the 3x3 cells around the pixel
  // (with block 4 they span 12 pixels; 2x2 cells helped moving edges but clipped away the detail
  // a static view converges to: 33.7 instead of 37 dB in the static test).
  ivec2 centre = clamp(pixel / scale, ivec2(0), quarter_size - 1);
  vec4 m1 = vec4(0.0), m2 = vec4(0.0);
  float far_depth = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) {
      ivec2 q = clamp(centre + ivec2(x, y), ivec2(0), quarter_size - 1);
      vec4 s = texelFetch(current, q, 0);
      m1 += s;
      m2 += s * s;
      far_depth = max(far_depth, texelFetch(current_depth, q, 0).r);
    }
  m1 /= 9.0;
  vec4 sigma = sqrt(max(m2 / 9.0 - m1 * m1, vec4(0.0)));

  vec4 outcome = now;
  if (f.temporal.has_history > 0.0) {
    // Where was this pixel's cloud last frame? Clear pixels use the nearby cloud's depth (an
    // edge moving in), or a point in the band the trace marches.
    vec3 dir = camera_ray(vec2(pixel) + 0.5, vec2(size));
    if (depth <= 0.0) depth = far_depth;
    if (depth <= 0.0) {
      vec2 span = march_interval(f.camera.altitude_m, dir.y, f.clouds.bottom_m, f.clouds.top_m,
                                 f.clouds.march_bottom_m, f.clouds.march_top_m,
                                 f.march.max_distance_m);
      depth = span.y > span.x ? mix(span.x, span.y, 0.3) : 1e5;
    }
    vec3 world = f.camera.position + dir * depth;
    // The wind carried the cloud here since last frame.
    world.xz -= f.wind.offset_m - f.wind.prev_offset_m;
    vec3 prev = previous_uv(world);
    if (prev.z > 0.0 && all(greaterThanEqual(prev.xy, vec2(0.0))) && all(lessThanEqual(prev.xy, vec2(1.0)))) {
      // How far this pixel's content moved since last frame, in pixels. Moving content gets a
      // tighter clip box and more of this frame's samples: history that lags behind would
      // otherwise show as an s x s checker where traced and untraced pixels meet.
      float motion = length((prev.xy - (vec2(pixel) + 0.5) / vec2(size)) * vec2(size));
      float gamma = mix(f.temporal.clip_sigma, 1.0, saturate(motion * 0.5));
      float fresh = saturate(motion * 0.25);
      // Still content (moved under k_still_px) keeps its history unclipped while the picture
      // has changed by motion alone for block^2 frames (f.temporal.steady_frames: not while the
      // sun, the camera's position, the weather over time or a flash changes it): the box of this
      // frame's samples is made of other pixels, and it clips away what only this pixel sees (a
      // thin sunlit edge between the traced rows, which a static view then never converges to:
      // stratocumulus 37.9 dB against 50.6 without the clip, 320x180).
      float steady = f.temporal.steady_frames >= k_block * k_block ? 1.0 : 0.0;
      float still = steady * (1.0 - smoothstep(k_still_px.x, k_still_px.y, motion));
      // Where a flash changed the light, the history is clipped tight to this frame's samples
      // and traced pixels take this frame's sample alone.
      if (k_lightning && lightning_changed_at(world)) {
        gamma = k_flash_clip_sigma;
        fresh = 1.0;
      }
      // The box, widened for still pixels to the range a history can hold (never negative, alpha
      // at most 1, half-float's largest): block 4's Catmull-Rom can ring below 0 at an edge.
      vec4 box_min = mix(m1 - gamma * sigma - 0.002, vec4(0.0), still);
      vec4 box_max = mix(m1 + gamma * sigma + 0.002, vec4(vec3(65504.0), 1.0), still);
      vec4 past = clamp(k_block == 4u ? history_sharp(prev.xy) : textureLod(history, prev.xy, 0.0),
                        box_min, box_max);
      // Where traced, this frame's sample joins the running mean (more of it as motion grows);
      // elsewhere the (clipped) history stands.
      outcome = traced ? mix(past, now, max(f.temporal.blend, fresh)) : past;
    }
  }
  imageStore(result, pixel, outcome);
}
