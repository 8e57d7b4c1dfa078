// Real multi-pass graphs on the GPU (lavapipe in CI) with synchronization validation on: mixed
// storage and sampled use, an aliased pair of transients, a history image across frames. The
// numbers that come back are checked exactly.
#include <nimbus_test_shaders.h>

#include <cmath>
#include <cstring>

#include "gpu_test_support.h"
#include "graph/gpu_graph.h"
#include "test_params.h"
#include "vk/check.h"
#include "vk/commands.h"

namespace nimbus {
namespace {

using testing::validated_context;
using testing::ValidationGuard;

constexpr uint32_t W = 37, H = 23;  // not multiples of the 8x8 tile, to test the bounds checks

struct TestRig {
  const Context& context = validated_context();
  Allocator allocator{context};
  Samplers samplers{context};
  PipelineCache pipelines{context, &nimbus::test_shaders::spirv, &nimbus::test_shaders::reflection};
  CommandRunner commands{context};
};

ImageDesc rgba32f() {
  return {.width = W, .height = H, .format = VK_FORMAT_R32G32B32A32_SFLOAT};
}

gpu::TestParams params(float v) {
  return {glm::vec4(v), W, H};
}

// Copies a W x H RGBA32F image into a host-read buffer at the end of the frame.
void add_readback_pass(RenderGraph& graph, ImageHandle image, BufferHandle readback) {
  graph.add_pass("readback")
      .transfer_src(image)
      .transfer_dst(readback)
      .execute([=](PassContext& ctx) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {W, H, 1};
        vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(image).image(),
                               access_info(Access::TransferSrc).layout,
                               ctx.buffer(readback).buffer(), 1, &region);
      });
  graph.mark_output(readback, Access::HostRead);
}

// Six passes: fill a; b = a + 10 (sampled); fill c (aliases a); d = b + c (storage + sampled);
// history += d; readback of the history. Per frame f: a = f+1, c = 100 (f+1), so
// d = 101 f + 111 and after n frames the history holds sum_{f<n} d.
struct SumGraph {
  ImageHandle a, b, c, d, history;
  BufferHandle readback;
  RenderGraph graph;

  SumGraph() {
    a = graph.create_image("a", rgba32f());
    b = graph.create_image("b", rgba32f());
    c = graph.create_image("c", rgba32f());
    d = graph.create_image("d", rgba32f());
    history = graph.create_history_image("sum", rgba32f());
    readback = graph.import_buffer("readback", {VkDeviceSize(W) * H * 16});
    const uint32_t gx = PassContext::groups(W, NIMBUS_TILE),
                   gy = PassContext::groups(H, NIMBUS_TILE);
    graph.add_pass("fill a")
        .shader("test_fill")
        .push<gpu::TestParams>()
        .storage_write(a)
        .execute([=](PassContext& ctx) { ctx.dispatch(params(float(ctx.frame() + 1)), gx, gy); });
    graph.add_pass("b = a + 10")
        .shader("test_add_sampled")
        .push<gpu::TestParams>()
        .sampled_read(a, SamplerKind::NearestClamp)
        .storage_write(b)
        .execute([=](PassContext& ctx) { ctx.dispatch(params(10), gx, gy); });
    graph.add_pass("fill c")
        .shader("test_fill")
        .push<gpu::TestParams>()
        .storage_write(c)
        .execute([=](PassContext& ctx) {
          ctx.dispatch(params(100.0f * float(ctx.frame() + 1)), gx, gy);
        });
    graph.add_pass("d = b + c")
        .shader("test_combine")
        .push<gpu::TestParams>()
        .storage_read(b)
        .sampled_read(c)
        .storage_write(d)
        .execute([=](PassContext& ctx) { ctx.dispatch(params(0), gx, gy); });
    graph.add_pass("sum += d")
        .shader("test_history_sum")
        .push<gpu::TestParams>()
        .history_read(history)
        .storage_read(d)
        .storage_write(history)
        .execute([=](PassContext& ctx) { ctx.dispatch(params(0), gx, gy); });
    add_readback_pass(graph, history, readback);
  }
};

std::vector<float> run_sum_graph(TestRig& rig, uint32_t frames, bool aliasing,
                                 Plan* plan_out = nullptr) {
  SumGraph sum;
  Buffer readback(rig.context, rig.allocator, VkDeviceSize(W) * H * 16,
                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostReadback, "readback");
  BufferHandle readback_handle = sum.readback;
  GpuGraph gpu(rig.context, rig.allocator, rig.samplers, rig.pipelines, std::move(sum.graph));
  gpu.bind_import(readback_handle, readback);
  gpu.build({.aliasing = aliasing});
  for (uint32_t f = 0; f < frames; ++f) {
    gpu.record(rig.commands.begin(), f);
    rig.commands.submit_and_wait();
  }
  if (plan_out) *plan_out = gpu.plan();
  std::vector<float> out(size_t(W) * H * 4);
  std::memcpy(out.data(), readback.mapped(), out.size() * sizeof(float));
  return out;
}

float expected_sum(uint32_t frames) {
  float total = 0;
  for (uint32_t f = 0; f < frames; ++f) total += 101.0f * f + 111.0f;
  return total;
}

TEST(GpuGraph, SixPassGraphWithAliasingAndHistoryComputesExactSums) {
  ValidationGuard guard;
  TestRig rig;
  Plan plan;
  std::vector<float> result = run_sum_graph(rig, 3, true, &plan);
  // The graph really aliased a and c (a's last use is "b = a + 10", c's first "fill c").
  ASSERT_EQ(plan.slots.size(), 3u) << "expected a/c sharing, b and d alone";
  bool shared = false;
  for (const MemorySlot& s : plan.slots) shared = shared || s.resources.size() == 2;
  EXPECT_TRUE(shared);
  const float want = expected_sum(3);  // 111 + 212 + 313 = 636
  ASSERT_EQ(want, 636.0f);
  for (size_t i = 0; i < result.size(); ++i)
    ASSERT_EQ(result[i], want) << "texel " << i / 4 << " channel " << i % 4;
}

TEST(GpuGraph, FirstFrameHistoryIsClearedNotGarbage) {
  ValidationGuard guard;
  TestRig rig;
  std::vector<float> result = run_sum_graph(rig, 1, true);
  for (float v : result) ASSERT_EQ(v, 111.0f);
}

TEST(GpuGraph, AliasingDoesNotChangeResults) {
  ValidationGuard guard;
  TestRig rig;
  EXPECT_EQ(run_sum_graph(rig, 4, true), run_sum_graph(rig, 4, false));
}

TEST(GpuGraph, PassUsingAnUndeclaredResourceIsRejected) {
  ValidationGuard guard;
  TestRig rig;
  RenderGraph graph;
  ImageHandle a = graph.create_image("a", rgba32f());
  ImageHandle b = graph.create_image("b", rgba32f());
  graph.add_pass("writes a").storage_write(a);
  graph.add_pass("sneaky").storage_write(b).execute([&](PassContext& ctx) {
    ctx.image(a);  // a is not declared here
  });
  graph.mark_output(a);
  graph.mark_output(b);
  GpuGraph gpu(rig.context, rig.allocator, rig.samplers, rig.pipelines, std::move(graph));
  gpu.build();
  VkCommandBuffer cmd = rig.commands.begin();
  EXPECT_THROW(gpu.record(cmd, 0), std::logic_error);
  rig.commands.submit_and_wait();
}

// A dispatch pushes exactly the struct its pass declared, and only a pass that names a shader
// dispatches.
TEST(GpuGraph, DispatchesThatDisagreeWithTheirPassAreRejected) {
  ValidationGuard guard;
  TestRig rig;
  struct Short {
    float value;
  };
  struct SameSize {  // as large as TestParams, but not it
    float values[6];
  };
  static_assert(sizeof(SameSize) == sizeof(gpu::TestParams));
  enum class Wrong { NoShader, Size, Struct };
  for (Wrong wrong : {Wrong::NoShader, Wrong::Size, Wrong::Struct}) {
    RenderGraph graph;
    ImageHandle a = graph.create_image("a", rgba32f());
    PassBuilder pass = graph.add_pass("fill a");
    if (wrong != Wrong::NoShader) pass.shader("test_fill").push<gpu::TestParams>();
    pass.storage_write(a).execute([&](PassContext& ctx) {
      if (wrong == Wrong::Struct)
        ctx.dispatch(SameSize{}, 1, 1);
      else
        ctx.dispatch(Short{1}, 1, 1);
    });
    graph.mark_output(a);
    GpuGraph gpu(rig.context, rig.allocator, rig.samplers, rig.pipelines, std::move(graph));
    gpu.build();
    VkCommandBuffer cmd = rig.commands.begin();
    const char* want = wrong == Wrong::NoShader ? "names no shader"
                       : wrong == Wrong::Size   ? "pushes 4 bytes"
                                                : "pushes a struct other than";
    try {
      gpu.record(cmd, 0);
      ADD_FAILURE() << "recorded a dispatch its pass does not allow: " << want;
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
    rig.commands.submit_and_wait();
  }
}

// build() checks every pass against its shader's reflection before it creates a pipeline.
TEST(GpuGraph, BuildRejectsAPassWhoseShaderDisagrees) {
  ValidationGuard guard;
  TestRig rig;
  RenderGraph graph;
  ImageHandle a = graph.create_image("a", rgba32f());
  ImageHandle b = graph.create_image("b", rgba32f());
  graph.add_pass("fill a").storage_write(a);
  // test_copy_storage reads binding 0 and writes binding 1; this pass swaps them.
  graph.add_pass("copy backwards")
      .shader("test_copy_storage")
      .push<gpu::TestParams>()
      .storage_write(b)
      .storage_read(a);
  graph.mark_output(b);
  GpuGraph gpu(rig.context, rig.allocator, rig.samplers, rig.pipelines, std::move(graph));
  EXPECT_THROW(gpu.build(), GraphError);
}

// The guard above is only worth something if the layer catches what a missing graph barrier
// would cause. Remove the one barrier between a storage write and a storage read (no layout
// change involved, so only synchronization validation can see it) and expect a report.
void run_copy_graph(TestRig& rig, bool strip_barrier) {
  RenderGraph graph;
  ImageHandle a = graph.create_image("a", rgba32f());
  ImageHandle b = graph.create_image("b", rgba32f());
  graph.add_pass("fill a")
      .shader("test_fill")
      .push<gpu::TestParams>()
      .storage_write(a)
      .execute([&](PassContext& ctx) { ctx.dispatch(params(1), 5, 3); });
  graph.add_pass("copy a to b")
      .shader("test_copy_storage")
      .push<gpu::TestParams>()
      .storage_read(a)
      .storage_write(b)
      .execute([&](PassContext& ctx) { ctx.dispatch(params(0), 5, 3); });
  graph.mark_output(b);
  GpuGraph gpu(rig.context, rig.allocator, rig.samplers, rig.pipelines, std::move(graph));
  gpu.build();
  if (strip_barrier) {
    std::vector<Barrier>& barriers = gpu.plan_for_testing().frames[0].steps[1].barriers;
    ASSERT_EQ(barriers[0].resource, a.index);
    ASSERT_EQ(barriers[0].old_layout, barriers[0].new_layout);
    barriers.erase(barriers.begin());
  }
  gpu.record(rig.commands.begin(), 0);
  rig.commands.submit_and_wait();
}

// One shader, two values of its specialisation constant: each graph's pass sees its own (the
// pipeline cache keys pipelines by shader and constants), and a constant set twice is rejected.
std::vector<float> run_specialised_fill(TestRig& rig, uint32_t offset) {
  RenderGraph graph;
  ImageHandle image = graph.create_image("filled", rgba32f());
  BufferHandle readback = graph.import_buffer("readback", {VkDeviceSize(W) * H * 16});
  graph.add_pass("fill + offset")
      .shader("test_specialised_fill")
      .specialise(0, offset)
      .push<gpu::TestParams>()
      .storage_write(image)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(params(1.5f), PassContext::groups(W, NIMBUS_TILE),
                     PassContext::groups(H, NIMBUS_TILE));
      });
  add_readback_pass(graph, image, readback);
  Buffer buffer(rig.context, rig.allocator, VkDeviceSize(W) * H * 16,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostReadback, "readback");
  GpuGraph gpu(rig.context, rig.allocator, rig.samplers, rig.pipelines, std::move(graph));
  gpu.bind_import(readback, buffer);
  gpu.build({});
  gpu.record(rig.commands.begin(), 0);
  rig.commands.submit_and_wait();
  std::vector<float> out(size_t(W) * H * 4);
  std::memcpy(out.data(), buffer.mapped(), out.size() * sizeof(float));
  return out;
}

TEST(GpuGraph, SpecialisationConstantsReachTheShader) {
  ValidationGuard guard;
  TestRig rig;
  for (uint32_t offset : {5u, 7u, 5u}) {
    std::vector<float> out = run_specialised_fill(rig, offset);
    for (size_t i = 0; i < out.size(); ++i)
      ASSERT_EQ(out[i], 1.5f + float(offset)) << "offset " << offset << ", value " << i;
  }
  RenderGraph graph;
  PassBuilder pass = graph.add_pass("twice");
  pass.shader("test_specialised_fill").specialise(0, 1);
  EXPECT_THROW(pass.specialise(0, 2), GraphError);
}

TEST(GpuGraph, SynchronizationValidationCatchesAMissingGraphBarrier) {
  TestRig rig;
  uint32_t before = rig.context.validation_message_count();
  run_copy_graph(rig, false);
  EXPECT_EQ(rig.context.validation_message_count(), before);
  std::fprintf(stderr, "(a READ_AFTER_WRITE hazard report is expected below)\n");
  run_copy_graph(rig, true);
  EXPECT_GT(rig.context.validation_message_count(), before);
}

}  // namespace
}  // namespace nimbus
