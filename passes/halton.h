// Halton low-discrepancy sequence (radical inverse in a prime base): the per-frame jitter
// pattern. halton(i, 2), halton(i, 3) give well-spread 2D points for i = 1, 2, ...
#pragma once

#include <cstdint>

namespace nimbus {

inline float halton(uint32_t index, uint32_t base) {
  float result = 0.0f;
  float fraction = 1.0f / static_cast<float>(base);
  while (index > 0) {
    result += fraction * static_cast<float>(index % base);
    index /= base;
    fraction /= static_cast<float>(base);
  }
  return result;
}

}  // namespace nimbus
