// Plans of small graphs, asserted exactly: which barriers, with which stages, accesses and
// layouts, which passes are culled, which transients share memory. No GPU needed.
#include <gtest/gtest.h>

#include "graph/plan.h"

namespace nimbus {
namespace {

constexpr VkPipelineStageFlags2 COMPUTE = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 TRANSFER = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkAccessFlags2 STORAGE_READ = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr VkAccessFlags2 STORAGE_WRITE = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkAccessFlags2 SAMPLED_READ = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
constexpr VkImageLayout UNDEFINED = VK_IMAGE_LAYOUT_UNDEFINED;
constexpr VkImageLayout GENERAL = VK_IMAGE_LAYOUT_GENERAL;
constexpr VkImageLayout READ_ONLY = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

ImageDesc small(VkFormat format = VK_FORMAT_R16G16B16A16_SFLOAT) {
  return {.width = 64, .height = 32, .format = format};
}

Barrier image_barrier(uint32_t r, VkPipelineStageFlags2 ss, VkAccessFlags2 sa,
                      VkPipelineStageFlags2 ds, VkAccessFlags2 da, VkImageLayout from,
                      VkImageLayout to, HistorySlot slot = HistorySlot::Current) {
  Barrier b;
  b.resource = r;
  b.slot = slot;
  b.src_stage = ss;
  b.src_access = sa;
  b.dst_stage = ds;
  b.dst_access = da;
  b.old_layout = from;
  b.new_layout = to;
  return b;
}

const Step& step_of(const Plan& plan, uint64_t frame, const RenderGraph& g,
                    const std::string& pass) {
  for (const Step& s : plan.frame(frame).steps)
    if (s.kind == StepKind::Pass && g.passes()[s.index].name == pass) return s;
  throw std::runtime_error("no step for pass " + pass);
}

std::vector<Barrier> barriers_on(const Step& step, uint32_t resource) {
  std::vector<Barrier> out;
  for (const Barrier& b : step.barriers)
    if (b.resource == resource) out.push_back(b);
  return out;
}

TEST(GraphPlan, WriteThenReadInsertsOneBarrierWithStagesAndLayouts) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  ImageHandle out = g.create_image("out", small());
  g.add_pass("write").storage_write(a);
  g.add_pass("read").sampled_read(a).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);

  ASSERT_EQ(plan.order.size(), 2u);
  // First use: a layout transition from nothing, no stage to wait for.
  EXPECT_EQ(step_of(plan, 0, g, "write").barriers,
            (std::vector<Barrier>{
                image_barrier(a.index, 0, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL)}));
  // Read after write: exactly one barrier on a, storage write -> sampled read.
  EXPECT_EQ(barriers_on(step_of(plan, 0, g, "read"), a.index),
            (std::vector<Barrier>{image_barrier(a.index, COMPUTE, STORAGE_WRITE, COMPUTE,
                                                SAMPLED_READ, GENERAL, READ_ONLY)}));
  // Later frames: the first write waits for last frame's read of the same memory (WAR).
  EXPECT_EQ(step_of(plan, 1, g, "write").barriers,
            (std::vector<Barrier>{
                image_barrier(a.index, COMPUTE, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL)}));
}

TEST(GraphPlan, ReadAfterReadInsertsNoBarrier) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  ImageHandle o1 = g.create_image("o1", small());
  ImageHandle o2 = g.create_image("o2", small());
  g.add_pass("write").storage_write(a);
  g.add_pass("read 1").sampled_read(a).storage_write(o1);
  g.add_pass("read 2").sampled_read(a).storage_write(o2);
  g.mark_output(o1);
  g.mark_output(o2);
  Plan plan = compile(g);
  EXPECT_EQ(barriers_on(step_of(plan, 0, g, "read 1"), a.index).size(), 1u);
  EXPECT_TRUE(barriers_on(step_of(plan, 0, g, "read 2"), a.index).empty());
}

TEST(GraphPlan, WriteAfterWriteWaitsForTheFirstWrite) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  g.add_pass("first").storage_write(a);
  g.add_pass("second").storage_write(a);
  g.mark_output(a);
  Plan plan = compile(g);
  ASSERT_EQ(plan.order.size(), 2u);
  EXPECT_EQ(step_of(plan, 0, g, "second").barriers,
            (std::vector<Barrier>{image_barrier(a.index, COMPUTE, STORAGE_WRITE, COMPUTE,
                                                STORAGE_WRITE, GENERAL, GENERAL)}));
}

TEST(GraphPlan, BarriersBetweenTheSameTwoPassesAreOneStep) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  ImageHandle b = g.create_image("b", small());
  ImageHandle out = g.create_image("out", small());
  g.add_pass("produce").storage_write(a).storage_write(b);
  g.add_pass("consume").sampled_read(a).sampled_read(b).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);
  const Step& consume = step_of(plan, 0, g, "consume");
  EXPECT_EQ(consume.barriers.size(), 3u);  // a, b and out's first transition, one batch
}

TEST(GraphPlan, HistoryImageAcrossTwoFrames) {
  RenderGraph g;
  ImageHandle h = g.create_history_image("h", small());
  g.add_pass("accumulate").history_read(h).storage_write(h);
  g.mark_output(h);
  Plan plan = compile(g);

  ASSERT_EQ(plan.frames.size(), 2u);  // frame 0, then every frame alike
  const FramePlan& first = plan.frame(0);
  ASSERT_EQ(first.steps.size(), 2u);
  // Frame 0 clears the previous image so nobody reads garbage.
  EXPECT_EQ(first.steps[0].kind, StepKind::ClearHistory);
  EXPECT_EQ(first.steps[0].barriers,
            (std::vector<Barrier>{
                image_barrier(h.index, 0, 0, TRANSFER, VK_ACCESS_2_TRANSFER_WRITE_BIT, UNDEFINED,
                              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, HistorySlot::Previous)}));
  EXPECT_EQ(
      first.steps[1].barriers,
      (std::vector<Barrier>{
          image_barrier(h.index, TRANSFER, VK_ACCESS_2_TRANSFER_WRITE_BIT, COMPUTE, SAMPLED_READ,
                        VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, READ_ONLY, HistorySlot::Previous),
          image_barrier(h.index, 0, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL)}));
  // Frame 1: last frame's written image is now read; last frame's read image is now written.
  const FramePlan& steady = plan.frame(1);
  ASSERT_EQ(steady.steps.size(), 1u);
  EXPECT_EQ(steady.steps[0].barriers,
            (std::vector<Barrier>{
                image_barrier(h.index, COMPUTE, STORAGE_WRITE, COMPUTE, SAMPLED_READ, GENERAL,
                              READ_ONLY, HistorySlot::Previous),
                image_barrier(h.index, COMPUTE, 0, COMPUTE, STORAGE_WRITE, READ_ONLY, GENERAL)}));
  EXPECT_EQ(&plan.frame(7), &plan.frame(1));
  // History images never alias.
  EXPECT_EQ(plan.slot_of[h.index], -1);
}

TEST(GraphPlan, DisjointTransientsShareMemoryAndOverlappingOnesDoNot) {
  RenderGraph g;
  ImageHandle t1 = g.create_image("t1", small());
  ImageHandle t2 = g.create_image("t2", small());
  ImageHandle t3 = g.create_image("t3", small());
  ImageHandle out = g.create_image("out", small());
  g.add_pass("p1").storage_write(t1);
  g.add_pass("p2").sampled_read(t1).storage_write(t2);
  g.add_pass("p3").sampled_read(t2).storage_write(t3);
  g.add_pass("p4").sampled_read(t3).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);

  EXPECT_EQ(plan.lifetimes[t1.index].first, 0);
  EXPECT_EQ(plan.lifetimes[t1.index].last, 1);
  EXPECT_EQ(plan.lifetimes[t3.index].first, 2);
  EXPECT_EQ(plan.slot_of[t1.index], plan.slot_of[t3.index]);  // [0,1] and [2,3]
  EXPECT_NE(plan.slot_of[t1.index], plan.slot_of[t2.index]);  // [0,1] and [1,2] overlap
  EXPECT_NE(plan.slot_of[t2.index], plan.slot_of[t3.index]);
  const VkDeviceSize one = estimate_bytes(small());
  EXPECT_EQ(plan.transient_bytes_unaliased, 4 * one);
  EXPECT_EQ(plan.transient_bytes, 2 * one);

  // Taking over t1's memory waits for t1's last reader and discards the old contents.
  Barrier expected =
      image_barrier(t3.index, COMPUTE, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL);
  expected.aliased_from = static_cast<int>(t1.index);
  EXPECT_EQ(barriers_on(step_of(plan, 0, g, "p3"), t3.index), std::vector<Barrier>{expected});

  Plan separate = compile(g, {.aliasing = false});
  EXPECT_EQ(separate.slots.size(), 4u);
  EXPECT_EQ(separate.transient_bytes, 4 * one);
}

TEST(GraphPlan, AliasingPrefersTheLargestImagesAndRespectsMemoryTypes) {
  RenderGraph g;
  ImageHandle big = g.create_image("big", small(VK_FORMAT_R32G32B32A32_SFLOAT));
  ImageHandle mid = g.create_image("mid", small());
  ImageHandle out = g.create_image("out", small(VK_FORMAT_R8G8B8A8_UNORM));
  g.add_pass("p1").storage_write(big);
  g.add_pass("p2").sampled_read(big).storage_write(mid);
  g.add_pass("p3").sampled_read(mid).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);
  EXPECT_EQ(plan.slot_of[out.index], plan.slot_of[big.index]);
  EXPECT_EQ(plan.slots[plan.slot_of[big.index]].size,
            estimate_bytes(small(VK_FORMAT_R32G32B32A32_SFLOAT)));

  // Memory types that do not intersect never share.
  Plan typed = compile(g, {.aliasing = true, .memory_need = [&](uint32_t r) {
                             return MemoryNeed{1024, 256, r == out.index ? 0x2u : 0x1u};
                           }});
  EXPECT_NE(typed.slot_of[out.index], typed.slot_of[big.index]);
}

TEST(GraphPlan, UnusedPassIsCulledAndSideEffectPassIsKept) {
  RenderGraph g;
  ImageHandle used = g.create_image("used", small());
  ImageHandle unused = g.create_image("unused", small());
  ImageHandle debug = g.create_image("debug", small());
  g.add_pass("main").storage_write(used);
  g.add_pass("dead").storage_write(unused);
  g.add_pass("debug dump").storage_write(debug).side_effect();
  g.mark_output(used);
  Plan plan = compile(g);
  EXPECT_EQ(plan.order, (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(plan.culled, (std::vector<uint32_t>{1}));
  EXPECT_EQ(plan.lifetimes[unused.index].first, -1);
  EXPECT_EQ(plan.slot_of[unused.index], -1);
  EXPECT_NE(describe(g, plan).find("culled: 'dead'"), std::string::npos);
}

TEST(GraphPlan, CullingFollowsReadsBackToTheirWriters) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  ImageHandle b = g.create_image("b", small());
  ImageHandle c = g.create_image("c", small());
  g.add_pass("make a").storage_write(a);
  g.add_pass("make b").sampled_read(a).storage_write(b);
  g.add_pass("make c").sampled_read(a).storage_write(c);
  g.mark_output(b);
  Plan plan = compile(g);
  EXPECT_EQ(plan.order, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(plan.culled, (std::vector<uint32_t>{2}));
}

std::string compile_error(const RenderGraph& g) {
  try {
    compile(g);
  } catch (const GraphError& e) {
    return e.what();
  }
  return "compile accepted the graph";
}

TEST(GraphPlan, ReadingAnUnwrittenResourceNamesPassAndResource) {
  RenderGraph g;
  ImageHandle ghost = g.create_image("ghost", small());
  ImageHandle out = g.create_image("out", small());
  g.add_pass("reader").sampled_read(ghost).storage_write(out);
  g.mark_output(out);
  EXPECT_EQ(compile_error(g), "pass 'reader' reads 'ghost', but no pass writes it");
}

TEST(GraphPlan, ReadingBeforeTheWriterNamesBothPasses) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  ImageHandle out = g.create_image("out", small());
  g.add_pass("early").sampled_read(a).storage_write(out);
  g.add_pass("late").storage_write(a);
  g.mark_output(out);
  try {
    compile(g);
    FAIL();
  } catch (const GraphError& e) {
    EXPECT_STREQ(e.what(),
                 "pass 'early' reads 'a' before pass 'late' writes it; declare 'late' first");
  }
}

TEST(GraphPlan, DeclarationErrorsAreCaughtEarly) {
  RenderGraph g;
  ImageHandle a = g.create_image("a", small());
  BufferHandle buf = g.create_buffer("buf", {256});
  EXPECT_THROW(g.create_image("a", small()), GraphError);
  EXPECT_THROW(
      g.create_image("empty", {.width = 0, .height = 4, .format = VK_FORMAT_R8G8B8A8_UNORM}),
      GraphError);
  EXPECT_THROW(g.add_pass("twice").storage_write(a).sampled_read(a), GraphError);
  EXPECT_THROW(g.add_pass("not history").history_read(a), GraphError);
  EXPECT_THROW(g.add_pass("no sampling buffers").uniform_read(buf).storage_write(a).transfer_src(a),
               GraphError);
  RenderGraph h;
  ImageHandle hist = h.create_history_image("hist", small());
  ImageHandle out = h.create_image("out", small());
  h.add_pass("reads history nobody writes").history_read(hist).storage_write(out);
  h.mark_output(out);
  EXPECT_THROW(compile(h), GraphError);
}

TEST(GraphPlan, ImportedResourcesStartInTheirDeclaredState) {
  RenderGraph g;
  ImageHandle noise = g.import_image("noise", small(), Access::SampledRead);
  ImageHandle out = g.create_image("out", small());
  g.add_pass("sample").sampled_read(noise).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);
  EXPECT_TRUE(barriers_on(step_of(plan, 0, g, "sample"), noise.index).empty());

  RenderGraph bad;
  ImageHandle raw = bad.import_image("raw", small());
  ImageHandle o = bad.create_image("o", small());
  bad.add_pass("sample").sampled_read(raw).storage_write(o);
  bad.mark_output(o);
  EXPECT_THROW(compile(bad), GraphError);
}

std::vector<std::string> pass_names(const RenderGraph& g, const FramePlan& frame) {
  std::vector<std::string> out;
  for (const Step& s : frame.steps)
    if (s.kind == StepKind::Pass) out.push_back(g.passes()[s.index].name);
  return out;
}

TEST(GraphPlan, PersistentProducerRunsOnTheFirstFrameWhenOutOfDate) {
  RenderGraph g;
  ImageHandle noise = g.create_persistent_image("noise", small(), "seed 1");
  ImageHandle out = g.create_image("out", small());
  g.add_pass("bake").storage_write(noise);
  g.add_pass("use").sampled_read(noise).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);  // nothing up to date: a first render, or the key changed

  EXPECT_EQ(plan.produced, std::vector<uint32_t>{noise.index});
  EXPECT_EQ(pass_names(g, plan.frame(0)), (std::vector<std::string>{"bake", "use"}));
  // The old contents are of another key: the producer starts from nothing.
  EXPECT_EQ(step_of(plan, 0, g, "bake").barriers,
            (std::vector<Barrier>{
                image_barrier(noise.index, 0, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL)}));
  EXPECT_EQ(barriers_on(step_of(plan, 0, g, "use"), noise.index),
            (std::vector<Barrier>{image_barrier(noise.index, COMPUTE, STORAGE_WRITE, COMPUTE,
                                                SAMPLED_READ, GENERAL, READ_ONLY)}));
  // Already resting in its sampled state: no barrier at the end of the frame.
  EXPECT_TRUE(plan.frame(0).final_barriers.empty());
  // Steady frames: the producer is skipped and the image is already visible to the sampler.
  EXPECT_EQ(pass_names(g, plan.frame(1)), std::vector<std::string>{"use"});
  EXPECT_TRUE(barriers_on(plan.frame(1).steps[0], noise.index).empty());
  EXPECT_EQ(&plan.frame(9), &plan.frame(1));
  // Persistent images never alias and are no transient memory.
  EXPECT_EQ(plan.slot_of[noise.index], -1);
  EXPECT_EQ(plan.transient_bytes_unaliased, estimate_bytes(small()));
}

TEST(GraphPlan, PersistentProducerIsSkippedWhenTheStoreHoldsItsKey) {
  RenderGraph g;
  ImageHandle noise = g.create_persistent_image("noise", small(), "seed 1");
  ImageHandle out = g.create_image("out", small());
  g.add_pass("bake").storage_write(noise);
  g.add_pass("use").sampled_read(noise).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g, {.up_to_date = {noise.index}});

  EXPECT_TRUE(plan.produced.empty());
  EXPECT_EQ(plan.order, (std::vector<uint32_t>{0, 1}));  // live, just not run
  for (uint64_t f : {0, 1, 5}) {
    EXPECT_EQ(pass_names(g, plan.frame(f)), std::vector<std::string>{"use"}) << f;
    // It starts in its resting state, as the graph that made it left it.
    EXPECT_TRUE(barriers_on(plan.frame(f).steps[0], noise.index).empty()) << f;
    EXPECT_TRUE(plan.frame(f).final_barriers.empty()) << f;
  }
  EXPECT_EQ(plan.slot_of[noise.index], -1);
}

TEST(GraphPlan, OnlyTheOutOfDatePersistentImageIsRemade) {
  // The demo after a weather edit: the weather map's key changed, the noise's did not.
  RenderGraph g;
  ImageHandle noise = g.create_persistent_image("noise", small(), "seed 1");
  ImageHandle weather = g.create_persistent_image("weather", small(), "coverage 0.4");
  ImageHandle out = g.create_image("out", small());
  g.add_pass("bake noise").storage_write(noise);
  g.add_pass("noise mip 1").storage_read_write(noise);
  g.add_pass("make weather").storage_write(weather);
  g.add_pass("use").sampled_read(noise).sampled_read(weather).storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g, {.up_to_date = {noise.index}});

  EXPECT_EQ(plan.produced, std::vector<uint32_t>{weather.index});
  EXPECT_EQ(pass_names(g, plan.frame(0)), (std::vector<std::string>{"make weather", "use"}));
  EXPECT_EQ(step_of(plan, 0, g, "make weather").barriers,
            (std::vector<Barrier>{
                image_barrier(weather.index, 0, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL)}));
  EXPECT_EQ(step_of(plan, 0, g, "use").barriers,
            (std::vector<Barrier>{
                image_barrier(weather.index, COMPUTE, STORAGE_WRITE, COMPUTE, SAMPLED_READ, GENERAL,
                              READ_ONLY),
                image_barrier(out.index, 0, 0, COMPUTE, STORAGE_WRITE, UNDEFINED, GENERAL)}));
  EXPECT_EQ(pass_names(g, plan.frame(1)), std::vector<std::string>{"use"});

  // With nothing up to date, both producers run, in declaration order.
  EXPECT_EQ(pass_names(g, compile(g).frame(0)),
            (std::vector<std::string>{"bake noise", "noise mip 1", "make weather", "use"}));
}

TEST(GraphPlan, PersistentImageEndsEveryFrameInItsRestingState) {
  // Made but not read this frame (saving noise reads it, rendering does): the graph still leaves
  // it where the next graph expects it.
  RenderGraph g;
  ImageHandle lut = g.create_persistent_image("lut", small(), "sun 30", Access::SampledRead);
  ImageHandle out = g.create_image("out", small());
  g.add_pass("make lut").storage_write(lut);
  g.add_pass("other").storage_write(out);
  g.mark_output(out);
  Plan plan = compile(g);
  EXPECT_TRUE(plan.is_live(0));  // a persistent image is an output: its producer is never culled
  EXPECT_EQ(plan.frame(0).final_barriers,
            (std::vector<Barrier>{image_barrier(lut.index, COMPUTE, STORAGE_WRITE, COMPUTE,
                                                SAMPLED_READ, GENERAL, READ_ONLY)}));
  EXPECT_TRUE(plan.frame(1).final_barriers.empty());
}

TEST(GraphPlan, PersistentDeclarationErrorsNameThePass) {
  {
    RenderGraph g;
    EXPECT_THROW(g.create_persistent_image("no key", small(), ""), GraphError);
  }
  {
    // A producer is skipped while its image is up to date, so it may make nothing else.
    RenderGraph g;
    ImageHandle p = g.create_persistent_image("p", small(), "k");
    ImageHandle t = g.create_image("t", small());
    g.add_pass("bake").storage_write(p).storage_write(t);
    g.mark_output(t);
    EXPECT_EQ(compile_error(g),
              "pass 'bake' makes a persistent image and writes 't', which is not persistent");
  }
  {
    RenderGraph g;
    ImageHandle p = g.create_persistent_image("p", small(), "k");
    ImageHandle out = g.create_image("out", small());
    g.add_pass("use").sampled_read(p).storage_write(out);
    g.mark_output(out);
    EXPECT_EQ(compile_error(g),
              "pass 'use' reads 'p', but no pass writes it (a persistent image needs a producing "
              "pass)");
  }
  {
    RenderGraph g;
    ImageHandle p = g.create_persistent_image("p", small(), "k");
    ImageHandle out = g.create_image("out", small());
    g.add_pass("use").sampled_read(p).storage_write(out);
    g.add_pass("bake").storage_write(p);
    g.mark_output(out);
    EXPECT_EQ(compile_error(g),
              "pass 'use' reads 'p' before pass 'bake' writes it; declare "
              "'bake' first");
  }
}

TEST(GraphPlan, HistoryImagesSwapRolesEveryFrame) {
  EXPECT_EQ(history_image_index(0, HistorySlot::Current), 0u);
  EXPECT_EQ(history_image_index(0, HistorySlot::Previous), 1u);
  EXPECT_EQ(history_image_index(1, HistorySlot::Current), 1u);
  EXPECT_EQ(history_image_index(1, HistorySlot::Previous), 0u);
  for (uint64_t f : {2ull, 7ull, 1ull << 40})
    EXPECT_EQ(history_image_index(f, HistorySlot::Previous),
              history_image_index(f + 1, HistorySlot::Current));
}

TEST(GraphPlan, ReadbackBufferEndsTheFrameReadableByTheHost) {
  RenderGraph g;
  ImageHandle img = g.create_image("img", small());
  BufferHandle buf = g.import_buffer("readback", {estimate_bytes(small())});
  g.add_pass("draw").storage_write(img);
  g.add_pass("copy").transfer_src(img).transfer_dst(buf);
  g.mark_output(buf, Access::HostRead);
  Plan plan = compile(g);
  ASSERT_EQ(plan.frame(0).final_barriers.size(), 1u);
  const Barrier& b = plan.frame(0).final_barriers[0];
  EXPECT_FALSE(b.is_image);
  EXPECT_EQ(b.src_stage, TRANSFER);
  EXPECT_EQ(b.src_access, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  EXPECT_EQ(b.dst_stage, VK_PIPELINE_STAGE_2_HOST_BIT);
  EXPECT_EQ(b.dst_access, VK_ACCESS_2_HOST_READ_BIT);
  // Next frame's copy waits for the host read and the previous copy.
  std::vector<Barrier> copy = barriers_on(step_of(plan, 1, g, "copy"), buf.index);
  ASSERT_EQ(copy.size(), 1u);
  EXPECT_EQ(copy[0].src_stage, TRANSFER | VK_PIPELINE_STAGE_2_HOST_BIT);
}

TEST(GraphPlan, DescribeListsPassesBarriersAndMemory) {
  RenderGraph g;
  ImageHandle t1 = g.create_image("t1", small());
  ImageHandle t2 = g.create_image("t2", small());
  ImageHandle t3 = g.create_image("t3", small());
  g.add_pass("p1").storage_write(t1);
  g.add_pass("p2").sampled_read(t1).storage_write(t2);
  g.add_pass("p3").sampled_read(t2).storage_write(t3);
  g.mark_output(t3);
  std::string text = describe(g, compile(g));
  EXPECT_NE(text.find("pass 'p2'\n    barrier 't1': COMPUTE/STORAGE_WRITE -> COMPUTE/SAMPLED_READ, "
                      "GENERAL -> SHADER_READ_ONLY"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("takes memory of 't1'"), std::string::npos) << text;
  EXPECT_NE(text.find("peak transient memory: 0.03 MiB with aliasing, 0.05 MiB without"),
            std::string::npos)
      << text;
}

// ---- one resource list: bindings and descriptors come from the declarations ------------------

TEST(GraphPlan, ShaderVisibleDeclarationsTakeBindingsInDeclarationOrder) {
  RenderGraph g;
  BufferHandle params = g.create_buffer("params", {256});
  BufferHandle counters = g.create_buffer("counters", {16});
  ImageHandle a = g.create_image("a", small());
  ImageHandle out = g.create_image("out", small());
  g.add_pass("write a").storage_write(a);
  g.add_pass("clear").transfer_dst(counters);
  g.add_pass("use")
      .shader("use")
      .push_bytes(12)
      .uniform_read(params)
      .transfer_src(a)  // not shader-visible: takes no binding
      .storage_read_write(counters)
      .storage_write(out);
  g.add_pass("upload").transfer_dst(params);
  const PassDecl& use = g.passes()[2];
  EXPECT_EQ(use.shader, "use");
  EXPECT_EQ(use.push_bytes, 12u);
  ASSERT_EQ(use.accesses.size(), 4u);
  EXPECT_EQ(use.binding_count, 3u);
  EXPECT_EQ(use.accesses[0].binding, 0u);
  EXPECT_EQ(use.accesses[1].descriptor, std::nullopt);
  EXPECT_EQ(use.accesses[2].binding, 1u);
  EXPECT_EQ(use.accesses[3].binding, 2u);
  EXPECT_EQ(use.descriptor_layout(), (std::vector<DescriptorType>{DescriptorType::UniformBuffer,
                                                                  DescriptorType::StorageBuffer,
                                                                  DescriptorType::StorageImage}));
  EXPECT_EQ(g.passes()[1].binding_count, 0u);  // transfer-only passes have no descriptors
  EXPECT_THROW(g.add_pass("two shaders").shader("a").shader("b"), GraphError);
}

TEST(GraphPlan, SamplerAndMipLevelRideOnTheDeclaration) {
  RenderGraph g;
  ImageDesc desc = small();
  desc.mip_levels = 3;
  ImageHandle a = g.create_image("a", desc);
  ImageHandle h = g.create_history_image("h", small());
  g.add_pass("p")
      .sampled_read(a, SamplerKind::NearestClamp)
      .history_read(h, Access::SampledRead, SamplerKind::LinearRepeat)
      .storage_write(h);
  g.add_pass("q").storage_write(a, Mip{2});
  const auto& p = g.passes()[0].accesses;
  EXPECT_EQ(p[0].sampler, SamplerKind::NearestClamp);
  EXPECT_EQ(p[1].slot, HistorySlot::Previous);
  EXPECT_EQ(p[1].sampler, SamplerKind::LinearRepeat);
  EXPECT_EQ(p[2].mip, std::nullopt);
  EXPECT_EQ(g.passes()[1].accesses[0].mip, 2u);
  EXPECT_THROW(g.add_pass("too deep").storage_write(a, Mip{3}), GraphError);
}

// A mip-chain step declares one image twice, at two levels: two bindings, but the barriers are
// exactly those of one read-write of the whole image (the graph synchronises whole images).
TEST(GraphPlan, TwoMipLevelsOfOneImagePlanAsOneReadWrite) {
  auto chain = [](bool two_declarations) {
    RenderGraph g;
    ImageDesc desc = small(VK_FORMAT_R8G8B8A8_UNORM);
    desc.mip_levels = 3;
    ImageHandle noise = g.create_persistent_image("noise", desc, "bake 1");
    g.add_pass("bake").storage_write(noise, Mip{0});
    for (uint32_t level = 1; level < 3; ++level) {
      PassBuilder p = g.add_pass("mip " + std::to_string(level));
      if (two_declarations)
        p.storage_read(noise, Mip{level - 1}).storage_write(noise, Mip{level});
      else
        p.storage_read_write(noise);
    }
    return std::pair(std::move(g), noise);
  };
  auto [two, noise] = chain(true);
  auto [one, unused] = chain(false);
  EXPECT_EQ(two.passes()[1].binding_count, 2u);
  EXPECT_EQ(two.passes()[1].accesses[0].mip, 0u);
  EXPECT_EQ(two.passes()[1].accesses[1].mip, 1u);
  Plan plan = compile(two);
  EXPECT_EQ(plan.frames, compile(one).frames);
  EXPECT_EQ(step_of(plan, 0, two, "mip 2").barriers,
            (std::vector<Barrier>{image_barrier(noise.index, COMPUTE, STORAGE_READ | STORAGE_WRITE,
                                                COMPUTE, STORAGE_READ | STORAGE_WRITE, GENERAL,
                                                GENERAL)}));
  EXPECT_NE(describe(two, plan).find("pass 'mip 1'\n    barrier 'noise': COMPUTE/STORAGE_WRITE -> "
                                     "COMPUTE/STORAGE_READ|STORAGE_WRITE, GENERAL -> GENERAL"),
            std::string::npos);
}

TEST(GraphPlan, OnlyStorageDeclarationsOfDistinctMipLevelsMayRepeatAResource) {
  RenderGraph g;
  ImageDesc desc = small();
  desc.mip_levels = 2;
  ImageHandle a = g.create_image("a", desc);
  EXPECT_THROW(g.add_pass("same level").storage_read(a, Mip{0}).storage_write(a, Mip{0}),
               GraphError);
  EXPECT_THROW(g.add_pass("whole image").storage_read(a).storage_write(a, Mip{1}), GraphError);
  EXPECT_THROW(g.add_pass("sampled").sampled_read(a).storage_write(a, Mip{1}), GraphError);
  EXPECT_NO_THROW(g.add_pass("chain").storage_read(a, Mip{0}).storage_write(a, Mip{1}));
}

TEST(GraphPlan, AccessTableGivesEachAccessItsDescriptor) {
  using D = DescriptorType;
  struct Row {
    Access access;
    std::optional<D> image, buffer;
  };
  const Row rows[] = {
      {Access::StorageRead, D::StorageImage, D::StorageBuffer},
      {Access::StorageWrite, D::StorageImage, D::StorageBuffer},
      {Access::StorageReadWrite, D::StorageImage, D::StorageBuffer},
      {Access::SampledRead, D::SampledImage, std::nullopt},
      {Access::UniformRead, std::nullopt, D::UniformBuffer},
      {Access::TransferSrc, std::nullopt, std::nullopt},
      {Access::TransferDst, std::nullopt, std::nullopt},
      {Access::HostRead, std::nullopt, std::nullopt},
      {Access::HostWrite, std::nullopt, std::nullopt},
      {Access::Present, std::nullopt, std::nullopt},
      {Access::ColorAttachment, std::nullopt, std::nullopt},
  };
  ASSERT_EQ(std::size(rows), static_cast<size_t>(Access::Count));
  for (const Row& r : rows) {
    SCOPED_TRACE(std::string(access_info(r.access).name));
    EXPECT_EQ(access_info(r.access).kind, r.access);
    EXPECT_EQ(descriptor_for(r.access, true), r.image);
    EXPECT_EQ(descriptor_for(r.access, false), r.buffer);
  }
}

}  // namespace
}  // namespace nimbus
