#include "renderer/occupied_band.h"

#include <algorithm>
#include <cmath>

#include "renderer/frame_params.h"

namespace nimbus {

ProfileBands profile_bands(const std::vector<uint8_t>& lut) {
  ProfileBands bands;
  const int last_texel = int(k_profile_lut_width) - 1;
  for (uint32_t y = 0; y < k_profile_lut_height; ++y) {
    int lowest = -1, highest = -1;  // texels with a gradient above 0
    for (int x = 0; x <= last_texel; ++x)
      if (lut[(size_t(y) * k_profile_lut_width + size_t(x)) * 4] != 0) {
        if (lowest < 0) lowest = x;
        highest = x;
      }
    // Texel x's centre is height x / last_texel, and a bilinear fetch between it and its
    // neighbours sees it anywhere in between. No such texel: an empty band.
    bands[y] =
        lowest < 0
            ? HeightBand{.bottom = 1, .top = 0}
            : HeightBand{.bottom = float(std::max(lowest - 1, 0)) / float(last_texel),
                         .top = float(std::min(highest + 1, last_texel)) / float(last_texel)};
  }
  return bands;
}

namespace {
HeightBand join(HeightBand a, HeightBand b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.bottom, b.bottom), std::max(a.top, b.top)};
}
}  // namespace

HeightBand occupied_band(const ProfileBands& bands, float genus_type) {
  HeightBand band{.bottom = 1, .top = 0};
  if (genus_type < 0.0f) {
    for (const HeightBand& row : bands) band = join(band, row);
    return band;
  }
  // The row coordinate as profile_lut_uv makes it; both rows around it share the fetch.
  const float gy = std::clamp(genus_type, 0.0f, 1.0f) * float(k_profile_lut_height - 1);
  const uint32_t y0 = std::min(uint32_t(gy), k_profile_lut_height - 1);
  band = bands[y0];
  if (float(y0) < gy && y0 + 1 < k_profile_lut_height) band = join(band, bands[y0 + 1]);
  return band;
}

void narrow_march(gpu::FrameParams& p, HeightBand band) {
  const float bottom = p.clouds.bottom_m, top = p.clouds.top_m;
  if (band.empty()) {
    set_march_band(p, bottom, bottom);
    return;
  }
  // The shell's own ends exactly where the band reaches them (bottom + 1 * (top - bottom) may
  // round off top).
  set_march_band(p, band.bottom <= 0.0f ? bottom : std::lerp(bottom, top, band.bottom),
                 band.top >= 1.0f ? top : std::lerp(bottom, top, band.top));
}

std::shared_ptr<const ProfileBands> scene_profile_bands(const Scene& scene) {
  if (!names_profiles(scene)) return nullptr;
  return std::make_shared<ProfileBands>(profile_bands(scene_profile_lut(scene)));
}

void narrow_to_occupied_band(gpu::FrameParams& p, const ProfileBands* bands, const Scene& scene) {
  if (bands && scene.optimise.occupied_band)
    narrow_march(p, occupied_band(*bands, scene.clouds.genus_type));
}

}  // namespace nimbus
