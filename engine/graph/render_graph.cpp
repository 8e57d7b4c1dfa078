#include "graph/render_graph.h"

#include <algorithm>

namespace nimbus {

std::vector<AccessDecl> PassDecl::synchronised_accesses() const {
  std::vector<AccessDecl> out;
  for (const AccessDecl& a : accesses) {
    auto same = [&](const AccessDecl& o) { return o.resource == a.resource && o.slot == a.slot; };
    auto it = std::find_if(out.begin(), out.end(), same);
    if (it == out.end())
      out.push_back(a);
    else if (it->access != a.access)
      it->access = Access::StorageReadWrite;  // only storage accesses may repeat (PassBuilder::add)
  }
  return out;
}

std::vector<DescriptorType> PassDecl::descriptor_layout() const {
  std::vector<DescriptorType> out(binding_count);
  for (const AccessDecl& a : accesses)
    if (a.descriptor) out.at(a.binding) = *a.descriptor;
  return out;
}

namespace {
bool is_storage(Access a) {
  return a == Access::StorageRead || a == Access::StorageWrite || a == Access::StorageReadWrite;
}
}  // namespace

PassBuilder& PassBuilder::add(uint32_t resource, bool is_image, HistorySlot slot, Access access,
                              SamplerKind sampler, std::optional<Mip> mip) {
  PassDecl& pass = graph_.passes_[pass_];
  if (resource >= graph_.resources_.size())
    throw GraphError("pass '" + pass.name + "' uses an invalid resource handle");
  const ResourceDecl& res = graph_.resources_[resource];
  const AccessInfo& info = access_info(access);
  if (res.is_image != is_image || (is_image ? !info.image_ok : !info.buffer_ok))
    throw GraphError("pass '" + pass.name + "' cannot use " + (res.is_image ? "image" : "buffer") +
                     " '" + res.name + "' as " + std::string(info.name));
  if (mip && mip->level >= res.image.mip_levels)
    throw GraphError("pass '" + pass.name + "' uses mip level " + std::to_string(mip->level) +
                     " of '" + res.name + "', which has " + std::to_string(res.image.mip_levels));
  for (const AccessDecl& a : pass.accesses) {
    if (a.resource != resource || a.slot != slot) continue;
    // One image at two levels (a mip chain step) is two bindings but one synchronised access.
    bool two_levels =
        is_storage(a.access) && is_storage(access) && a.mip && mip && *a.mip != mip->level;
    if (!two_levels)
      throw GraphError("pass '" + pass.name + "' declares '" + res.name +
                       "' twice; use storage_read_write for read-modify-write, or storage "
                       "declarations of two mip levels");
  }
  if (slot == HistorySlot::Previous) {
    if (res.kind != ResourceKind::History)
      throw GraphError("pass '" + pass.name + "' reads the history of '" + res.name +
                       "', which is not a history image");
    if (info.writes)
      throw GraphError("pass '" + pass.name + "' writes the previous frame of '" + res.name +
                       "'; history is read-only");
  }
  AccessDecl decl{resource, slot, access, descriptor_for(access, is_image)};
  if (decl.descriptor) decl.binding = pass.binding_count++;
  decl.sampler = sampler;
  decl.mip = mip ? std::optional<uint32_t>(mip->level) : std::nullopt;
  pass.accesses.push_back(decl);
  return *this;
}

PassBuilder& PassBuilder::shader(std::string name) {
  PassDecl& pass = graph_.passes_[pass_];
  if (name.empty()) throw GraphError("pass '" + pass.name + "' names an empty shader");
  if (!pass.shader.empty())
    throw GraphError("pass '" + pass.name + "' names two shaders ('" + pass.shader + "', '" + name +
                     "')");
  pass.shader = std::move(name);
  return *this;
}

PassBuilder& PassBuilder::push_bytes(uint32_t bytes) {
  graph_.passes_[pass_].push_bytes = bytes;
  graph_.passes_[pass_].push_type = nullptr;
  return *this;
}

PassBuilder& PassBuilder::specialise(uint32_t id, uint32_t value) {
  PassDecl& pass = graph_.passes_[pass_];
  for (const SpecialisationConstant& c : pass.constants)
    if (c.id == id)
      throw GraphError("pass '" + pass.name + "' sets specialisation constant " +
                       std::to_string(id) + " twice");
  auto at = std::find_if(pass.constants.begin(), pass.constants.end(),
                         [&](const SpecialisationConstant& c) { return c.id > id; });
  pass.constants.insert(at, {id, value});
  return *this;
}

PassBuilder& PassBuilder::push_type(const std::type_info& type) {
  graph_.passes_[pass_].push_type = &type;
  return *this;
}

PassBuilder& PassBuilder::storage_read(ImageHandle h, std::optional<Mip> mip) {
  return add(h.index, true, HistorySlot::Current, Access::StorageRead, {}, mip);
}
PassBuilder& PassBuilder::storage_write(ImageHandle h, std::optional<Mip> mip) {
  return add(h.index, true, HistorySlot::Current, Access::StorageWrite, {}, mip);
}
PassBuilder& PassBuilder::storage_read_write(ImageHandle h, std::optional<Mip> mip) {
  return add(h.index, true, HistorySlot::Current, Access::StorageReadWrite, {}, mip);
}
PassBuilder& PassBuilder::sampled_read(ImageHandle h, SamplerKind sampler) {
  return add(h.index, true, HistorySlot::Current, Access::SampledRead, sampler);
}
PassBuilder& PassBuilder::transfer_src(ImageHandle h) {
  return add(h.index, true, HistorySlot::Current, Access::TransferSrc);
}
PassBuilder& PassBuilder::transfer_dst(ImageHandle h) {
  return add(h.index, true, HistorySlot::Current, Access::TransferDst);
}
PassBuilder& PassBuilder::color_attachment(ImageHandle h) {
  return add(h.index, true, HistorySlot::Current, Access::ColorAttachment);
}
PassBuilder& PassBuilder::history_read(ImageHandle h, Access access, SamplerKind sampler) {
  return add(h.index, true, HistorySlot::Previous, access, sampler);
}
PassBuilder& PassBuilder::storage_read(BufferHandle h) {
  return add(h.index, false, HistorySlot::Current, Access::StorageRead);
}
PassBuilder& PassBuilder::storage_write(BufferHandle h) {
  return add(h.index, false, HistorySlot::Current, Access::StorageWrite);
}
PassBuilder& PassBuilder::storage_read_write(BufferHandle h) {
  return add(h.index, false, HistorySlot::Current, Access::StorageReadWrite);
}
PassBuilder& PassBuilder::uniform_read(BufferHandle h) {
  return add(h.index, false, HistorySlot::Current, Access::UniformRead);
}
PassBuilder& PassBuilder::transfer_src(BufferHandle h) {
  return add(h.index, false, HistorySlot::Current, Access::TransferSrc);
}
PassBuilder& PassBuilder::transfer_dst(BufferHandle h) {
  return add(h.index, false, HistorySlot::Current, Access::TransferDst);
}

PassBuilder& PassBuilder::side_effect() {
  graph_.passes_[pass_].side_effect = true;
  return *this;
}
PassBuilder& PassBuilder::execute(std::function<void(PassContext&)> callback) {
  graph_.passes_[pass_].execute = std::move(callback);
  return *this;
}

uint32_t RenderGraph::add_resource(ResourceDecl decl) {
  if (decl.name.empty()) throw GraphError("a resource needs a name");
  if (find_resource(decl.name) >= 0)
    throw GraphError("two resources are named '" + decl.name + "'");
  if (decl.is_image) {
    const ImageDesc& d = decl.image;
    if (d.width == 0 || d.height == 0 || d.depth == 0 || d.mip_levels == 0)
      throw GraphError("image '" + decl.name + "' has a zero size");
    format_bytes(d.format);  // throws for unknown formats
  } else if (decl.buffer.size == 0) {
    throw GraphError("buffer '" + decl.name + "' has a zero size");
  }
  resources_.push_back(std::move(decl));
  return static_cast<uint32_t>(resources_.size() - 1);
}

ImageHandle RenderGraph::create_image(std::string name, const ImageDesc& desc) {
  return {add_resource({.name = std::move(name), .is_image = true, .image = desc})};
}

BufferHandle RenderGraph::create_buffer(std::string name, const BufferDesc& desc) {
  return {add_resource({.name = std::move(name), .is_image = false, .buffer = desc})};
}

ImageHandle RenderGraph::create_history_image(std::string name, const ImageDesc& desc) {
  return {add_resource(
      {.name = std::move(name), .is_image = true, .image = desc, .kind = ResourceKind::History})};
}

ImageHandle RenderGraph::import_image(std::string name, const ImageDesc& desc,
                                      std::optional<Access> state) {
  return {add_resource({.name = std::move(name),
                        .is_image = true,
                        .image = desc,
                        .kind = ResourceKind::Imported,
                        .imported_state = state})};
}

ImageHandle RenderGraph::import_swapchain_image(std::string name, const ImageDesc& desc) {
  ImageHandle h = import_image(std::move(name), desc, Access::Present);
  resources_[h.index].discard_each_frame = true;
  mark_output(h, Access::Present);
  return h;
}

BufferHandle RenderGraph::import_buffer(std::string name, const BufferDesc& desc,
                                        std::optional<Access> state) {
  return {add_resource({.name = std::move(name),
                        .is_image = false,
                        .buffer = desc,
                        .kind = ResourceKind::Imported,
                        .imported_state = state})};
}

ImageHandle RenderGraph::create_persistent_image(std::string name, const ImageDesc& desc,
                                                 std::string key, Access resting) {
  if (key.empty()) throw GraphError("persistent image '" + name + "' needs a key");
  ImageHandle h = {add_resource({.name = std::move(name),
                                 .is_image = true,
                                 .image = desc,
                                 .kind = ResourceKind::Persistent,
                                 .key = std::move(key)})};
  mark_output(h, resting);
  return h;
}

bool RenderGraph::is_producer(uint32_t pass) const {
  for (const AccessDecl& a : passes_.at(pass).accesses)
    if (access_info(a.access).writes && resources_[a.resource].kind == ResourceKind::Persistent)
      return true;
  return false;
}

void RenderGraph::mark_output(ImageHandle image, std::optional<Access> final_access) {
  mark_output(image.index, true, final_access);
}

void RenderGraph::mark_output(BufferHandle buffer, std::optional<Access> final_access) {
  mark_output(buffer.index, false, final_access);
}

void RenderGraph::mark_output(uint32_t resource, bool is_image,
                              std::optional<Access> final_access) {
  ResourceDecl& r = resources_.at(resource);
  const char* kind = is_image ? "an image" : "a buffer";
  if (r.is_image != is_image) throw GraphError("'" + r.name + "' is not " + kind);
  if (final_access &&
      !(is_image ? access_info(*final_access).image_ok : access_info(*final_access).buffer_ok))
    throw GraphError(std::string(kind) + " '" + r.name + "' cannot end the frame as " +
                     std::string(access_info(*final_access).name));
  r.output = true;
  r.final_access = final_access;
}

PassBuilder RenderGraph::add_pass(std::string name) {
  if (name.empty()) throw GraphError("a pass needs a name");
  if (find_pass(name) >= 0) throw GraphError("two passes are named '" + name + "'");
  passes_.push_back({.name = std::move(name)});
  return PassBuilder(*this, static_cast<uint32_t>(passes_.size() - 1));
}

int RenderGraph::find_pass(const std::string& name) const {
  for (size_t i = 0; i < passes_.size(); ++i)
    if (passes_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RenderGraph::find_resource(const std::string& name) const {
  for (size_t i = 0; i < resources_.size(); ++i)
    if (resources_[i].name == name) return static_cast<int>(i);
  return -1;
}

VkImageUsageFlags RenderGraph::image_usage(uint32_t resource) const {
  VkImageUsageFlags usage = 0;
  for (const PassDecl& p : passes_)
    for (const AccessDecl& a : p.accesses)
      if (a.resource == resource) {
        usage |= access_info(a.access).image_usage;
        // The first frame clears a history image's previous contents.
        if (a.slot == HistorySlot::Previous) usage |= access_info(Access::TransferDst).image_usage;
      }
  const ResourceDecl& r = resources_.at(resource);
  if (r.final_access) usage |= access_info(*r.final_access).image_usage;
  if (r.imported_state) usage |= access_info(*r.imported_state).image_usage;
  return usage;
}

VkBufferUsageFlags RenderGraph::buffer_usage(uint32_t resource) const {
  VkBufferUsageFlags usage = 0;
  for (const PassDecl& p : passes_)
    for (const AccessDecl& a : p.accesses)
      if (a.resource == resource) usage |= access_info(a.access).buffer_usage;
  return usage;
}

}  // namespace nimbus
