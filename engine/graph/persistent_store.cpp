#include "graph/persistent_store.h"

#include <cstdio>

#include "vk/resources.h"

namespace nimbus {
namespace {
// Every persistent image can be sampled and copied in and out, so a graph that only saves or
// uploads one (bake-noise, --noise) reuses the image instead of making, and re-baking, another.
constexpr VkImageUsageFlags k_always =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
}  // namespace

std::string content_key(const std::string& what, std::span<const uint8_t> bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (uint8_t b : bytes) hash = (hash ^ b) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return what + " " + std::to_string(bytes.size()) + " bytes " + hex;
}

PersistentStore::PersistentStore(const Context& context, Allocator& allocator)
    : context_(context), allocator_(allocator) {}

PersistentStore::~PersistentStore() = default;

std::shared_ptr<const Image> PersistentStore::acquire(const std::string& name,
                                                      const ImageDesc& desc,
                                                      VkImageUsageFlags usage) {
  usage |= k_always;
  Entry& e = entries_[name];
  if (e.image && e.image->desc() == desc && (e.image->usage() & usage) == usage) return e.image;
  // Keep the flags an earlier graph needed, so alternating graphs do not remake it every time.
  if (e.image && e.image->desc() == desc) usage |= e.image->usage();
  e.image = std::make_shared<Image>(context_, desc, usage, name);
  e.image->allocate(allocator_);
  e.key.clear();
  e.resting.reset();
  return e.image;
}

bool PersistentStore::holds(const std::string& name, const std::string& key, Access resting) const {
  auto it = entries_.find(name);
  return it != entries_.end() && !it->second.key.empty() && it->second.key == key &&
         it->second.resting == resting;
}

void PersistentStore::produced(const std::string& name, std::string key, Access resting) {
  Entry& e = entries_.at(name);
  e.key = std::move(key);
  e.resting = resting;
  ++e.productions;
}

const Image* PersistentStore::image(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : it->second.image.get();
}

void PersistentStore::release(const std::string& name) {
  entries_.erase(name);
}

uint32_t PersistentStore::productions(const std::string& name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? 0 : it->second.productions;
}

}  // namespace nimbus
