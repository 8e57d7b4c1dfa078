// Properties of single passes on tiny synthetic inputs, independent of the golden images (which
// the code regenerates itself, so a re-baseline would hide a bug they show): the tonemapper
// sRGB-encodes, god rays blur toward the sun, the weather map tiles, Henyey-Greenstein is a
// normalised forward-peaked phase. GPU tests run with validation on (gpu_test_support.h).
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

// God rays over a clear sky: the source is the sky within ~10 degrees of the sun
// (smoothstep(0.985, 1, cos)), and the blur carries it toward every pixel along the line to the
// sun's screen position. So pixels well outside the source still receive light, and more the
// closer they are to the sun.
TEST(PropertyGodRays, RaysReachPixelsAwayFromTheSunAndBrightenTowardIt) {
  ValidationGuard guard;
  PassRig rig;
  const uint32_t w = 96, h = 54;
  Scene scene = embedded_scene("toward-sun");
  gpu::FrameParams f = make_frame_params(scene, w, h, 0, NIMBUS_VIEW_NONE);
  ASSERT_GT(f.god_rays.visible, 0.0f) << "the sun must be in front of the camera";
  const glm::vec2 sun = f.god_rays.sun_uv;
  ASSERT_TRUE(sun.x > 0.2f && sun.x < 0.8f && sun.y > 0.2f && sun.y < 0.8f)
      << sun.x << "," << sun.y;

  RenderGraph graph;
  BufferHandle params =
      add_frame_params_pass(graph, [=](uint64_t, const gpu::FrameParams*) { return f; });
  ImageHandle clouds = rig.input(graph, "clouds", w, h, std::vector<float>(size_t(w) * h * 4, 0));
  ImageHandle rays = add_god_rays_pass(graph, params, clouds);
  size_t out = rig.read_back(graph, rays);
  rig.run(std::move(graph), 1);
  std::vector<uint16_t> halves = rig.result<uint16_t>(out);
  const uint32_t rw = (w + 1) / 2, rh = (h + 1) / 2;
  ASSERT_EQ(halves.size(), size_t(rw) * rh * 4);
  auto light = [&](uint32_t x, uint32_t y) {
    return glm::unpackHalf1x16(halves[(size_t(y) * rw + x) * 4]);
  };

  // Walk from each corner of the image toward the sun: outside the source region the light must
  // be positive and grow, step by step, as the pixel nears the sun.
  int outside = 0;
  for (glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1), glm::vec2(1, 1)}) {
    float previous = -1;
    for (int i = 0; i <= 8; ++i) {
      glm::vec2 uv = glm::mix(corner, sun, float(i) / 10.0f);
      uint32_t x = std::min(uint32_t(uv.x * rw), rw - 1), y = std::min(uint32_t(uv.y * rh), rh - 1);
      glm::vec2 uv_centre = (glm::vec2(x, y) + 0.5f) / glm::vec2(rw, rh);
      glm::vec3 dir = camera_ray(f, uv_centre * glm::vec2(w, h), glm::vec2(w, h));
      if (glm::dot(dir, f.sun.direction) >= 0.98f) break;  // inside the source
      ++outside;
      EXPECT_GT(light(x, y), 0.0f) << "no rays at (" << x << ", " << y << ")";
      EXPECT_GT(light(x, y), previous) << "darker toward the sun at (" << x << ", " << y << ")";
      previous = light(x, y);
    }
  }
  EXPECT_GE(outside, 12);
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
