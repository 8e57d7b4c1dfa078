// Which rows of the frame can show what, from the camera alone. lavapipe (Mesa 22.3) pays for a
// shader's code in every pixel it is compiled into, whatever its branches say (a loop's body runs
// once even with no lane in it), so a pass whose work ends at the horizon draws the rows beyond
// it with a second pipeline that lacks that code (the sky's ground: sky_pass.h; the cloud march:
// cloud_trace_pass.h; the clouds' reprojection: reprojection_pass.h).
// One pass a file, header only; this one is a helper of those three.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "graph/gpu_graph.h"
#include "passes/passes.h"
#include "shared/cloud_math.h"

namespace nimbus {

// The camera never rolls (frame_params.cpp: its right vector is level), so the rays of one row
// share the sign of their height component forward.y - ndc_y * tan_half_fov_y * up.y
// (shared/sky.glsl, camera_ray), which falls down the frame; false for one that would roll.
inline bool camera_is_level(const gpu::CameraBlock& camera) {
  return camera.right.y == 0.0f && camera.up.y * camera.tan_half_fov_y > 0.0f;
}

// The height component of row `row`'s rays (before they are normalised) and the largest dir.y of
// the normalised rays of that row: the rays at its ends, which lie furthest from the centre.
struct RowRise {
  float rise;
  float highest_dir_y;
};
inline RowRise row_rise(const gpu::CameraBlock& camera, uint32_t row, uint32_t height) {
  const float ndc_y = (float(row) + 0.5f) / float(height) * 2.0f - 1.0f;
  const float rise = camera.forward.y - ndc_y * camera.tan_half_fov_y * camera.up.y;
  const float x = camera.tan_half_fov_x, y = ndc_y * camera.tan_half_fov_y;
  // forward, right and up are orthonormal: |forward + a right + b up|^2 = 1 + a^2 + b^2.
  const float longest = std::sqrt(1.0f + x * x + y * y), shortest = std::sqrt(1.0f + y * y);
  return {rise, rise >= 0.0f ? rise / shortest : rise / longest};
}

// The first row of a `height`-row frame from which every row down may see the ground (its rays
// point down): the rows above point up. A margin of 1e-3 in the rise and one row more keep the
// GPU's rounding on the ground's side. 0 (every row) for a camera that rolls.
inline uint32_t first_ground_row(const gpu::CameraBlock& camera, uint32_t height) {
  if (!camera_is_level(camera)) return 0;
  for (uint32_t row = 0; row < height; ++row)
    if (row_rise(camera, row, height).rise < 1e-3f) return row > 0 ? row - 1 : 0;
  return height;
}

// The first row of the frame `p` from which no row's ray meets the cloud shell as the trace
// asks it (shared/cloud_trace.glsl, cloud_march_span: about the Earth's centre under the world's
// origin, where the density's heights are measured): below the horizon of a camera under the
// layer, rays that hit the ground or pass under the shell. Under the layer the rays that meet it
// are the ones that rise most, so each row is judged by its highest ray, raised by 1e-3 for the
// GPU's rounding and by the tilt of that centre's vertical at a camera off the origin (d / R
// radians at d from it; none at the origin). `height` (every row) for a camera that rolls or
// sits in or above the layer (there the rays that meet it are the ones that fall most, from any
// row).
inline uint32_t first_cloudless_row(const gpu::FrameParams& p, uint32_t height) {
  const double off = std::hypot(double(p.camera.position.x), double(p.camera.position.z));
  const double r = double(gpu::k_earth_radius_m);
  const float altitude = float(std::hypot(off, r + p.camera.position.y) - r);  // exact at d = 0
  const float tilt = float(off / r);
  if (!camera_is_level(p.camera) || !(altitude < p.clouds.bottom_m)) return height;
  uint32_t row = height;
  while (row > 0) {
    const float dir_y = row_rise(p.camera, row - 1, height).highest_dir_y + 1e-3f + tilt;
    const gpu::vec2 span = gpu::shell_interval(altitude, dir_y, p.clouds.bottom_m, p.clouds.top_m);
    if (span.y > span.x) break;
    --row;
  }
  return row;
}

// The two split rows of one frame: computed once per frame from its parameters (frame_graph.cpp,
// as the frame-params pass makes them) and read by the split passes as they record their
// dispatches. Before any frame: no row split off (every row sees ground, none is cloudless).
struct FrameRows {
  uint32_t first_ground_row = 0;
  uint32_t first_cloudless_row = 0;
};
inline FrameRows frame_rows(const gpu::FrameParams& p, uint32_t height) {
  return {first_ground_row(p.camera, height), first_cloudless_row(p, height)};
}

// `rows` rounded down to whole tiles (NIMBUS_TILE rows of workgroup), so that the dispatch above a
// split ends where the one below begins.
inline uint32_t whole_tiles(uint32_t rows) {
  return rows / NIMBUS_TILE * NIMBUS_TILE;
}

// Which rows a pass of a split draws: all of them (no split), those above the split, or those
// from it down (that pass keeps what the first wrote: its images are read-write).
enum class RowPart { All, Above, Beyond };

// A pass's image written by rows: the pass beyond the split adds to what the one above wrote.
inline PassBuilder& write_rows(PassBuilder& pass, ImageHandle image, RowPart part) {
  return part == RowPart::Beyond ? pass.storage_read_write(image) : pass.storage_write(image);
}

// The passes that draw a frame of `rows` rows, `columns` wide, in workgroups of group_x x group_y:
// one pass `name` over every row without `frame_rows`, else `name` over the rows above
// split(*frame_rows) (evaluated per frame, where the dispatch is recorded) and `beyond_name` over
// the rest.
// declare(pass, part) names each pass's shader (with gpu::DispatchRows, the first row, as its
// push constant) and its resources; the passes record the dispatch.
struct RowPasses {
  std::string name, beyond_name;
  uint32_t columns, rows, group_x, group_y;
};
template <typename Declare>
void add_row_passes(RenderGraph& graph, const RowPasses& p,
                    std::shared_ptr<const FrameRows> frame_rows,
                    std::function<uint32_t(const FrameRows&)> split, Declare declare) {
  auto add = [&](const std::string& name, RowPart part) {
    PassBuilder pass = graph.add_pass(name);
    declare(pass, part);
    pass.execute([=](PassContext& ctx) {
      const uint32_t at = frame_rows ? std::min(split(*frame_rows), p.rows) : p.rows;
      const uint32_t first = part == RowPart::Beyond ? at : 0;
      const uint32_t last = part == RowPart::Above ? at : p.rows;
      ctx.dispatch(gpu::DispatchRows{.first_row = first}, PassContext::groups(p.columns, p.group_x),
                   PassContext::groups(last - first, p.group_y));
    });
  };
  if (!frame_rows) {
    add(p.name, RowPart::All);
    return;
  }
  add(p.name, RowPart::Above);
  add(p.beyond_name, RowPart::Beyond);
}

}  // namespace nimbus
