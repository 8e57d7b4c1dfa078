// The arithmetic of the frame limits, without a GPU: what the real frame needs at a size (planned
// from the same assembly the renderer uses, nothing allocated) against made-up device limits,
// one limit broken at a time, each refusal naming the limit and the numbers.
#include <gtest/gtest.h>

#include "passes/readback_pass.h"
#include "renderer/cloud_textures.h"
#include "renderer/frame_graph.h"
#include "renderer/frame_limits.h"
#include "renderer/host_buffers.h"

namespace nimbus {
namespace {

constexpr VkDeviceSize GiB = VkDeviceSize(1) << 30;

// The graph `nimbus render` runs at w x h (default scene), with its readback.
RenderGraph render_graph(uint32_t w, uint32_t h, bool hdr = false, bool temporal = true) {
  RenderGraph graph;
  HostBuffers buffers = HostBuffers::planning_only();
  Scene scene = default_scene();
  scene.temporal.enabled = temporal;
  CloudTextureHandles textures = add_cloud_textures(graph, scene, {}, buffers);
  FrameGraph frame = build_frame_graph(graph, {.scene = scene, .width = w, .height = h}, textures);
  BufferHandle readback = buffers.readback(graph, "readback", VkDeviceSize(w) * h * (hdr ? 8 : 4));
  add_readback_pass(graph, hdr ? frame.hdr : frame.ldr, readback);
  return graph;
}

// A roomy device: a discrete GPU with 16 GiB of VRAM and 32 GiB of host memory.
DeviceLimits roomy() {
  return {.device = "test GPU",
          .max_image_2d = 16384,
          .max_image_3d = 2048,
          .max_workgroups = {65535, 65535, 65535},
          .max_allocation = 4 * GiB,
          .max_buffer = 4 * GiB,
          .device_heap = 16 * GiB,
          .host_heap = 32 * GiB,
          .shared_heap = false};
}

TEST(FrameLimits, SmallFrameFits) {
  FrameNeeds needs = frame_needs(render_graph(320, 180), true);
  EXPECT_EQ(frame_limit_violation(needs, roomy()), std::nullopt);
  EXPECT_GT(needs.device_bytes, 0u);
  // The readback, and the profile LUT's staging buffer (128 x 64 RGBA8).
  EXPECT_EQ(needs.host_bytes, VkDeviceSize(320) * 180 * 4 + 128 * 64 * 4);
  EXPECT_FALSE(needs.dispatches.empty());
}

TEST(FrameLimits, MemoryGrowsWithThePixels) {
  // The noise volumes and the weather map are fixed; everything else is per pixel.
  const VkDeviceSize small = frame_needs(render_graph(1024, 1024), true).device_bytes;
  const VkDeviceSize big = frame_needs(render_graph(2048, 2048), true).device_bytes;
  const VkDeviceSize huge = frame_needs(render_graph(4096, 4096), true).device_bytes;
  EXPECT_GT(big - small, 0u);
  EXPECT_EQ(huge - big, 4 * (big - small)) << "the per-pixel part quadruples with both sides";
  // Without aliasing every transient has its own memory: more.
  EXPECT_GT(frame_needs(render_graph(2048, 2048), false).device_bytes, big);
}

TEST(FrameLimits, TheLargestFrameNeedsMoreThanAHeapOfTwoGiB) {
  FrameNeeds needs = frame_needs(render_graph(16384, 16384, true), true);
  // 2^28 pixels: the readback alone is 8 bytes a pixel, 2 GiB.
  EXPECT_EQ(needs.host_bytes, 2 * GiB + 128 * 64 * 4);  // and the profile LUT's staging
  EXPECT_GT(needs.device_bytes, 8 * GiB);
  DeviceLimits cpu = roomy();
  cpu.device_heap = cpu.host_heap = 2 * GiB;
  cpu.shared_heap = true;
  auto message = frame_limit_violation(needs, cpu);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("the frame needs "), std::string::npos) << *message;
  EXPECT_NE(message->find("of device memory, the device's largest heap has 2.00 GiB"),
            std::string::npos)
      << *message;
}

TEST(FrameLimits, SharedHeapHoldsDeviceAndHostBytesTogether) {
  FrameNeeds needs = frame_needs(render_graph(1024, 1024), true);
  DeviceLimits limits = roomy();
  limits.shared_heap = true;
  limits.device_heap = limits.host_heap = needs.device_bytes + needs.host_bytes;
  EXPECT_EQ(frame_limit_violation(needs, limits), std::nullopt) << "exactly full fits";
  limits.device_heap = limits.host_heap = needs.device_bytes + needs.host_bytes - 1;
  EXPECT_TRUE(frame_limit_violation(needs, limits));
  // Separate heaps: the device part alone fits the device heap.
  limits.shared_heap = false;
  limits.device_heap = needs.device_bytes;
  EXPECT_EQ(frame_limit_violation(needs, limits), std::nullopt);
  limits.host_heap = needs.host_bytes - 1;
  auto message = frame_limit_violation(needs, limits);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("host-visible memory"), std::string::npos) << *message;
}

TEST(FrameLimits, ImageSideAboveTheDeviceLimitNamesTheImage) {
  DeviceLimits limits = roomy();
  limits.max_image_2d = 1024;
  EXPECT_EQ(frame_limit_violation(frame_needs(render_graph(1024, 512), true), limits),
            std::nullopt);
  auto message = frame_limit_violation(frame_needs(render_graph(1025, 512), true), limits);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("would be 1025x512, the device's largest 2D image is 1024 a side"),
            std::string::npos)
      << *message;
  // The noise volumes are 3D: 128 a side.
  limits = roomy();
  limits.max_image_3d = 64;
  message = frame_limit_violation(frame_needs(render_graph(64, 64), true), limits);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("largest 3D image is 64 a side"), std::string::npos) << *message;
}

TEST(FrameLimits, WorkgroupCountsFollowTheTileAndAreChecked) {
  EXPECT_EQ(workgroups_for(1, false), 1u);
  EXPECT_EQ(workgroups_for(8, false), 1u);
  EXPECT_EQ(workgroups_for(9, false), 2u);
  EXPECT_EQ(workgroups_for(16384, false), 2048u);
  EXPECT_EQ(workgroups_for(128, true), 32u);
  FrameNeeds needs = frame_needs(render_graph(1000, 200), true);
  uint64_t widest = 0;
  for (const DispatchNeed& d : needs.dispatches) widest = std::max(widest, d.groups[0]);
  EXPECT_EQ(widest, 125u) << "the full-resolution passes: 1000 / 8";
  DeviceLimits limits = roomy();
  limits.max_workgroups = {124, 65535, 65535};
  auto message = frame_limit_violation(needs, limits);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("would dispatch 125 workgroups along x, the device allows 124"),
            std::string::npos)
      << *message;
}

TEST(FrameLimits, OneAllocationAboveTheMaximumIsRefused) {
  FrameNeeds needs = frame_needs(render_graph(4096, 4096, true), true);
  // The largest single block: a 4096^2 RGBA16F image (128 MiB) or the 8-byte readback (128 MiB).
  EXPECT_EQ(needs.largest_allocation, VkDeviceSize(4096) * 4096 * 8);
  DeviceLimits limits = roomy();
  limits.max_allocation = needs.largest_allocation - 1;
  auto message = frame_limit_violation(needs, limits);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("needs one allocation of 128.0 MiB"), std::string::npos) << *message;
  limits = roomy();
  limits.max_buffer = 64 << 20;
  message = frame_limit_violation(needs, limits);
  ASSERT_TRUE(message);
  EXPECT_NE(message->find("buffer 'readback' would hold 128.0 MiB"), std::string::npos) << *message;
}

TEST(FrameLimits, WithoutTemporalTheAccumulationHistoryCounts) {
  const FrameNeeds temporal = frame_needs(render_graph(1024, 1024, false, true), true);
  const FrameNeeds full = frame_needs(render_graph(1024, 1024, false, false), true);
  EXPECT_NE(temporal.device_bytes, full.device_bytes);
}

TEST(FrameLimits, BytesReadAsPeopleWriteThem) {
  EXPECT_EQ(limit_bytes_text(VkDeviceSize(9.1 * double(GiB))), "9.10 GiB");
  EXPECT_EQ(limit_bytes_text(12 << 20), "12.0 MiB");
}

}  // namespace
}  // namespace nimbus
