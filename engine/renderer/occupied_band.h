// The band of the cloud shell where a genus profile table can put cloud. A genus's height
// gradient is 0 outside its layer (altocumulus fills 0.36-0.47 of the genera scene's 1-11 km
// shell), and so is the density there: a march across the whole shell spends most of its steps
// where no cloud can be, and takes too few inside the layer (the thin layers of the genera
// gallery showed horizontal streaks). With optimise.occupied_band the trace marches the band
// alone, with the same step counts: steps as much finer as the band is thinner.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "io/scene.h"
#include "renderer/profile_lut.h"
#include "shared/gpu_params.h"

namespace nimbus {

// Relative heights in the shell, [0, 1] (0 its bottom); empty when bottom > top.
struct HeightBand {
  float bottom = 0, top = 1;
  bool empty() const { return bottom > top; }
};

// For each row (weather type) of a baked profile LUT (bake_profile_lut): the heights where the
// GPU's bilinear sampling of its height gradient can be above 0, i.e. from the texel before the
// row's first non-zero gradient to the texel after its last.
using ProfileBands = std::array<HeightBand, k_profile_lut_height>;
ProfileBands profile_bands(const std::vector<uint8_t>& lut);

// The band the shaders can sample at clouds.genus_type `genus_type`: the two rows around it
// (the LUT blends them), or for a type < 0 (the weather map's type, which can be any) every row.
HeightBand occupied_band(const ProfileBands& bands, float genus_type);

// The march of `p` narrowed to `band` of its shell (FrameParams.clouds.march_bottom_m and
// march_top_m, and the adaptive steps' reference length); an empty band marches nothing.
void narrow_march(gpu::FrameParams& p, HeightBand band);

// The bands of the LUT the scene's shaders sample (scene_profile_lut), or none without a profile
// table (the analytic gradients then span the shell). Loads and bakes the table: once per graph.
std::shared_ptr<const ProfileBands> scene_profile_bands(const Scene& scene);

// A frame's parameters `p`, made from `scene`, narrowed to the scene's occupied band where it has
// bands and optimise.occupied_band is on. Every graph that marches the clouds calls it on every
// frame's parameters (the real-time frame, the path-traced reference's shadow map).
void narrow_to_occupied_band(gpu::FrameParams& p, const ProfileBands* bands, const Scene& scene);

}  // namespace nimbus
