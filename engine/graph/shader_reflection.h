// What a compute shader expects from its pipeline layout, read from spirv-cross's JSON reflection
// of its SPIR-V (`spirv-cross --reflect`, run at build time by cmake/NimbusShaders.cmake): every
// descriptor with its set, binding and type, the size of its push-constant block and the ids of
// its specialisation constants.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vk/descriptor_type.h"

namespace nimbus {

// Malformed reflection text, or a construct the parser does not know.
class ReflectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ShaderBinding {
  uint32_t set = 0;
  uint32_t binding = 0;
  // One of the descriptor types Nimbus binds, or nullopt for any other (separate images and
  // samplers, texel buffers, ...), which `type_name` then names.
  std::optional<DescriptorType> type;
  std::string type_name;
  uint32_t count = 1;      // array elements (descriptorCount)
  bool readonly = false;   // NonWritable: the shader only reads it
  bool writeonly = false;  // NonReadable: the shader only writes it
};

struct ShaderInterface {
  std::vector<ShaderBinding> bindings;  // sorted by set, then binding
  uint32_t push_constant_bytes = 0;     // declared size of the push-constant block, 0 if none
  std::vector<uint32_t> specialisation_ids;  // constant_id of each specialisation constant, rising

  const ShaderBinding* find(uint32_t set, uint32_t binding) const;
};

ShaderInterface parse_reflection(std::string_view json);

}  // namespace nimbus
