// The shaders' FrameParams layout (std140, as glslc laid it out in the SPIR-V) is the one the C++
// side asserts: every NIMBUS_OFFSET line of shared/gpu_params.h, block by block, in order, equals
// the offset the SPIR-V decorates that member with, and every member of every block has one. A
// block whose std140 layout differs from C++'s, or a field without an asserted offset, fails here.
#include <gtest/gtest.h>
#include <nimbus_shaders.h>

#include <cstddef>

#include "shared/gpu_params.h"

#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

// Offsets asserted by NIMBUS_OFFSET(T, member, bytes) lines, per T, in the order written, and
// the block type of each FrameParams member ("CameraBlock camera;"), in order.
struct Asserted {
  std::map<std::string, std::vector<uint32_t>> offsets;
  std::vector<std::string> frame_member_types;
};

Asserted read_header() {
  std::ifstream in(NIMBUS_SOURCE_DIR "/shaders/shared/gpu_params.h");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  Asserted a;
  const std::regex offset(R"(NIMBUS_OFFSET\((\w+), (\w+), (\d+)\))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), offset);
       it != std::sregex_iterator(); ++it)
    a.offsets[(*it)[1]].push_back(uint32_t(std::stoul((*it)[3])));
  const size_t begin = text.find("struct FrameParams {"), end = text.find("};", begin);
  const std::string body = text.substr(begin, end - begin);
  const std::regex member(R"(\n\s+(\w+) \w+;)");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), member);
       it != std::sregex_iterator(); ++it)
    a.frame_member_types.push_back((*it)[1]);
  return a;
}

// The little of SPIR-V needed: struct member types and Offset decorations, and the uniform
// variable at set 0, binding 0.
struct Module {
  std::map<uint32_t, std::vector<uint32_t>> struct_members;  // struct id -> member type ids
  std::map<uint32_t, std::map<uint32_t, uint32_t>> offsets;  // struct id -> member -> offset
  std::map<uint32_t, uint32_t> pointee;                      // pointer type id -> type id
  std::map<uint32_t, uint32_t> element;                      // array type id -> element type id
  std::map<uint32_t, uint32_t> variable_type;                // variable id -> pointer type id
  std::map<uint32_t, uint32_t> set, binding;                 // id -> decoration value
};

Module parse(std::span<const uint32_t> words) {
  Module m;
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffff;
    const uint32_t* w = &words[i];
    if (op == 30) m.struct_members[w[1]] = std::vector<uint32_t>(w + 2, w + count);  // TypeStruct
    if (op == 28) m.element[w[1]] = w[2];                                            // TypeArray
    if (op == 32) m.pointee[w[1]] = w[3];                                            // TypePointer
    if (op == 59) m.variable_type[w[2]] = w[1];                                      // Variable
    if (op == 71 && w[2] == 34) m.set[w[1]] = w[3];            // Decorate DescriptorSet
    if (op == 71 && w[2] == 33) m.binding[w[1]] = w[3];        // Decorate Binding
    if (op == 72 && w[3] == 35) m.offsets[w[1]][w[2]] = w[4];  // MemberDecorate Offset
    i += count ? count : 1;
  }
  return m;
}

std::vector<uint32_t> member_offsets(const Module& m, uint32_t type) {
  std::vector<uint32_t> out;
  for (auto [member, offset] : m.offsets.at(type)) out.push_back(offset);
  return out;
}

// SceneKeys is generated from the key table (no NIMBUS_OFFSET lines): its C++ offsets, in order.
std::vector<uint32_t> scene_key_offsets() {
  std::vector<uint32_t> out;
#define NIMBUS_GPU_KEY(name, path) out.push_back(offsetof(nimbus::gpu::SceneKeys, name));
  NIMBUS_GPU_SCENE_KEYS
#undef NIMBUS_GPU_KEY
  return out;
}

class FrameParamsLayout : public ::testing::TestWithParam<const char*> {};

TEST_P(FrameParamsLayout, SpirvOffsetsAreTheAssertedOnes) {
  std::span<const uint32_t> spirv = nimbus::shaders::spirv(GetParam());
  ASSERT_GT(spirv.size(), 5u) << GetParam();
  const Module m = parse(spirv);
  const Asserted a = read_header();
  // uniform Frame { FrameParams f; } at set 0, binding 0, or { FrameParams frame_params[1]; }
  // (shared/frame_uniform.glsl).
  uint32_t frame_params = 0;
  for (auto [variable, pointer] : m.variable_type)
    if (m.set.count(variable) && m.set.at(variable) == 0 && m.binding.count(variable) &&
        m.binding.at(variable) == 0) {
      const uint32_t member = m.struct_members.at(m.pointee.at(pointer)).at(0);
      frame_params = m.element.count(member) ? m.element.at(member) : member;
    }
  ASSERT_NE(frame_params, 0u) << "no uniform block at set 0, binding 0";

  EXPECT_EQ(member_offsets(m, frame_params), a.offsets.at("FrameParams"));
  const std::vector<uint32_t>& members = m.struct_members.at(frame_params);
  ASSERT_EQ(members.size(), a.frame_member_types.size());
  for (size_t i = 0; i < members.size(); ++i) {
    if (!m.struct_members.count(members[i])) continue;  // a scalar
    const std::string& block = a.frame_member_types[i];
    if (block == "SceneKeys") {
      EXPECT_EQ(member_offsets(m, members[i]), scene_key_offsets()) << GetParam() << ": keys";
      continue;
    }
    ASSERT_TRUE(a.offsets.count(block)) << block << " has no NIMBUS_OFFSET lines";
    EXPECT_EQ(member_offsets(m, members[i]), a.offsets.at(block))
        << GetParam() << ": FrameParams member " << i << " (" << block << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Shaders, FrameParamsLayout,
                         ::testing::Values("clouds", "sky", "reproject", "god_rays", "cloud_shadow",
                                           "atmosphere_aerial"));

}  // namespace
