#include "graph/shader_reflection.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <regex>

namespace nimbus {
namespace {

using json = nlohmann::json;

// spirv-cross's resource lists and what Nimbus calls each; lists not named here (inputs,
// outputs, ...) hold no descriptors.
struct ResourceList {
  const char* key;
  std::optional<DescriptorType> type;
  const char* type_name;
};
constexpr ResourceList k_lists[] = {
    {"textures", DescriptorType::SampledImage, "combined image sampler"},
    {"images", DescriptorType::StorageImage, "storage image"},
    {"ssbos", DescriptorType::StorageBuffer, "storage buffer"},
    {"ubos", DescriptorType::UniformBuffer, "uniform buffer"},
    {"separate_images", std::nullopt, "sampled image (separate)"},
    {"separate_samplers", std::nullopt, "sampler"},
    {"subpass_inputs", std::nullopt, "input attachment"},
    {"acceleration_structures", std::nullopt, "acceleration structure"},
};

uint32_t scalar_bytes(const std::string& prefix) {
  if (prefix.empty() || prefix == "i" || prefix == "u" || prefix == "b") return 4;
  if (prefix == "d" || prefix == "i64" || prefix == "u64") return 8;
  if (prefix == "f16" || prefix == "i16" || prefix == "u16") return 2;
  if (prefix == "i8" || prefix == "u8") return 1;
  return 0;
}

// Bytes one member of `member`'s type occupies, as spirv-cross's get_declared_struct_size counts
// them: no padding after the last member.
uint32_t type_bytes(const json& types, const std::string& type, const json& member);

uint32_t struct_bytes(const json& types, const std::string& type) {
  auto it = types.find(type);
  if (it == types.end()) throw ReflectionError("reflection names an unknown type '" + type + "'");
  uint32_t size = 0;
  for (const json& m : it->at("members")) {
    uint32_t offset = m.value("offset", 0u);
    size = std::max(size, offset + type_bytes(types, m.at("type").get<std::string>(), m));
  }
  return size;
}

uint32_t element_bytes(const json& types, const std::string& type, const json& member) {
  static const std::map<std::string, uint32_t> scalars = {
      {"float", 4},   {"int", 4},      {"uint", 4},     {"bool", 4},
      {"double", 8},  {"int64_t", 8},  {"uint64_t", 8}, {"float16_t", 2},
      {"int16_t", 2}, {"uint16_t", 2}, {"int8_t", 1},   {"uint8_t", 1}};
  if (auto it = scalars.find(type); it != scalars.end()) return it->second;
  if (!type.empty() && type[0] == '_') return struct_bytes(types, type);
  static const std::regex vector(R"(^([a-z]*[0-9]*)vec([234])$)");
  static const std::regex matrix(R"(^([a-z]*[0-9]*)mat([234])(x([234]))?$)");
  std::smatch m;
  if (std::regex_match(type, m, vector) && scalar_bytes(m[1]))
    return scalar_bytes(m[1]) * static_cast<uint32_t>(std::stoul(m[2]));
  if (std::regex_match(type, m, matrix) && member.contains("matrix_stride")) {
    uint32_t columns = static_cast<uint32_t>(std::stoul(m[2]));
    uint32_t rows = m[4].matched ? static_cast<uint32_t>(std::stoul(m[4])) : columns;
    return (member.value("row_major", false) ? rows : columns) *
           member.at("matrix_stride").get<uint32_t>();
  }
  throw ReflectionError("reflection has a member of type '" + type +
                        "', whose size the parser does not know");
}

uint32_t type_bytes(const json& types, const std::string& type, const json& member) {
  uint32_t bytes = element_bytes(types, type, member);
  if (member.contains("array")) {
    uint32_t stride = member.value("array_stride", bytes);
    uint32_t count = 1;
    for (const json& n : member.at("array")) count *= n.get<uint32_t>();  // 0: runtime-sized
    bytes = stride * count;
  }
  return bytes;
}

}  // namespace

const ShaderBinding* ShaderInterface::find(uint32_t set, uint32_t binding) const {
  for (const ShaderBinding& b : bindings)
    if (b.set == set && b.binding == binding) return &b;
  return nullptr;
}

ShaderInterface parse_reflection(std::string_view text) {
  ShaderInterface out;
  try {
    const json doc = json::parse(text);
    const json no_types = json::object();
    const json& types = doc.contains("types") ? doc.at("types") : no_types;
    for (const ResourceList& list : k_lists) {
      if (!doc.contains(list.key)) continue;
      for (const json& r : doc.at(list.key)) {
        ShaderBinding b;
        b.set = r.value("set", 0u);
        b.binding = r.at("binding").get<uint32_t>();
        b.type = list.type;
        b.type_name = list.type_name;
        // Texel buffers reflect as textures/images of a *Buffer type.
        const std::string glsl_type = r.value("type", "");
        if (glsl_type.ends_with("Buffer")) {
          b.type = std::nullopt;
          b.type_name = list.type == DescriptorType::StorageImage ? "storage texel buffer"
                                                                  : "uniform texel buffer";
        }
        if (r.contains("array")) {
          b.count = 1;
          for (const json& n : r.at("array")) b.count *= n.get<uint32_t>();
        }
        b.readonly = r.value("readonly", false);
        b.writeonly = r.value("writeonly", false);
        out.bindings.push_back(b);
      }
    }
    if (doc.contains("push_constants"))
      for (const json& block : doc.at("push_constants"))
        out.push_constant_bytes = std::max(
            out.push_constant_bytes, struct_bytes(types, block.at("type").get<std::string>()));
    if (doc.contains("specialization_constants"))
      for (const json& c : doc.at("specialization_constants"))
        out.specialisation_ids.push_back(c.at("id").get<uint32_t>());
    std::sort(out.specialisation_ids.begin(), out.specialisation_ids.end());
  } catch (const json::exception& e) {
    throw ReflectionError(std::string("malformed shader reflection: ") + e.what());
  }
  std::sort(out.bindings.begin(), out.bindings.end(), [](const auto& a, const auto& b) {
    return a.set != b.set ? a.set < b.set : a.binding < b.binding;
  });
  return out;
}

}  // namespace nimbus
