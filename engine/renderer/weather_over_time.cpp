#include "renderer/weather_over_time.h"

#include "graph/persistent_store.h"
#include "io/weather_states.h"
#include "passes/weather_states_pass.h"
#include "renderer/frame_params.h"

namespace nimbus {

std::vector<Rgba8Image> load_weather_state_images(const Scene& scene) {
  std::vector<Rgba8Image> images;
  const Rgba8Image* first = nullptr;
  std::string first_name;
  for (size_t i = 0; i < scene.weather_states.size(); ++i) {
    const std::string& name = scene.weather_states[i].weather.image;
    images.push_back(name.empty() ? Rgba8Image{} : load_weather_image(scene.folder / name));
  }
  for (size_t i = 0; i < images.size(); ++i) {
    const Rgba8Image& image = images[i];
    if (image.pixels.empty()) continue;
    const std::string what = "weather_states[" + std::to_string(i) + "].image " +
                             (scene.folder / scene.weather_states[i].weather.image).string();
    const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
    if (image.width != image.height)
      throw IoError(what + " is " + size + "; a state's map must be square");
    if (first && first->width != image.width)
      throw IoError(what + " is " + size + ", but " + first_name + " is " +
                    std::to_string(first->width) + "x" + std::to_string(first->height) +
                    "; every state's image must have one size");
    if (!first) first = &image, first_name = what;
  }
  return images;
}

ImageHandle add_weather_over_time(RenderGraph& graph, const Scene& scene, HostBuffers& buffers,
                                  std::shared_ptr<const Scene> live) {
  const std::vector<Rgba8Image> images = load_weather_state_images(scene);
  uint32_t size = k_weather_size;
  for (const Rgba8Image& image : images)
    if (!image.pixels.empty()) size = image.width;
  const auto count = static_cast<uint32_t>(scene.weather_states.size());

  // The atlas's key: every state's own key, in order.
  std::string keys;
  std::vector<gpu::WeatherParams> generated(count);
  for (uint32_t i = 0; i < count; ++i) {
    if (images[i].pixels.empty()) {
      Scene state = scene;
      state.weather = scene.weather_states[i].weather;
      generated[i] = make_weather_params(state, size);
      generated[i].row = i * size;
      keys += params_key("weather state", generated[i]) + "\n";
    } else {
      keys += content_key("upload", images[i].pixels) + "\n";
    }
  }
  ImageHandle atlas = create_weather_state_atlas(
      graph, size, count,
      content_key("weather states", {reinterpret_cast<const uint8_t*>(keys.data()), keys.size()}));
  for (uint32_t i = 0; i < count; ++i) {
    if (images[i].pixels.empty()) {
      add_weather_state_pass(graph, atlas, i, generated[i]);
    } else {
      BufferHandle staging = buffers.upload(
          graph, "weather state " + std::to_string(i) + " staging", images[i].pixels);
      add_weather_state_upload_pass(graph, atlas, i, size, staging);
    }
  }

  return add_weather_blend_pass(graph, atlas, size, [scene, live, size](uint64_t frame) {
    const Scene& now = live ? *live : scene;
    const WeatherBlend blend = weather_blend_at(scene, scene_at_frame(now, frame).time_s);
    const Scene::Weather& arriving = scene.weather_states[blend.to].weather;
    gpu::WeatherBlendParams p{};
    p.size = size;
    p.from_row = blend.from * size;
    p.to_row = blend.to * size;
    p.progress = blend.progress;
    p.seed = static_cast<uint32_t>(arriving.seed) + 17u * blend.to;
    p.cells = arriving.cells;
    return p;
  });
}

}  // namespace nimbus
