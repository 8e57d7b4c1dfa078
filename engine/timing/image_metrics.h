// How far one picture is from another (`nimbus compare`): PSNR, RMSE, the largest error and two
// luminance errors, in linear or display space, and a false-colour map of the error.
//
// Spaces. linear: RGB radiance; an EXR as written, a PNG decoded from sRGB (which cannot hold
// what its tonemapping compressed, so compare EXRs there). display: what the screen shows,
// in [0, 1]; a PNG's sRGB values as stored, an EXR put through the tonemap pass's curve
// (exposure, Hable, white point 11.2, sRGB encoding), so an EXR and the PNG of the same frame
// compare as equal up to 8-bit rounding.
#pragma once

#include <cstdint>
#include <vector>

#include "io/image_reader.h"

namespace nimbus {

enum class CompareSpace { Linear, Display };

// The image's RGB in `space`; `exposure` scales an EXR before the display curve.
std::vector<float> to_compare_space(const RgbImage& image, CompareSpace space,
                                    float exposure = 1.0f);

struct ImageMetrics {
  double peak = 1;     // the value PSNR is relative to
  double mse = 0;      // mean over every R, G and B value
  double rmse = 0;     // sqrt(mse)
  double psnr_db = 0;  // 10 log10(peak^2 / mse); +infinity when identical
  double max_abs = 0;  // largest |a - b| of any channel
  // Per pixel, with L the Rec. 709 luminance and e = 1e-3 * peak (keeps black pixels finite):
  double mean_relative_luminance = 0;  // mean |L_b - L_a| / (L_a + e)
  double mean_abs_log_luminance = 0;   // mean |ln(L_b + e) - ln(L_a + e)|
  bool identical() const { return mse == 0; }
};

// `a` is the reference; both hold 3 floats a pixel, the same count. `peak` <= 0: the largest
// value of `a` (1 if `a` is black).
ImageMetrics compare_images(const std::vector<float>& a, const std::vector<float>& b,
                            double peak = 0);

// RGBA8 heat map of each pixel's largest channel error: black (none) through purple, red and
// yellow to white at `full_scale` (or more).
std::vector<uint8_t> error_heatmap(const std::vector<float>& a, const std::vector<float>& b,
                                   double full_scale);

}  // namespace nimbus
