// The genus profile LUT: a profile table (io/cloud_profiles.h) baked on the CPU into the small
// texture the density shaders sample (shared/cloud_math.h, profile_lut_uv: 128 heights by 64
// weather types, RGBA8, R the height gradient, G the erosion multiplier), after Rockstar's 1x128
// gradient texture (SIGGRAPH 2019) with a row per weather type.
#pragma once

#include <cstdint>
#include <vector>

#include "graph/render_graph.h"
#include "io/cloud_profiles.h"
#include "renderer/host_buffers.h"

namespace nimbus {

constexpr uint32_t k_profile_lut_width = 128;  // heights
constexpr uint32_t k_profile_lut_height = 64;  // weather types

// The LUT image: k_profile_lut_width x k_profile_lut_height RGBA8.
ImageDesc profile_lut_desc();

// The table at every texel centre, row-major from (height 0, type 0). With `genus_type` >= 0
// (clouds.genus_type: one genus over the whole sky) every row holds the table's profile at that
// type: between two rows the shaders' bilinear fetch would blend in the next genus where the two
// have different point counts (type 0.5 sampled row 32 too, with 4.6% of cumulus's low layer).
std::vector<uint8_t> bake_profile_lut(const ProfileTable& table, float genus_type = -1.0f);

// What the GPU's linear, clamped sampler returns at (type, height), on the CPU (for tests and the
// demo's plot).
ProfileSample sample_profile_lut(const std::vector<uint8_t>& lut, float type, float height);

// The LUT the scene's shaders sample: its table (scene_profile_table) baked for its
// clouds.genus_type.
std::vector<uint8_t> scene_profile_lut(const Scene& scene);

// The table the scene's clouds.profiles names (the classic one when empty: the shaders then use
// the analytic gradients and the image stays bound unread), baked by scene_profile_lut and uploaded
// as a persistent image keyed by its bytes. Throws SceneError for a bad table (the commands check
// it before the GPU starts).
ImageHandle add_profile_texture(RenderGraph& graph, const Scene& scene, HostBuffers& buffers);

// The scene's table: its clouds.profiles, or the shipped classic one.
ProfileTable scene_profile_table(const Scene& scene);

}  // namespace nimbus
