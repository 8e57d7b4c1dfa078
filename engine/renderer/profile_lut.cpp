#include "renderer/profile_lut.h"

#include <algorithm>
#include <cmath>

#include "passes/texture_transfer_pass.h"

namespace nimbus {
namespace {
uint8_t to_unorm8(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}
}  // namespace

ImageDesc profile_lut_desc() {
  return {.width = k_profile_lut_width,
          .height = k_profile_lut_height,
          .format = VK_FORMAT_R8G8B8A8_UNORM};
}

std::vector<uint8_t> bake_profile_lut(const ProfileTable& table, float genus_type) {
  std::vector<uint8_t> lut(size_t(k_profile_lut_width) * k_profile_lut_height * 4);
  for (uint32_t y = 0; y < k_profile_lut_height; ++y) {
    const float type = genus_type >= 0.0f ? genus_type : float(y) / float(k_profile_lut_height - 1);
    for (uint32_t x = 0; x < k_profile_lut_width; ++x) {
      const ProfileSample s =
          sample_profile_table(table, type, float(x) / float(k_profile_lut_width - 1));
      uint8_t* texel = &lut[(size_t(y) * k_profile_lut_width + x) * 4];
      texel[0] = to_unorm8(s.density);
      texel[1] = to_unorm8(s.erosion);
      texel[2] = 0;
      texel[3] = 255;
    }
  }
  return lut;
}

ProfileSample sample_profile_lut(const std::vector<uint8_t>& lut, float type, float height) {
  // Texel centres on the grid's nodes (profile_lut_uv), so the bilinear weights are the
  // fractional parts of the grid coordinates.
  const float gx = std::clamp(height, 0.0f, 1.0f) * (k_profile_lut_width - 1);
  const float gy = std::clamp(type, 0.0f, 1.0f) * (k_profile_lut_height - 1);
  const uint32_t x0 = std::min(uint32_t(gx), k_profile_lut_width - 2);
  const uint32_t y0 = std::min(uint32_t(gy), k_profile_lut_height - 2);
  const float tx = gx - float(x0), ty = gy - float(y0);
  auto at = [&](uint32_t x, uint32_t y, int c) {
    return lut[(size_t(y) * k_profile_lut_width + x) * 4 + c] / 255.0f;
  };
  auto bilinear = [&](int c) {
    return std::lerp(std::lerp(at(x0, y0, c), at(x0 + 1, y0, c), tx),
                     std::lerp(at(x0, y0 + 1, c), at(x0 + 1, y0 + 1, c), tx), ty);
  };
  return {bilinear(0), bilinear(1)};
}

ProfileTable scene_profile_table(const Scene& scene) {
  if (!scene.clouds.profiles.empty()) return load_profile_table(scene);
  Scene classic;
  classic.clouds.profiles = "profiles/classic.json";
  return load_profile_table(classic);
}

std::vector<uint8_t> scene_profile_lut(const Scene& scene) {
  return bake_profile_lut(scene_profile_table(scene), scene.clouds.genus_type);
}

ImageHandle add_profile_texture(RenderGraph& graph, const Scene& scene, HostBuffers& buffers) {
  const std::vector<uint8_t> lut = scene_profile_lut(scene);
  BufferHandle staging = buffers.upload(graph, "profile LUT staging", lut);
  return add_upload_pass(graph, "profile LUT", profile_lut_desc(), lut, staging);
}

}  // namespace nimbus
