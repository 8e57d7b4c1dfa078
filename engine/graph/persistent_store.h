// Images that outlive any one compiled graph (baked noise, the weather map, later atmosphere
// LUTs), each with the key of what it holds. A GpuGraph built with a store takes every persistent
// image it declares from here, by the resource's name: it reuses the image when its shape fits,
// and its first frame runs the image's producing passes unless the store already holds the
// declared key. The demo rebuilds its graph on every resize and scene edit; the store is why that
// never re-bakes the noise.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "graph/access.h"
#include "vk/image_desc.h"

namespace nimbus {

class Allocator;
class Context;
class Image;

// A key for what is made from `bytes` (push constants, a loaded file): their size and 64-bit
// FNV-1a hash, after `what` (the producer's name), e.g. "weather map 32 bytes 8f0e...".
std::string content_key(const std::string& what, std::span<const uint8_t> bytes);
template <typename Params>
std::string params_key(const std::string& what, const Params& params) {
  return content_key(what, {reinterpret_cast<const uint8_t*>(&params), sizeof params});
}

class PersistentStore {
 public:
  PersistentStore(const Context& context, Allocator& allocator);
  ~PersistentStore();
  PersistentStore(const PersistentStore&) = delete;
  PersistentStore& operator=(const PersistentStore&) = delete;

  // The image kept as `name`, made anew (holding nothing) when there is none of this shape with
  // these usage flags yet. A graph holding the old image keeps it alive, but may not record
  // another frame (GpuGraph::record checks).
  std::shared_ptr<const Image> acquire(const std::string& name, const ImageDesc& desc,
                                       VkImageUsageFlags usage);
  // Whether `name` holds what `key` describes, left in the `resting` state.
  bool holds(const std::string& name, const std::string& key, Access resting) const;
  // The producers of `name` have been recorded: it holds `key` from now on, resting in `resting`.
  void produced(const std::string& name, std::string key, Access resting);
  // The image `name` is now, or null (GpuGraph::record checks that it still has this one).
  const Image* image(const std::string& name) const;

  // Forgets `name` and frees its image once no graph holds it (an image only some scenes have).
  void release(const std::string& name);

  // How often the producers of `name` ran: tests check that nothing was made twice.
  uint32_t productions(const std::string& name) const;

 private:
  struct Entry {
    std::shared_ptr<Image> image;
    std::string key;  // empty: holds nothing yet
    std::optional<Access> resting;
    uint32_t productions = 0;
  };
  const Context& context_;
  Allocator& allocator_;
  std::map<std::string, Entry> entries_;
};

}  // namespace nimbus
