// Properties of single passes on tiny synthetic inputs, independent of the golden images (which
// the code regenerates itself, so a re-baseline would hide a bug they show): the tonemapper
// sRGB-encodes, god rays take the shadowed air's light, the weather map tiles, Henyey-Greenstein is
// a normalised forward-peaked phase. GPU tests run with validation on (gpu_test_support.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/packing.hpp>

#include "pass_rig.h"
#include "passes/frame_params_pass.h"
#include "passes/god_rays_pass.h"
#include "passes/tonemap_pass.h"
#include "passes/weather_pass.h"
#include "renderer/frame_params.h"
#include "shared/cloud_math.h"

namespace nimbus {
namespace {

using testing::PassRig;
using testing::ValidationGuard;

// IEC 61966-2-1, written out here rather than taken from the shader.
double srgb_encode(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// Hable's published curve (GDC 2010) with his exposure bias of 2, normalised to the white point.
double hable(double x) {
  const double A = 0.15, B = 0.50, C = 0.10, D = 0.20, E = 0.02, F = 0.30;
  return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

// Tonemaps a row of known linear values (the same value in r, g and b).
std::vector<uint8_t> tonemap_row(const std::vector<float>& linear, float exposure, bool raw) {
  ValidationGuard guard;
  PassRig rig;
  RenderGraph graph;
  const uint32_t w = static_cast<uint32_t>(linear.size());
  std::vector<float> rgba;
  for (float v : linear) rgba.insert(rgba.end(), {v, v, v, 1.0f});
  ImageHandle hdr = rig.input(graph, "hdr", w, 1, rgba);
  ImageHandle ldr = add_tonemap_pass(graph, hdr, exposure, raw);
  size_t out = rig.read_back(graph, ldr);
  rig.run(std::move(graph), 1);
  return rig.result<uint8_t>(out);
}

const std::vector<float> k_linear = {0.0f,  0.001f, 0.0031308f, 0.01f, 0.05f, 0.1f,
                                     0.18f, 0.214f, 0.5f,       0.73f, 1.0f,  4.0f};

TEST(PropertyTonemap, RawModeMapsLinearValuesToTheirSrgbBytes) {
  std::vector<uint8_t> bytes = tonemap_row(k_linear, 1.0f, true);
  ASSERT_EQ(bytes.size(), k_linear.size() * 4);
  for (size_t i = 0; i < k_linear.size(); ++i) {
    const double want = 255.0 * srgb_encode(k_linear[i]);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(bytes[i * 4 + c], want, 0.51 + 1e-9)  // the GPU rounds to nearest
          << "linear " << k_linear[i] << " channel " << c;
    EXPECT_EQ(bytes[i * 4 + 3], 255);
  }
  // Middle grey is 118 in sRGB (46 if left linear): the encoding really happens.
  EXPECT_NEAR(bytes[6 * 4], 118, 1);
}

TEST(PropertyTonemap, FilmicModeIsHableThenSrgb) {
  const float exposure = 1.5f, white = 11.2f;
  std::vector<uint8_t> bytes = tonemap_row(k_linear, exposure, false);
  ASSERT_EQ(bytes.size(), k_linear.size() * 4);
  for (size_t i = 0; i < k_linear.size(); ++i) {
    const double mapped = hable(2.0 * k_linear[i] * exposure) / hable(white);
    EXPECT_NEAR(bytes[i * 4], 255.0 * srgb_encode(mapped), 1.0) << "linear " << k_linear[i];
    if (i > 0) {
      EXPECT_GE(bytes[i * 4], bytes[(i - 1) * 4]) << "the curve is monotonic";
    }
  }
}

// The camera ray through a pixel, as the passes compute it (sky.glsl's camera_ray).
glm::vec3 camera_ray(const gpu::FrameParams& f, glm::vec2 pixel, glm::vec2 size) {
  glm::vec2 ndc = pixel / size * 2.0f - 1.0f;
  return glm::normalize(f.camera.forward + ndc.x * f.camera.tan_half_fov_x * f.camera.right -
                        ndc.y * f.camera.tan_half_fov_y * f.camera.up);
}

// God rays, volumetric: with no cloud shadow they take nothing from the air; under a full shadow
// they take the sunlit air's light, positive everywhere and most toward the sun (the Mie lobe
// points forward); under a map letting half the sunlight through, up to half as much.
std::vector<glm::vec3> shadowed_air(const gpu::FrameParams& f, uint32_t w, uint32_t h,
                                    float shadow_value) {
  ValidationGuard guard;
  PassRig rig;
  RenderGraph graph;
  BufferHandle params =
      add_frame_params_pass(graph, [=](uint64_t, const gpu::FrameParams*) { return f; });
  // Transmittance 1 everywhere (space-clear air), any sky light (auto-exposure is off).
  AtmosphereLuts luts{};
  luts.transmittance = rig.input(graph, "transmittance", 4, 4, std::vector<float>(64, 1.0f));
  ImageHandle irradiance = rig.input(graph, "irradiance", 2, 1, std::vector<float>(8, 0.1f));
  ImageHandle shadow = rig.input(graph, "shadow", 8, 8, std::vector<float>(256, shadow_value));
  ImageHandle rays = add_god_rays_pass(graph, params, luts, irradiance, shadow, w, h);
  size_t out = rig.read_back(graph, rays);
  rig.run(std::move(graph), 1);
  std::vector<uint16_t> halves = rig.result<uint16_t>(out);
  std::vector<glm::vec3> light;
  for (size_t i = 0; i + 3 < halves.size(); i += 4)
    light.emplace_back(glm::unpackHalf1x16(halves[i]), glm::unpackHalf1x16(halves[i + 1]),
                       glm::unpackHalf1x16(halves[i + 2]));
  return light;
}

TEST(PropertyGodRays, CloudShadowTakesTheSunlitAirAwayMostTowardTheSun) {
  const uint32_t w = 96, h = 54, rw = w / k_god_rays_scale, rh = h / k_god_rays_scale_y;
  Scene scene = embedded_scene("toward-sun");
  scene.tonemap.auto_exposure = false;
  const gpu::FrameParams f = make_frame_params(scene, w, h, 0, NIMBUS_VIEW_NONE);
  const std::vector<glm::vec3> open = shadowed_air(f, w, h, 1.0f);
  const std::vector<glm::vec3> shade = shadowed_air(f, w, h, 0.0f);
  const std::vector<glm::vec3> half = shadowed_air(f, w, h, 0.5f);
  ASSERT_EQ(shade.size(), size_t(rw) * rh);
  // The god-ray pixel looking most nearly at the sun, and the one least.
  size_t toward = 0, away = 0;
  float best = -2, worst = 2;
  for (uint32_t y = 0; y < rh; ++y)
    for (uint32_t x = 0; x < rw; ++x) {
      glm::vec2 uv = (glm::vec2(x, y) + 0.5f) / glm::vec2(rw, rh);
      float c = glm::dot(camera_ray(f, uv * glm::vec2(w, h), glm::vec2(w, h)), f.sun.direction);
      if (c > best) best = c, toward = size_t(y) * rw + x;
      if (c < worst) worst = c, away = size_t(y) * rw + x;
    }
  for (size_t i = 0; i < shade.size(); ++i) {
    EXPECT_EQ(open[i], glm::vec3(0.0f)) << "pixel " << i << ": no shadow, nothing taken";
    EXPECT_GT(shade[i].g, 0.0f) << "pixel " << i;
    // Below the layer half the sunlight gets through; inside it, through the part above only.
    EXPECT_LE(half[i].g, 0.51f * shade[i].g + 1e-6f) << "pixel " << i;
    EXPECT_GE(half[i].g, 0.3f * shade[i].g) << "pixel " << i;
  }
  EXPECT_GT(shade[toward].g, 2.0f * shade[away].g)
      << "toward the sun " << shade[toward].g << ", away " << shade[away].g;
  // Off, the pass takes nothing.
  scene.god_rays.enabled = false;
  const std::vector<glm::vec3> off =
      shadowed_air(make_frame_params(scene, w, h, 0, NIMBUS_VIEW_NONE), w, h, 0.0f);
  for (const glm::vec3& v : off) EXPECT_EQ(v, glm::vec3(0.0f));
}

// The weather map is one period of tiling noise: the step from its last column (row) to its
// first is no bigger than the step between neighbours inside.
TEST(PropertyWeather, MapTilesAcrossBothEdges) {
  ValidationGuard guard;
  PassRig rig;
  const uint32_t n = 128;
  RenderGraph graph;
  ImageHandle weather = add_weather_pass(graph, make_weather_params(default_scene(), n));
  size_t out = rig.read_back(graph, weather);
  rig.run(std::move(graph), 1);
  std::vector<uint8_t> t = rig.result<uint8_t>(out);
  ASSERT_EQ(t.size(), size_t(n) * n * 4);
  auto at = [&](uint32_t x, uint32_t y, int c) { return int(t[(size_t(y) * n + x) * 4 + c]); };
  for (int c = 0; c < 3; ++c)
    for (int axis = 0; axis < 2; ++axis) {
      double across = 0, inside = 0, spread = 0;
      for (uint32_t a = 0; a < n; ++a) {
        auto texel = [&](uint32_t i) { return axis == 0 ? at(i, a, c) : at(a, i, c); };
        across += std::abs(texel(n - 1) - texel(0));
        inside += 0.5 * (std::abs(texel(n / 2) - texel(n / 2 + 1)) +
                         std::abs(texel(n / 4) - texel(n / 4 + 1)));
        spread += std::abs(texel(0) - texel(n / 2));
      }
      across /= n;
      inside /= n;
      spread /= n;
      const char* names[] = {"coverage", "precipitation", "type"};
      std::printf("weather %s axis %d: seam %.2f, neighbours %.2f, far apart %.2f\n", names[c],
                  axis, across, inside, spread);
      // Flat channels (precipitation can be all zero) tile trivially; otherwise the seam must
      // look like any other neighbour pair, and unlike texels half a map apart.
      if (spread < 1.0) continue;
      EXPECT_LT(across, inside * 1.6 + 0.5)
          << names[c] << " axis " << axis << ": seam " << across << " vs interior " << inside;
    }
}

// Henyey-Greenstein is a phase function: it integrates to one over the sphere for every g,
// peaks in the forward direction for g > 0 and falls monotonically away from it.
TEST(PropertyPhase, HenyeyGreensteinIsNormalisedAndPeaksForward) {
  for (float g : {0.0f, 0.2f, 0.5f, 0.8f, 0.95f, -0.3f}) {
    const int n = 200000;
    double integral = 0;
    for (int i = 0; i < n; ++i) {
      double mu = -1.0 + (i + 0.5) * (2.0 / n);
      integral += 2.0 * M_PI * gpu::henyey_greenstein(float(mu), g) * (2.0 / n);
    }
    EXPECT_NEAR(integral, 1.0, 2e-3) << "g = " << g;
    float previous = g >= 0 ? INFINITY : 0.0f;
    for (float mu = 1.0f; mu >= -1.0f; mu -= 0.05f) {
      float v = gpu::henyey_greenstein(mu, g);
      if (g > 0) {
        EXPECT_LE(v, previous) << "g = " << g << " mu = " << mu;
      } else if (g < 0) {
        EXPECT_GE(v, previous) << "g = " << g << " mu = " << mu;
      }
      previous = v;
    }
    if (g > 0) {
      EXPECT_GT(gpu::henyey_greenstein(1.0f, g), gpu::henyey_greenstein(-1.0f, g) * 2);
    }
  }
}

}  // namespace
}  // namespace nimbus
