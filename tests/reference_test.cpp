// The path-traced reference (renderer/reference.h) on lavapipe, validation on, at 32x18: it is
// deterministic and resumes exactly; its error against a high-sample render falls as 1/sqrt(spp);
// a non-absorbing medium under uniform light returns the light (white furnace); and single
// scattering in a thin medium matches the real-time march's single-scattering term.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/packing.hpp>

#include "gpu_test_support.h"
#include "renderer/phase_integral.h"
#include "renderer/reference.h"
#include "renderer/renderer.h"

namespace nimbus {
namespace {
using testing::validated_context;
using testing::ValidationGuard;

constexpr uint32_t k_w = 32, k_h = 18;

// One renderer for the whole binary: the noise is baked once.
Renderer& renderer() {
  static Renderer r(validated_context());
  return r;
}

Scene scene_with(const std::string& name, const std::vector<std::string>& sets) {
  Scene scene = embedded_scene(name);
  apply_overrides(scene, sets);
  return scene;
}

ReferenceResult reference(const Scene& scene, uint32_t spp, uint32_t first_sample = 0,
                          uint32_t max_bounces = 16, glm::vec4 environment = glm::vec4(0),
                          bool sky_light = true) {
  ReferenceRequest request{.scene = scene, .width = k_w, .height = k_h};
  request.samples = {.spp = spp,
                     .per_dispatch = reference_samples_per_dispatch(k_w, k_h),
                     .first_sample = first_sample,
                     .max_bounces = max_bounces,
                     .environment = environment,
                     .sky_light = sky_light,
                     .phase_scale = cloud_phase_scale(scene)};
  return render_reference(renderer(), request);
}

// The real-time frame's linear RGBA, every pixel traced every frame, `frames` frames averaged.
// `flat_bases`: without the march's base-darkening height term (cloud_trace.glsl's k_flat_bases).
std::vector<float> real_time(Scene scene, uint32_t frames, bool flat_bases = false) {
  apply_overrides(scene, {"temporal.enabled=false", "god_rays.enabled=false"});
  RenderRequest request{
      .frame = {.scene = scene, .width = k_w, .height = k_h, .flat_bases = flat_bases},
      .frames = frames,
      .output = FrameOutput::Hdr};
  RenderResult r = renderer().render(request);
  std::vector<float> out(r.hdr.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = glm::unpackHalf1x16(r.hdr[i]);
  return out;
}

double luminance(const std::vector<float>& rgba, size_t pixel) {
  return 0.2126 * rgba[4 * pixel] + 0.7152 * rgba[4 * pixel + 1] + 0.0722 * rgba[4 * pixel + 2];
}

TEST(Reference, PhaseScaleNormalisesTheModelPhase) {
  // One lobe: Henyey-Greenstein integrates to 1 already.
  EXPECT_NEAR(cloud_phase_scale(scene_with("cumulus", {"light.silver_intensity=0"})), 1.0, 1e-4);
  // With the silver lobe the larger of two lobes integrates to more than the main one.
  const float scale = cloud_phase_scale(embedded_scene("cumulus"));
  std::printf("cumulus: the model's phase integrates to %.4f\n", 1.0 / scale);
  EXPECT_LT(scale, 0.99f);
  EXPECT_GT(scale, 1.0f / 1.7f);  // never more than both lobes' sum
}

TEST(Reference, IsDeterministicAndResumesWhereItStopped) {
  ValidationGuard guard;
  const Scene scene = embedded_scene("cumulus");
  const ReferenceResult a = reference(scene, 8), b = reference(scene, 8);
  EXPECT_EQ(a.rgba, b.rgba) << "the same scene and spp must give the same image";
  // Samples 0-3 then 4-7, weighted as --resume weights them, give the 8-sample render.
  const ReferenceResult first = reference(scene, 4), rest = reference(scene, 4, 4);
  double largest = 0, peak = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    const double resumed = (double(first.rgba[i]) * 4 + double(rest.rgba[i]) * 4) / 8;
    largest = std::max(largest, std::abs(resumed - a.rgba[i]));
    peak = std::max(peak, double(std::abs(a.rgba[i])));
  }
  EXPECT_LT(largest, 1e-5 * peak) << "resumed samples are not the ones a longer render takes";
  EXPECT_NE(first.rgba, rest.rgba) << "the second half must draw other samples";
}

// The default view turned away from the sun: the sun's disc behind a cloud's edge is a pixel
// thousands of times brighter than the rest, whose rare escapes would dominate every error.
Scene away_from_sun(const std::vector<std::string>& sets = {}) {
  Scene scene = scene_with("cumulus", {"camera.yaw_deg=160"});
  apply_overrides(scene, sets);
  return scene;
}

double mean_squared_error(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3) sum += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);  // rgb only
  return sum / double(a.size() / 4 * 3);
}

TEST(Reference, ErrorFallsAsOneOverSqrtSpp) {
  ValidationGuard guard;
  const Scene scene = away_from_sun();
  // Two high-sample renders of other samples than the low ones (from sample 2^20 and 2^21 on):
  // the error of an n-sample render against one of them is the n-sample render's variance plus
  // the high render's own, which is half their mean squared difference; it is taken off.
  constexpr uint32_t k_high = 512;
  const ReferenceResult high = reference(scene, k_high, 1u << 20);
  const double high_variance =
      mean_squared_error(reference(scene, k_high, 2u << 20).rgba, high.rgba) / 2;
  // Each count's mean squared error over disjoint runs of 128 samples in all (32 runs of 4
  // samples, ..., 2 of 64): one run's error at 576 pixels is itself noisy, and the fewer its
  // samples the more often it misses the rare bright paths that carry much of the variance.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const uint32_t counts[] = {4, 8, 16, 32, 64};
  for (uint32_t spp : counts) {
    const uint32_t runs = 128 / spp;
    double mse = 0;
    for (uint32_t run = 0; run < runs; ++run)
      mse += mean_squared_error(reference(scene, spp, run * 4096).rgba, high.rgba) / runs;
    ASSERT_GT(mse, 2 * high_variance) << "the high-sample render is too noisy at " << spp;
    const double e = std::sqrt(mse - high_variance);
    std::printf("spp %2u: RMSE %.5g (%.5g before the high render's own is taken off)\n", spp, e,
                std::sqrt(mse));
    const double x = std::log(double(spp)), y = std::log(e);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = std::size(counts);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("slope of log RMSE over log spp: %.3f (1/sqrt(spp): -0.5)\n", slope);
  EXPECT_NEAR(slope, -0.5, 0.1);
}

TEST(Reference, WhiteFurnaceReturnsTheEnvironment) {
  ValidationGuard guard;
  // Thick enough that most paths scatter many times (optical depth ~10 through the layer),
  // thin enough that they leave within the bounce limit; the silver lobe off so the phase is
  // one normalised Henyey-Greenstein lobe.
  const Scene scene = scene_with("cumulus", {"clouds.extinction_per_km=10", "clouds.coverage=1.5",
                                             "light.silver_intensity=0"});
  const float light = 0.75f;
  const ReferenceResult r = reference(scene, 64, 0, 1024, glm::vec4(light, light, light, 1));
  double sum = 0, cloud_sum = 0;
  size_t cloud = 0;
  const size_t pixels = size_t(k_w) * k_h;
  for (size_t p = 0; p < pixels; ++p) {
    sum += luminance(r.rgba, p);
    if (r.rgba[4 * p + 3] > 0.5f) cloud_sum += luminance(r.rgba, p), ++cloud;
  }
  std::printf("furnace: mean %.5f over %zu pixels, %.5f over the %zu in cloud (light %.2f)\n",
              sum / pixels, pixels, cloud_sum / std::max<size_t>(cloud, 1), cloud, light);
  ASSERT_GT(cloud, pixels / 4) << "too few pixels in cloud for the test to mean anything";
  EXPECT_NEAR(cloud_sum / cloud, light, 0.02 * light);
  EXPECT_NEAR(sum / pixels, light, 0.02 * light);
  // With one bounce only, light that would leave after more scattering is lost.
  const ReferenceResult single = reference(scene, 8, 0, 1, glm::vec4(light, light, light, 1));
  double single_cloud = 0;
  for (size_t p = 0; p < pixels; ++p)
    if (r.rgba[4 * p + 3] > 0.5f) single_cloud += luminance(single.rgba, p);
  EXPECT_LT(single_cloud / cloud, 0.9 * light);
}

TEST(Reference, SingleScatteringMatchesTheMarchInAThinMedium) {
  ValidationGuard guard;
  // Thin: optical depth <= ~0.3 toward the sun, where the march's light term is Beer's law and
  // its light cone's approximate optical depth changes the transmittance by a few percent at
  // most. The silver lobe is off: the march's phase is then one normalised Henyey-Greenstein
  // lobe, as the reference's (which scales the model's phase to integrate to 1: with the silver
  // lobe on the march's single scattering is brighter by the integral). The march's terms beyond
  // single scattering of sunlight are off: multiple scattering, powder, ambient, rain
  // absorption and (its flat-bases shader) the base darkening; the reference takes one bounce and
  // no sky light.
  const std::vector<std::string> thin = {"clouds.extinction_per_km=1",
                                         "clouds.density=0.1",
                                         "light.multiple_scattering=0",
                                         "light.octaves=1",
                                         "light.powder=0",
                                         "light.ambient=0",
                                         "light.precipitation_absorption=0",
                                         "light.silver_intensity=0"};
  const Scene scene = away_from_sun(thin);
  std::vector<std::string> clear_sets = thin;
  clear_sets.push_back("clouds.coverage=0");
  const std::vector<float> clear = real_time(away_from_sun(clear_sets), 1);
  const std::vector<float> march = real_time(scene, 8, true);
  const ReferenceResult ref = reference(scene, 2048, 0, 1, glm::vec4(0), false);
  // The clouds' part of each image: the image less the clear sky.
  double march_sum = 0, ref_sum = 0, abs_diff = 0, abs_ref = 0;
  const size_t pixels = size_t(k_w) * k_h;
  for (size_t p = 0; p < pixels; ++p) {
    const double m = luminance(march, p) - luminance(clear, p);
    const double r = luminance(ref.rgba, p) - luminance(clear, p);
    march_sum += m, ref_sum += r;
    abs_diff += std::abs(m - r), abs_ref += std::abs(r);
  }
  const double total_error = std::abs(march_sum - ref_sum) / std::abs(ref_sum);
  const double pixel_error = abs_diff / abs_ref;
  std::printf(
      "thin medium, single scattering: clouds' light %.5g (march) vs %.5g (reference): "
      "%.2f%% apart in total, %.2f%% per pixel\n",
      march_sum, ref_sum, 100 * total_error, 100 * pixel_error);
  ASSERT_GT(std::abs(ref_sum), 1e-3) << "no cloud light to compare";
  // Tolerances: the reference's own noise at 2048 samples (a few percent a pixel: a thin
  // medium's collisions are rare), the light cone's approximate optical depth (a few percent of
  // the transmittance at these depths) and the march's aerial perspective at the mean cloud
  // distance instead of each path's.
  EXPECT_LT(total_error, 0.05);
  EXPECT_LT(pixel_error, 0.12);
  // The test sees a wrong term: the march's isotropic multiple-scattering lobe (on in the
  // shipped scenes) puts it well outside.
  std::vector<std::string> with_lobe = thin;
  with_lobe.push_back("light.multiple_scattering=2");
  const std::vector<float> lobe = real_time(away_from_sun(with_lobe), 8, true);
  double lobe_sum = 0;
  for (size_t p = 0; p < pixels; ++p) lobe_sum += luminance(lobe, p) - luminance(clear, p);
  EXPECT_GT(std::abs(lobe_sum - ref_sum) / std::abs(ref_sum), 0.1);
}

// The multiple-scattering octaves reach deeper than single scattering (octave i sees a^i of the
// optical depth toward the sun), so they brighten a cloud's shadowed side by a larger factor
// than its sunlit side. Ambient light, the isotropic lobe and the silver lobe are off, so the
// sunlit terms are all there is; the darkest quarter of the cloud pixels at one octave is the
// shadowed side, the brightest quarter the lit one. Octaves that add nothing, or that add a
// fixed fraction of single scattering (no deeper reach), fail.
TEST(Octaves, BrightenTheShadowedSideMoreThanTheLitSide) {
  ValidationGuard guard;
  const std::vector<std::string> sets = {"light.ambient=0",
                                         "light.multiple_scattering=0",
                                         "light.silver_intensity=0",
                                         "light.octave_extinction=0.3",
                                         "light.octave_contribution=0.5",
                                         "light.octave_eccentricity=0.5"};
  auto octaves = [&](int n) {
    std::vector<std::string> with = sets;
    with.push_back("light.octaves=" + std::to_string(n));
    return real_time(away_from_sun(with), 4);
  };
  std::vector<std::string> clear_sets = sets;
  clear_sets.push_back("clouds.coverage=0");
  const std::vector<float> clear = real_time(away_from_sun(clear_sets), 1);
  const std::vector<float> one = octaves(1), four = octaves(4);
  struct Pixel {
    double single, gain;
  };
  std::vector<Pixel> cloud;
  for (size_t p = 0; p < size_t(k_w) * k_h; ++p) {
    const double l1 = luminance(one, p), l4 = luminance(four, p);
    // Cloud pixels: the octaves changed them (clear sky stays as it was).
    if (std::abs(l1 - luminance(clear, p)) > 1e-3 * luminance(clear, p) && l1 > 0)
      cloud.push_back({l1, l4 / l1});
  }
  ASSERT_GE(cloud.size(), 40u) << "too few cloud pixels";
  std::sort(cloud.begin(), cloud.end(),
            [](const Pixel& a, const Pixel& b) { return a.single < b.single; });
  const size_t quarter = cloud.size() / 4;
  double dark = 0, lit = 0;
  for (size_t i = 0; i < quarter; ++i) {
    dark += cloud[i].gain / quarter;
    lit += cloud[cloud.size() - 1 - i].gain / quarter;
  }
  std::printf("octaves 4 vs 1 over %zu cloud pixels: shadowed quarter x%.3f, lit quarter x%.3f\n",
              cloud.size(), dark, lit);
  EXPECT_GT(lit, 1.0);         // octaves only add light
  EXPECT_GT(dark, 1.2 * lit);  // and add most where single scattering is dimmest
}

}  // namespace
}  // namespace nimbus
