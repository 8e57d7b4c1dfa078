// Every hazard the planner must see, GPU-free: for each pair (earlier access, later access) of
// the access table that a resource kind allows, images and buffers both, the barrier planned
// before the later access is checked against a rule written out here, independently of the
// planner's state machine:
//   - a barrier is needed when either access writes (RAW, WAR, WAW) or an image's layout changes;
//     read after read in the same layout needs none;
//   - it waits for the earlier access's stage, and makes its writes available (a read earns no
//     access mask: there is nothing to make available);
//   - it makes them visible to the later access's stage and access mask;
//   - images go from the earlier layout to the later one.
// A planner that drops, say, an image's read-after-write barrier fails here without a GPU.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "graph/plan.h"

namespace nimbus {
namespace {

constexpr Access k_all[] = {
    Access::StorageRead, Access::StorageWrite, Access::StorageReadWrite, Access::SampledRead,
    Access::UniformRead, Access::TransferSrc,  Access::TransferDst,      Access::HostRead,
    Access::HostWrite,   Access::Present,      Access::ColorAttachment,
};
static_assert(std::size(k_all) == static_cast<size_t>(Access::Count), "list every access");

bool allowed(Access a, bool image) {
  return image ? access_info(a).image_ok : access_info(a).buffer_ok;
}

// Declares `a` on `h` through the builder verb of that name (with a null `pass`, only says whether
// it could); false when no verb exists for this kind of handle (sampled and attachment accesses
// are images', uniform reads buffers'; the rest are states at a frame's edges).
template <typename Handle>
bool declare_as(PassBuilder* pass, Handle h, Access a) {
  constexpr bool image = std::is_same_v<Handle, ImageHandle>;
  switch (a) {
    case Access::StorageRead:
      if (pass) pass->storage_read(h);
      return true;
    case Access::StorageWrite:
      if (pass) pass->storage_write(h);
      return true;
    case Access::StorageReadWrite:
      if (pass) pass->storage_read_write(h);
      return true;
    case Access::TransferSrc:
      if (pass) pass->transfer_src(h);
      return true;
    case Access::TransferDst:
      if (pass) pass->transfer_dst(h);
      return true;
    case Access::SampledRead:
      if constexpr (image) {
        if (pass) pass->sampled_read(h);
      }
      return image;
    case Access::ColorAttachment:
      if constexpr (image) {
        if (pass) pass->color_attachment(h);
      }
      return image;
    case Access::UniformRead:
      if constexpr (!image) {
        if (pass) pass->uniform_read(h);
      }
      return !image;
    default:
      return false;
  }
}

bool declarable(Access a, bool image) {
  return image ? declare_as(nullptr, ImageHandle{}, a) : declare_as(nullptr, BufferHandle{}, a);
}

void declare(PassBuilder& pass, uint32_t resource, bool image, Access a) {
  const bool declared = image ? declare_as(&pass, ImageHandle{resource}, a)
                              : declare_as(&pass, BufferHandle{resource}, a);
  if (!declared) FAIL() << "cannot declare " << access_info(a).name;
}

// The rule of the file's header comment; nullopt where no barrier is right.
std::optional<Barrier> expected_barrier(uint32_t resource, bool image, Access earlier,
                                        Access later) {
  const AccessInfo &e = access_info(earlier), &l = access_info(later);
  const bool layout_change = image && e.layout != l.layout;
  if (!e.writes && !l.writes && !layout_change) return std::nullopt;
  Barrier b;
  b.resource = resource;
  b.is_image = image;
  b.src_stage = e.stage;
  b.src_access = e.writes ? e.access : VK_ACCESS_2_NONE;
  b.dst_stage = l.stage;
  b.dst_access = l.access;
  if (image) {
    b.old_layout = e.layout;
    b.new_layout = l.layout;
  }
  return b;
}

std::string pair_name(bool image, Access earlier, Access later) {
  return std::string(image ? "image " : "buffer ") + std::string(access_info(earlier).name) +
         " -> " + std::string(access_info(later).name);
}

std::optional<Barrier> barrier_on(const std::vector<Barrier>& barriers, uint32_t resource) {
  std::optional<Barrier> found;
  for (const Barrier& b : barriers)
    if (b.resource == resource) {
      EXPECT_FALSE(found) << "two barriers on one resource before one step";
      found = b;
    }
  return found;
}

std::string show(const std::optional<Barrier>& b) {
  if (!b) return "no barrier";
  std::string s = stage_names(b->src_stage) + "/" + access_names(b->src_access) + " -> " +
                  stage_names(b->dst_stage) + "/" + access_names(b->dst_access);
  if (b->is_image)
    s += ", " + std::string(layout_name(b->old_layout)) + " -> " +
         std::string(layout_name(b->new_layout));
  return s;
}

#define EXPECT_BARRIER(actual, expected, what)                                       \
  EXPECT_EQ(actual, expected) << (what) << ": planned " << show(actual) << ", want " \
                              << show(expected)

uint32_t add_resource(RenderGraph& g, bool image, std::optional<Access> state) {
  if (image)
    return g
        .import_image("r", {.width = 16, .height = 8, .format = VK_FORMAT_R8G8B8A8_UNORM}, state)
        .index;
  return g.import_buffer("r", {256}, state).index;
}

// An imported resource left in `earlier` by whoever ran before the graph; the first pass's
// `later` access must be synchronised against it. Covers every pair, host and present included.
TEST(PropertyPlan, EveryPairFromAnImportedStateToAPass) {
  int checked = 0;
  for (bool image : {true, false})
    for (Access earlier : k_all)
      for (Access later : k_all) {
        if (!allowed(earlier, image) || !declarable(later, image)) continue;
        RenderGraph g;
        const uint32_t r = add_resource(g, image, earlier);
        PassBuilder pass = g.add_pass("later");
        declare(pass, r, image, later);
        pass.side_effect();
        Plan plan = compile(g);
        EXPECT_BARRIER(barrier_on(plan.frame(0).steps.at(0).barriers, r),
                       expected_barrier(r, image, earlier, later),
                       pair_name(image, earlier, later));
        ++checked;
      }
  EXPECT_EQ(checked, 8 * 7 + 8 * 6);  // images: 8 allowed x 7 declarable; buffers: 8 x 6
}

// Two passes in one frame: the first's access, then the second's. A reading first pass sees an
// imported resource whose contents it reads (left by the same kind of read, so the first pass
// itself needs no barrier); a writing one starts from undefined contents.
TEST(PropertyPlan, EveryPairBetweenTwoPasses) {
  int checked = 0;
  for (bool image : {true, false})
    for (Access earlier : k_all)
      for (Access later : k_all) {
        if (!declarable(earlier, image) || !declarable(later, image)) continue;
        RenderGraph g;
        const uint32_t r = add_resource(
            g, image, access_info(earlier).reads ? std::optional<Access>(earlier) : std::nullopt);
        PassBuilder first = g.add_pass("earlier");
        declare(first, r, image, earlier);
        first.side_effect();
        PassBuilder second = g.add_pass("later");
        declare(second, r, image, later);
        second.side_effect();
        Plan plan = compile(g);
        // Later frames begin after the last frame's `later`: only a writing `earlier` is then
        // still the access the second pass must wait for.
        const uint64_t frames = access_info(earlier).writes ? 2 : 1;
        for (uint64_t frame = 0; frame < frames; ++frame) {
          const FramePlan& f = plan.frame(frame);
          ASSERT_EQ(f.steps.size(), 2u);
          EXPECT_BARRIER(barrier_on(f.steps[1].barriers, r),
                         expected_barrier(r, image, earlier, later),
                         pair_name(image, earlier, later) + ", frame " + std::to_string(frame));
        }
        ++checked;
      }
  EXPECT_EQ(checked, 7 * 7 + 6 * 6);
}

// The same between two passes on a transient (the graph's own memory), where the first access
// must write: a transient has no contents before it.
TEST(PropertyPlan, EveryWriteThenAccessOnATransient) {
  int checked = 0;
  for (bool image : {true, false})
    for (Access earlier : k_all)
      for (Access later : k_all) {
        if (!declarable(earlier, image) || !declarable(later, image)) continue;
        if (!access_info(earlier).writes || access_info(earlier).reads) continue;
        RenderGraph g;
        const uint32_t r =
            image ? g.create_image("t",
                                   {.width = 16, .height = 8, .format = VK_FORMAT_R8G8B8A8_UNORM})
                        .index
                  : g.create_buffer("t", {256}).index;
        PassBuilder first = g.add_pass("earlier");
        declare(first, r, image, earlier);
        first.side_effect();
        PassBuilder second = g.add_pass("later");
        declare(second, r, image, later);
        second.side_effect();
        Plan plan = compile(g);
        EXPECT_BARRIER(barrier_on(plan.frame(0).steps.at(1).barriers, r),
                       expected_barrier(r, image, earlier, later),
                       "transient " + pair_name(image, earlier, later));
        ++checked;
      }
  EXPECT_EQ(checked, 2 * 7 + 2 * 6);  // storage-write and transfer-dst first
}

// Frame ends: whatever a pass did last, the output's final access (host read of a readback
// buffer, presentation of an image, a sampled read by another graph) is synchronised with it.
TEST(PropertyPlan, EveryPassAccessToTheFramesFinalAccess) {
  int checked = 0;
  for (bool image : {true, false})
    for (Access earlier : k_all)
      for (Access final_access : k_all) {
        if (!declarable(earlier, image) || !allowed(final_access, image)) continue;
        RenderGraph g;
        const uint32_t r = add_resource(
            g, image, access_info(earlier).reads ? std::optional<Access>(earlier) : std::nullopt);
        PassBuilder pass = g.add_pass("earlier");
        declare(pass, r, image, earlier);
        if (image)
          g.mark_output(ImageHandle{r}, final_access);
        else
          g.mark_output(BufferHandle{r}, final_access);
        pass.side_effect();
        Plan plan = compile(g);
        EXPECT_BARRIER(barrier_on(plan.frame(0).final_barriers, r),
                       expected_barrier(r, image, earlier, final_access),
                       "end of frame " + pair_name(image, earlier, final_access));
        ++checked;
      }
  EXPECT_EQ(checked, 7 * 8 + 6 * 8);
}

// The table's rows themselves, spelled out: a changed stage, mask or layout is deliberate.
TEST(PropertyPlan, AccessTableRowsAreTheVulkanValuesTheyName) {
  struct Row {
    Access access;
    VkPipelineStageFlags2 stage;
    VkAccessFlags2 mask;
    VkImageLayout layout;
    bool reads, writes;
  };
  constexpr VkPipelineStageFlags2 compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  const Row rows[] = {
      {Access::StorageRead, compute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL,
       true, false},
      {Access::StorageWrite, compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,
       false, true},
      {Access::StorageReadWrite, compute,
       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
       VK_IMAGE_LAYOUT_GENERAL, true, true},
      {Access::SampledRead, compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true, false},
      {Access::UniformRead, compute, VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, true,
       false},
      {Access::TransferSrc, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, true, false},
      {Access::TransferDst, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, false, true},
      {Access::HostRead, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
       VK_IMAGE_LAYOUT_UNDEFINED, true, false},
      {Access::HostWrite, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
       VK_IMAGE_LAYOUT_UNDEFINED, false, true},
      {Access::Present, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
       VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, true, false},
      {Access::ColorAttachment, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true},
  };
  static_assert(std::size(rows) == static_cast<size_t>(Access::Count));
  for (const Row& row : rows) {
    const AccessInfo& info = access_info(row.access);
    EXPECT_EQ(info.stage, row.stage) << info.name;
    EXPECT_EQ(info.access, row.mask) << info.name;
    EXPECT_EQ(info.layout, row.layout) << info.name;
    EXPECT_EQ(info.reads, row.reads) << info.name;
    EXPECT_EQ(info.writes, row.writes) << info.name;
  }
}

// The names barrier dumps and test failures print: named bits joined by "|", bits without a
// name as one hex number after them.
TEST(PropertyPlan, FlagNamesJoinNamedBitsAndShowTheRestInHex) {
  EXPECT_EQ(stage_names(0), "NONE");
  EXPECT_EQ(stage_names(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_HOST_BIT),
            "COMPUTE|HOST");
  EXPECT_EQ(
      access_names(VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT),
      "STORAGE_READ|STORAGE_WRITE");
  // VK_ACCESS_2_INDEX_READ_BIT (0x2) and VK_ACCESS_2_SHADER_READ_BIT (0x20) have no name here.
  EXPECT_EQ(access_names(VK_ACCESS_2_INDEX_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT), "0x22");
  EXPECT_EQ(access_names(VK_ACCESS_2_UNIFORM_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT),
            "UNIFORM_READ|0x20");
}

}  // namespace
}  // namespace nimbus
