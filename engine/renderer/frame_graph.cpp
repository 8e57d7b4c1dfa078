#include "renderer/frame_graph.h"

#include <cmath>

#include "passes/passes.h"

namespace nimbus {
namespace {

// Unit vector for a compass heading (0 = north = -z, 90 = east = +x) and an elevation.
glm::vec3 direction(float azimuth_deg, float elevation_deg) {
  float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

gpu::SkyParams sky_params(const Scene& scene, uint32_t width, uint32_t height) {
  glm::vec3 forward = direction(scene.camera.yaw_deg, scene.camera.pitch_deg);
  glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  glm::vec3 up = glm::cross(right, forward);
  float tan_half = std::tan(glm::radians(scene.camera.fov_deg) * 0.5f);
  float aspect = float(width) / float(height);
  gpu::SkyParams p{};
  p.sun_direction = glm::vec4(direction(scene.sun.azimuth_deg, scene.sun.elevation_deg), 0);
  p.camera_right = glm::vec4(right, tan_half * aspect);
  p.camera_up = glm::vec4(up, tan_half);
  p.camera_forward = glm::vec4(forward, 0);
  p.width = width;
  p.height = height;
  return p;
}

}  // namespace

uint32_t readback_pixel_bytes(FrameOutput output) {
  return output == FrameOutput::Hdr ? 8 : 4;
}

FrameGraph build_frame_graph(RenderGraph& graph, PipelineCache& pipelines, const Scene& scene,
                             uint32_t width, uint32_t height, FrameOutput output) {
  FrameGraph frame;
  ImageHandle sky = add_placeholder_sky_pass(graph, pipelines, sky_params(scene, width, height));
  ImageHandle blurred = add_blur_pass(graph, pipelines, sky);
  frame.hdr = add_accumulate_pass(graph, pipelines, blurred);
  frame.ldr = add_tonemap_pass(graph, pipelines, frame.hdr, scene.tonemap.exposure);
  frame.readback = graph.import_buffer(
      "readback", {VkDeviceSize(width) * height * readback_pixel_bytes(output)});
  add_readback_pass(graph, output == FrameOutput::Hdr ? frame.hdr : frame.ldr, frame.readback);
  if (output == FrameOutput::Hdr) frame.ldr = {};
  return frame;
}

}  // namespace nimbus
