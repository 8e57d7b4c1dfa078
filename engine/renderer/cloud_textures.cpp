#include "renderer/cloud_textures.h"

#include "io/texture_files.h"
#include "passes/noise_bake_pass.h"
#include "passes/texture_transfer_pass.h"
#include "passes/weather_pass.h"
#include "renderer/frame_params.h"
#include "renderer/profile_lut.h"
#include "renderer/weather_over_time.h"

namespace nimbus {
namespace fs = std::filesystem;

namespace {
const std::vector<ImageDesc>& noise_descs() {
  static const std::vector<ImageDesc> descs = {base_noise_desc(), detail_noise_desc(),
                                               noise_2d_desc()};
  return descs;
}
}  // namespace

const std::vector<std::string>& noise_file_names() {
  static const std::vector<std::string> names = {"base.nvol", "detail.nvol", "noise2d.nvol"};
  return names;
}

NoiseFiles load_noise_files(const fs::path& dir) {
  NoiseFiles files;
  for (size_t i = 0; i < noise_descs().size(); ++i)
    files.volumes.push_back(load_noise_file(dir / noise_file_names()[i], noise_descs()[i]));
  return files;
}

CloudTextureHandles add_noise_textures(RenderGraph& graph, const NoiseFiles& files,
                                       HostBuffers& buffers) {
  CloudTextureHandles t;
  if (files.volumes.empty()) {
    add_noise_bake_passes(graph, t);
    return t;
  }
  ImageHandle* handles[3] = {&t.base, &t.detail, &t.noise2d};
  for (size_t i = 0; i < 3; ++i) {
    const std::string& name = noise_names()[i];
    BufferHandle staging = buffers.upload(graph, name + " staging", files.volumes[i]);
    *handles[i] = add_upload_pass(graph, name, noise_descs()[i], files.volumes[i], staging);
  }
  return t;
}

CloudTextureHandles add_cloud_textures(RenderGraph& graph, const Scene& scene,
                                       const NoiseFiles& files, HostBuffers& buffers,
                                       const Rgba8Image* painted,
                                       std::shared_ptr<const Scene> live) {
  CloudTextureHandles t = add_noise_textures(graph, files, buffers);
  if (!scene.weather_states.empty() && !painted) {
    t.weather = add_weather_over_time(graph, scene, buffers, std::move(live));
  } else if (scene.weather.image.empty() && !painted) {
    t.weather = add_weather_pass(graph, make_weather_params(scene, k_weather_size));
  } else {
    Rgba8Image loaded = painted ? *painted : load_weather_image(scene.folder / scene.weather.image);
    BufferHandle staging = buffers.upload(graph, "weather staging", loaded.pixels);
    t.weather = add_upload_pass(
        graph, "weather map",
        {.width = loaded.width, .height = loaded.height, .format = VK_FORMAT_R8G8B8A8_UNORM},
        loaded.pixels, staging);
  }
  t.profiles = add_profile_texture(graph, scene, buffers);
  return t;
}

}  // namespace nimbus
