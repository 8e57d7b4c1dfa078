// Render graph declarations (the "setup" half; see plan.h for the compiled result and
// gpu_graph.h for execution).
//
// A pass declares, by name, each resource it touches and *how* (an Access from access.h), plus an
// execute callback that records its commands. It never records a barrier: the graph derives
// all of them. Each declaration is written once: a compute pass also names its shader and its
// push-constant struct, and every declaration a shader sees takes the next binding of set 0 in
// declaration order (0, 1, 2, ...; transfers take none). The GPU graph derives the pipeline
// layout and the descriptor writes from that list, and graph/shader_check.h checks it against
// the shader's reflection. Passes run in declaration order; a pass may only read what an earlier
// pass wrote in the same frame, except
//   - imported resources declared as holding valid contents at frame start, and
//   - history reads, which see what the resource held at the end of the previous frame (on the
//     first frame the graph clears it to zero first, so nobody reads garbage).
// Passes whose results nothing uses are culled unless marked side_effect().
//
// Persistent images (baked noise, the weather map, later atmosphere LUTs) outlive the graph: they
// live in a PersistentStore (persistent_store.h) together with the key of what they hold, a text
// derived from every parameter their producing passes read. A pass that writes a persistent
// image is its producer: it runs on a graph's first frame when the store holds another key (or
// nothing) for that image, and never otherwise; the plan has the barriers of both cases.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "graph/access.h"
#include "vk/descriptor_type.h"
#include "vk/image_desc.h"
#include "vk/resources.h"
#include "vk/specialisation.h"

namespace nimbus {

class PassContext;

// The graph's errors: bad declarations, named by pass and resource.
class GraphError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ResourceKind : uint8_t {
  Transient,   // created by the graph, contents live within one frame, may share memory
  Imported,    // owned outside the graph (readback and staging buffers, swapchain images)
  History,     // two images that swap roles each frame: this frame's write is next frame's read
  Persistent,  // kept in a PersistentStore across frames and graphs, re-made when its key changes
};

// Which of a history resource's two images an access means. Other resources only use Current.
enum class HistorySlot : uint8_t { Current, Previous };

// Which of a history resource's two images (0 or 1) plays `slot` in frame `frame`: they swap
// roles every frame, "current" of frame f being image f % 2 and "previous" the other one.
constexpr uint32_t history_image_index(uint64_t frame, HistorySlot slot) {
  return static_cast<uint32_t>((frame + (slot == HistorySlot::Previous ? 1 : 0)) % 2);
}

struct ImageHandle {
  uint32_t index = UINT32_MAX;
  bool valid() const { return index != UINT32_MAX; }
  bool operator==(const ImageHandle&) const = default;
};
struct BufferHandle {
  uint32_t index = UINT32_MAX;
  bool valid() const { return index != UINT32_MAX; }
  bool operator==(const BufferHandle&) const = default;
};

struct ResourceDecl {
  std::string name;
  bool is_image = true;
  ImageDesc image;
  BufferDesc buffer;
  ResourceKind kind = ResourceKind::Transient;
  // Imported only: the access the contents were left in before the first frame; nullopt means
  // the contents are undefined and the first use must write.
  std::optional<Access> imported_state;
  // Imported only: the contents are thrown away at every frame's first use (a swapchain image,
  // a different one each frame), so that use starts from an undefined layout.
  bool discard_each_frame = false;
  // Persistent only: what the contents are made from (see the top of this file). The resource
  // is an output whose final_access is the state it rests in between frames and graphs.
  std::string key;
  bool output = false;                 // keeps its writers alive
  std::optional<Access> final_access;  // transition to this at the end of every frame
};

// One mip level of an image, for storage declarations that see a single level (mip-chain passes
// read level - 1 and write level of the same image: two declarations of one resource).
struct Mip {
  uint32_t level;
};

struct AccessDecl {
  uint32_t resource;
  HistorySlot slot;
  Access access;
  // What the shader sees, when it sees the resource at all (descriptor_for(access, is_image)).
  std::optional<DescriptorType> descriptor;
  uint32_t binding = 0;                            // set 0 binding, when `descriptor` is set
  SamplerKind sampler = SamplerKind::LinearClamp;  // sampled images
  std::optional<uint32_t> mip;  // storage images: this level only (default: level 0)
};

struct PassDecl {
  std::string name;
  std::vector<AccessDecl> accesses;
  std::function<void(PassContext&)> execute;
  bool side_effect = false;
  std::string shader;       // compute shader by name; empty for passes recording their own
  uint32_t push_bytes = 0;  // sizeof the push-constant struct, 0 for none
  const std::type_info* push_type = nullptr;  // that struct, when declared with push<T>()
  uint32_t binding_count = 0;         // descriptors declared: bindings 0 .. binding_count - 1
  SpecialisationConstants constants;  // the shader's specialisation constants, by rising id

  // The declarations the barriers are planned from: one per resource and history slot, in first
  // declaration order. Two storage declarations of one image at two mip levels merge into one
  // read-write, since the graph synchronises whole images.
  std::vector<AccessDecl> synchronised_accesses() const;
  // Descriptor type of each binding, 0 .. binding_count - 1: the pass's set 0 layout.
  std::vector<DescriptorType> descriptor_layout() const;
};

class RenderGraph;

// Returned by RenderGraph::add_pass; chains the declarations of one pass.
class PassBuilder {
 public:
  PassBuilder(RenderGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}

  // The compute shader the pass dispatches (by registry name) and its push-constant struct; the
  // GPU graph creates the pipeline at build().
  PassBuilder& shader(std::string name);
  template <typename Push>
  PassBuilder& push() {
    push_bytes(static_cast<uint32_t>(sizeof(Push)));
    return push_type(typeid(Push));
  }
  // Only a size, for tests of shaders without a C++ struct.
  PassBuilder& push_bytes(uint32_t bytes);
  // Sets the shader's specialisation constant `id` (vk/specialisation.h): a value fixed for the
  // graph's lifetime, such as a scene switch, whose dead code the pipeline then leaves out.
  PassBuilder& specialise(uint32_t id, uint32_t value);

  // Storage images see level 0, or the one level given.
  PassBuilder& storage_read(ImageHandle image, std::optional<Mip> mip = std::nullopt);
  PassBuilder& storage_write(ImageHandle image, std::optional<Mip> mip = std::nullopt);
  PassBuilder& storage_read_write(ImageHandle image, std::optional<Mip> mip = std::nullopt);
  PassBuilder& sampled_read(ImageHandle image, SamplerKind sampler = SamplerKind::LinearClamp);
  PassBuilder& transfer_src(ImageHandle image);
  PassBuilder& transfer_dst(ImageHandle image);
  PassBuilder& color_attachment(ImageHandle image);
  // Reads the previous frame's contents of a history image (sampled or storage read).
  PassBuilder& history_read(ImageHandle image, Access access = Access::SampledRead,
                            SamplerKind sampler = SamplerKind::LinearClamp);

  PassBuilder& storage_read(BufferHandle buffer);
  PassBuilder& storage_write(BufferHandle buffer);
  PassBuilder& storage_read_write(BufferHandle buffer);
  PassBuilder& uniform_read(BufferHandle buffer);
  PassBuilder& transfer_src(BufferHandle buffer);
  PassBuilder& transfer_dst(BufferHandle buffer);

  PassBuilder& side_effect();
  PassBuilder& execute(std::function<void(PassContext&)> callback);

 private:
  PassBuilder& add(uint32_t resource, bool is_image, HistorySlot slot, Access access,
                   SamplerKind sampler = SamplerKind::LinearClamp,
                   std::optional<Mip> mip = std::nullopt);
  PassBuilder& push_type(const std::type_info& type);
  RenderGraph& graph_;
  uint32_t pass_;
};

class RenderGraph {
 public:
  ImageHandle create_image(std::string name, const ImageDesc& desc);
  BufferHandle create_buffer(std::string name, const BufferDesc& desc);
  ImageHandle create_history_image(std::string name, const ImageDesc& desc);
  // `state`: how the contents were last used before the graph runs (nullopt: undefined).
  ImageHandle import_image(std::string name, const ImageDesc& desc,
                           std::optional<Access> state = std::nullopt);
  // A presentable image: contents discarded each frame, presented at the end of it.
  ImageHandle import_swapchain_image(std::string name, const ImageDesc& desc);
  BufferHandle import_buffer(std::string name, const BufferDesc& desc,
                             std::optional<Access> state = std::nullopt);
  // An image kept in the PersistentStore under `name`. `key` names everything its producing
  // passes (the passes that write it, declared before any reader) compute it from; it rests in
  // `resting` (transitioned to at the end of every frame) between frames and graphs.
  ImageHandle create_persistent_image(std::string name, const ImageDesc& desc, std::string key,
                                      Access resting = Access::SampledRead);

  // Marks a result the frame exists to produce; `final_access` (HostRead for readback buffers,
  // Present for swapchain images, SampledRead for textures other graphs sample) is transitioned
  // to after the last pass of every frame.
  void mark_output(ImageHandle image, std::optional<Access> final_access = std::nullopt);
  void mark_output(BufferHandle buffer, std::optional<Access> final_access = std::nullopt);

  PassBuilder add_pass(std::string name);

  const std::vector<PassDecl>& passes() const { return passes_; }
  const std::vector<ResourceDecl>& resources() const { return resources_; }
  const ResourceDecl& resource(uint32_t index) const { return resources_.at(index); }
  // Whether the pass writes a persistent image, i.e. runs only when one is out of date.
  bool is_producer(uint32_t pass) const;
  // Pass index by name, or -1.
  int find_pass(const std::string& name) const;
  int find_resource(const std::string& name) const;

  // Vulkan usage flags implied by every access declared on the resource.
  VkImageUsageFlags image_usage(uint32_t resource) const;
  VkBufferUsageFlags buffer_usage(uint32_t resource) const;

 private:
  friend class PassBuilder;
  uint32_t add_resource(ResourceDecl decl);
  void mark_output(uint32_t resource, bool is_image, std::optional<Access> final_access);
  std::vector<ResourceDecl> resources_;
  std::vector<PassDecl> passes_;
};

}  // namespace nimbus
