// Comparing rendered 8-bit RGBA images: PSNR over RGB and the share of pixels that differ
// visibly, tolerant of 1-LSB noise, strict about real change.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace nimbus::testing {

struct ImageDifference {
  double psnr_db;             // infinity for identical images
  double changed_fraction;    // pixels with some channel off by more than `threshold`
  std::vector<uint8_t> diff;  // |a - b| x 8 per channel, alpha 255, for a difference image
};

inline ImageDifference compare_rgba8(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                                     int threshold = 8) {
  ImageDifference out{std::numeric_limits<double>::infinity(), 0.0, std::vector<uint8_t>(a.size())};
  if (a.size() != b.size() || a.empty()) return {0.0, 1.0, {}};
  double squared = 0;
  size_t changed = 0;
  for (size_t p = 0; p < a.size(); p += 4) {
    bool visible = false;
    for (int c = 0; c < 3; ++c) {
      int d = std::abs(int(a[p + c]) - int(b[p + c]));
      squared += double(d) * d;
      visible = visible || d > threshold;
      out.diff[p + c] = static_cast<uint8_t>(std::min(255, d * 8));
    }
    out.diff[p + 3] = 255;
    changed += visible;
  }
  double mse = squared / (double(a.size()) / 4.0 * 3.0);
  if (mse > 0) out.psnr_db = 10.0 * std::log10(255.0 * 255.0 / mse);
  out.changed_fraction = double(changed) / (double(a.size()) / 4.0);
  return out;
}

}  // namespace nimbus::testing
