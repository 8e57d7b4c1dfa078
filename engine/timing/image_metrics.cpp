#include "timing/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nimbus {
namespace {

// shaders/shared/color.glsl's hable_partial and hable_tonemap, and linear_to_srgb: the same
// formulas as the tonemap pass; the display-space test checks them against its PNGs.
float hable_partial(float x) {
  const float A = 0.15f, B = 0.50f, C = 0.10f, D = 0.20f, E = 0.02f, F = 0.30f;
  return ((x * (A * x + C * B) + D * E) / (x * (A * x + B) + D * F)) - E / F;
}

constexpr float k_white_point = 11.2f;  // passes/tonemap_pass.h

float display_from_linear(float v, float exposure) {
  float c = hable_partial(2.0f * v * exposure) / hable_partial(k_white_point);
  c = std::clamp(c, 0.0f, 1.0f);
  return c < 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float linear_from_srgb(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

double luminance(const float* rgb) {
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

}  // namespace

std::vector<float> to_compare_space(const RgbImage& image, CompareSpace space, float exposure) {
  std::vector<float> out = image.rgb;
  if (space == CompareSpace::Linear && !image.linear())
    for (float& v : out) v = linear_from_srgb(v);
  if (space == CompareSpace::Display && image.linear())
    for (float& v : out) v = display_from_linear(v, exposure);
  return out;
}

ImageMetrics compare_images(const std::vector<float>& a, const std::vector<float>& b, double peak) {
  ImageMetrics m;
  if (peak <= 0) {
    peak = 0;
    for (float v : a) peak = std::max(peak, double(v));
    if (peak <= 0) peak = 1;
  }
  m.peak = peak;
  const size_t values = std::min(a.size(), b.size());
  const size_t pixels = values / 3;
  if (pixels == 0) return m;
  const double e = 1e-3 * peak;
  double squared = 0, relative = 0, log_error = 0;
  for (size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < 3; ++c) {
      const double d = double(b[3 * p + c]) - double(a[3 * p + c]);
      squared += d * d;
      m.max_abs = std::max(m.max_abs, std::abs(d));
    }
    const double la = std::max(0.0, luminance(&a[3 * p])), lb = std::max(0.0, luminance(&b[3 * p]));
    relative += std::abs(lb - la) / (la + e);
    log_error += std::abs(std::log(lb + e) - std::log(la + e));
  }
  m.mse = squared / double(pixels * 3);
  m.rmse = std::sqrt(m.mse);
  m.psnr_db =
      m.mse > 0 ? 10.0 * std::log10(peak * peak / m.mse) : std::numeric_limits<double>::infinity();
  m.mean_relative_luminance = relative / double(pixels);
  m.mean_abs_log_luminance = log_error / double(pixels);
  return m;
}

std::vector<uint8_t> error_heatmap(const std::vector<float>& a, const std::vector<float>& b,
                                   double full_scale) {
  // Stops of the colour ramp at 0, 1/4, 1/2, 3/4, 1.
  static const float ramp[5][3] = {
      {0, 0, 0}, {0.45f, 0.1f, 0.6f}, {0.9f, 0.2f, 0.2f}, {1.0f, 0.85f, 0.1f}, {1, 1, 1}};
  const size_t pixels = std::min(a.size(), b.size()) / 3;
  std::vector<uint8_t> out(pixels * 4);
  for (size_t p = 0; p < pixels; ++p) {
    double err = 0;
    for (int c = 0; c < 3; ++c) err = std::max(err, std::abs(double(b[3 * p + c]) - a[3 * p + c]));
    const double t = full_scale > 0 ? std::clamp(err / full_scale, 0.0, 1.0) * 4.0 : 0.0;
    const int i = std::min(3, int(t));
    const float f = float(t - i);
    for (int c = 0; c < 3; ++c) {
      const float v = ramp[i][c] + (ramp[i + 1][c] - ramp[i][c]) * f;
      out[4 * p + c] = static_cast<uint8_t>(std::lround(v * 255.0f));
    }
    out[4 * p + 3] = 255;
  }
  return out;
}

}  // namespace nimbus
