// An independent reference for the cloud march: the loop of shaders/clouds.comp written again in
// C++ for a handful of pixels, sampling the same noise volumes (saved by the renderer) and the
// same weather image with its own trilinear filtering, compared with what the GPU's cloud trace
// reports through the transmittance and density debug views. The density model itself
// (cloud_math.h) is shared, the march around it is not: a bug in the shader's loop (start,
// step length, step count, accumulation) is not cancelled by the same bug here.
// All optimisations and the jitter are off, so the GPU marches every step of every ray.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/packing.hpp>

#include "gpu_test_support.h"
#include "io/image_writer.h"
#include "io/texture_files.h"
#include "passes/noise_bake_pass.h"
#include "renderer/frame_params.h"
#include "renderer/renderer.h"
#include "shared/cloud_math.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;
using testing::validated_context;
using testing::ValidationGuard;

// An RGBA8 texture read like a sampler with linear filtering and repeat addressing, level 0.
struct Texture {
  uint32_t w, h, d;
  std::vector<uint8_t> texels;  // level 0 first
  glm::vec4 at(int x, int y, int z) const {
    auto wrap = [](int i, uint32_t n) { return uint32_t(((i % int(n)) + int(n)) % int(n)); };
    const size_t i = ((size_t(wrap(z, d)) * h + wrap(y, h)) * w + wrap(x, w)) * 4;
    return glm::vec4(texels[i], texels[i + 1], texels[i + 2], texels[i + 3]) / 255.0f;
  }
  glm::vec4 sample(glm::vec3 uvw) const {
    glm::vec3 p = uvw * glm::vec3(w, h, d) - 0.5f;
    glm::vec3 base = glm::floor(p), t = p - base;
    if (d == 1) t.z = 0;
    glm::vec4 sum(0);
    for (int c = 0; c < (d == 1 ? 4 : 8); ++c) {
      glm::ivec3 o(c & 1, (c >> 1) & 1, (c >> 2) & 1);
      float weight = (o.x ? t.x : 1 - t.x) * (o.y ? t.y : 1 - t.y) * (o.z ? t.z : 1 - t.z);
      sum += weight * at(int(base.x) + o.x, int(base.y) + o.y, d == 1 ? 0 : int(base.z) + o.z);
    }
    return sum;
  }
};

struct Textures {
  Texture base, detail, noise2d, weather;
};

struct Reference {
  float transmittance = 1;
  float density_integral = 0;  // sum of density * dt (m)
  int steps = 0;
};

// The primary ray of clouds.comp with every optimisation off, without the lighting (the debug
// views read only transmittance and the density integral).
Reference march(const gpu::FrameParams& f, const Textures& tex, glm::uvec2 pixel) {
  using namespace gpu;
  auto locate = [&](glm::vec3 world, glm::vec3& p, float& h, glm::vec3& weather) {
    float height = glm::length(world + glm::vec3(0, k_earth_radius_m, 0)) - k_earth_radius_m;
    h = saturate((height - f.clouds.bottom_m) / (f.clouds.top_m - f.clouds.bottom_m));
    glm::vec2 xz =
        glm::vec2(world.x, world.z) - f.wind.offset_m - f.wind.direction * f.wind.skew_m * h;
    p = glm::vec3(xz.x, height - f.wind.rise_m, xz.y);
    weather = glm::vec3(tex.weather.sample(glm::vec3(xz * f.weather.frequency, 0)));
  };
  const glm::vec2 size(f.width, f.height);
  const glm::vec2 ndc = (glm::vec2(pixel) + 0.5f) / size * 2.0f - 1.0f;
  const glm::vec3 dir =
      glm::normalize(f.camera.forward + ndc.x * f.camera.tan_half_fov_x * f.camera.right -
                     ndc.y * f.camera.tan_half_fov_y * f.camera.up);
  glm::vec2 span = shell_interval(f.camera.altitude_m, dir.y, f.clouds.bottom_m, f.clouds.top_m);
  span.y = std::min(span.y, span.x + f.march.max_distance_m);
  Reference r;
  if (!(span.y > span.x)) return r;
  const float dt = (span.y - span.x) / f.march.max_steps;  // no adaptive steps
  // The ray-start dither of the pixel's cell, no jitter (temporal off: the cell is the pixel and
  // the cycle one frame long): white noise from the integer hash the shader's ray_start_dither
  // takes (Wellons' lowbias32 finaliser), written out again here.
  uint32_t h = uint32_t(pixel.x) * 1973u + uint32_t(pixel.y) * 9277u + 26699u;
  h = (h ^ (h >> 16)) * 0x7feb352du;
  h = (h ^ (h >> 15)) * 0x846ca68bu;
  h ^= h >> 16;
  const float dither = float(h >> 8) * (1.0f / 16777216.0f);
  for (int i = 0; i < int(f.march.max_steps); ++i) {
    const float t = span.x + (float(i) + dither) * dt;
    if (t >= span.y) break;
    ++r.steps;
    glm::vec3 p, weather;
    float h;
    locate(f.camera.position + dir * t, p, h, weather);
    const float coverage = saturate(weather.r * f.clouds.coverage);
    const float base =
        base_density(tex.base.sample(p * f.noise.base_frequency), h, weather.b, coverage);
    glm::vec2 curl =
        glm::vec2(tex.noise2d.sample(glm::vec3(glm::vec2(p.x, p.z) * f.noise.curl_frequency, 0))) *
            2.0f -
        1.0f;
    glm::vec3 q = p + glm::vec3(curl.x, 0, curl.y) * f.noise.curl_strength_m * (1.0f - h);
    glm::vec3 detail = glm::vec3(tex.detail.sample(q * f.noise.detail_frequency));
    const float density = eroded_density(base, detail, h, f.clouds.erosion) * f.clouds.density;
    if (density > 0) {
      r.transmittance *= std::exp(-f.clouds.extinction_per_m * density * dt);
      r.density_integral += density * dt;
    }
  }
  return r;
}

TEST(PropertyCloudMarch, GpuTraceMatchesAnIndependentCpuMarch) {
  ValidationGuard guard;
  Renderer renderer(validated_context());
  const fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "cloud_march_reference";
  fs::create_directories(dir);
  renderer.save_noise(dir);

  // A smooth weather map: coverage varying across it, no rain, cumulus.
  const uint32_t n = 64;
  std::vector<uint8_t> weather(n * n * 4);
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x) {
      const double c = 0.45 + 0.3 * std::sin(2 * M_PI * x / n) * std::cos(2 * M_PI * y / n);
      uint8_t* px = &weather[(y * n + x) * 4];
      px[0] = uint8_t(std::lround(255 * c));
      px[1] = 0;
      px[2] = 230;
      px[3] = 255;
    }
  write_png(dir / "weather.png", n, n, weather);

  Scene scene = embedded_scene("bench-40");
  scene.folder = dir;
  scene.weather.image = "weather.png";
  scene.temporal.enabled = false;
  scene.march.jitter = false;
  scene.god_rays.enabled = false;
  scene.optimise.early_termination = false;
  scene.optimise.adaptive_steps = false;
  scene.optimise.empty_space_skipping = false;
  scene.optimise.cheap_sampling = false;
  scene.optimise.cheap_lighting = false;
  scene.march.max_steps = 96;
  scene.clouds.density = 0.3;  // thin enough to see through, so the whole march counts

  const uint32_t w = 40, h = 24;
  auto view = [&](uint32_t debug_view) {
    RenderResult r = renderer.render(
        {.frame = {.scene = scene, .width = w, .height = h, .debug_view = debug_view},
         .frames = 1,
         .output = FrameOutput::Hdr});
    EXPECT_EQ(r.hdr.size(), size_t(w) * h * 4);
    return r.hdr;
  };
  const std::vector<uint16_t> transmittance = view(NIMBUS_VIEW_TRANSMITTANCE);
  const std::vector<uint16_t> density = view(NIMBUS_VIEW_DENSITY);

  Rgba8Image loaded = load_weather_image(dir / "weather.png");
  Textures tex{{128, 128, 128, load_noise_file(dir / "base.nvol", base_noise_desc())},
               {32, 32, 32, load_noise_file(dir / "detail.nvol", detail_noise_desc())},
               {256, 256, 1, load_noise_file(dir / "noise2d.nvol", noise_2d_desc())},
               {loaded.width, loaded.height, 1, loaded.pixels}};
  const gpu::FrameParams f = make_frame_params(scene, w, h, 0, NIMBUS_VIEW_TRANSMITTANCE);

  int compared = 0, cloudy = 0;
  double worst_t = 0, worst_d = 0, sum_t = 0, sum_d = 0;
  for (uint32_t y = 1; y < h; y += 3)
    for (uint32_t x = 2; x < w; x += 5) {
      const Reference ref = march(f, tex, {x, y});
      const size_t i = (size_t(y) * w + x) * 4;
      const double gpu_t = glm::unpackHalf1x16(transmittance[i]);
      // The density view shows 1 - exp(-2 * integral / 1000 m).
      const double gpu_d = glm::unpackHalf1x16(density[i]);
      const double ref_d = 1.0 - std::exp(-2.0 * ref.density_integral * 1e-3);
      worst_t = std::max(worst_t, std::abs(gpu_t - ref.transmittance));
      worst_d = std::max(worst_d, std::abs(gpu_d - ref_d));
      sum_t += std::abs(gpu_t - ref.transmittance);
      sum_d += std::abs(gpu_d - ref_d);
      EXPECT_NEAR(gpu_t, ref.transmittance, 0.02) << "transmittance at (" << x << ", " << y << ")";
      EXPECT_NEAR(gpu_d, ref_d, 0.01) << "density at (" << x << ", " << y << ")";
      ++compared;
      cloudy += ref.transmittance < 0.9 && ref.transmittance > 0.02;
    }
  std::printf(
      "%d pixels, %d partly cloudy; difference worst (mean): transmittance %.4f (%.4f), density "
      "%.4f (%.4f)\n",
      compared, cloudy, worst_t, sum_t / compared, worst_d, sum_d / compared);
  // The comparison means something only where clouds are neither absent nor opaque.
  EXPECT_GE(cloudy, compared / 4);
}

}  // namespace
}  // namespace nimbus
