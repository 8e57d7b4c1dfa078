// Every pass of the real frame graph against its shader, with no GPU: the pass's one resource
// list (binding numbers, descriptor types, read or write) and its push-constant struct, against
// spirv-cross's reflection of the shader's SPIR-V, embedded at build time. A shader edited out of
// step with its pass fails here, naming pass, binding and both types; the second half of the file
// shows that each kind of disagreement does.
#include <gtest/gtest.h>
#include <nimbus_shaders.h>
#include <nimbus_test_shaders.h>

#include <algorithm>
#include <set>

#include "graph/shader_check.h"
#include "passes/fetch_probe_pass.h"
#include "passes/noise_bake_pass.h"
#include "passes/weather_pass.h"
#include "renderer/frame_graph.h"
#include "renderer/profile_lut.h"
#include "renderer/reference.h"
#include "renderer/renderer.h"
#include "renderer/weather_over_time.h"

namespace nimbus {
namespace {

// The profile LUT as a persistent image the graph finds already made (no upload, no GPU).
ImageHandle profile_lut_stand_in(RenderGraph& graph) {
  return graph.create_persistent_image("profile LUT", profile_lut_desc(), "test");
}

// The frame `nimbus render` builds on its first run: noise bake with mip chains, weather map,
// then the frame passes. `fetch_twice`: FrameSettings.fetch_twice (`nimbus bench`).
RenderGraph real_frame(bool temporal, uint32_t debug_view, bool light_volume = false,
                       bool fetch_twice = false) {
  RenderGraph graph;
  CloudTextureHandles textures;
  add_noise_bake_passes(graph, textures);
  textures.weather = add_weather_pass(graph, gpu::WeatherParams{.size = 512});
  textures.profiles = profile_lut_stand_in(graph);
  FrameSettings settings{.scene = default_scene(), .width = 96, .height = 54};
  settings.scene.temporal.enabled = temporal;
  settings.scene.optimise.light_volume = light_volume;
  settings.debug_view = debug_view;
  settings.fetch_twice = fetch_twice;
  build_frame_graph(graph, settings, textures);
  return graph;
}

std::string check_error(const RenderGraph& graph, const ReflectionLookup& reflection) {
  try {
    check_shaders(graph, reflection);
  } catch (const GraphError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ShaderBindings, EveryShaderHasItsReflectionEmbedded) {
  for (std::string_view name : shaders::names()) {
    SCOPED_TRACE(std::string(name));
    ASSERT_FALSE(shaders::reflection(name).empty());
    EXPECT_NO_THROW(parse_reflection(shaders::reflection(name)));
  }
  EXPECT_TRUE(shaders::reflection("no such shader").empty());
}

// FrameSettings.fetch_twice (`nimbus bench`'s pricing of the fetches) reaches the pipelines it
// is for: both row parts of the trace (constant 5) and the light volume (constant 0), and no
// other pass; off, they carry 0. Render.TakingEveryFetchTwiceChangesNoPixel checks the pictures.
TEST(ShaderBindings, FetchTwiceSpecialisesTheTraceAndTheLightVolume) {
  const RenderGraph once = real_frame(true, NIMBUS_VIEW_NONE, true, false);
  const RenderGraph twice = real_frame(true, NIMBUS_VIEW_NONE, true, true);
  ASSERT_EQ(once.passes().size(), twice.passes().size());
  std::set<std::string> specialised;
  for (size_t p = 0; p < once.passes().size(); ++p) {
    const PassDecl &a = once.passes()[p], &b = twice.passes()[p];
    ASSERT_EQ(a.name, b.name);
    if (a.name.rfind("cloud trace", 0) != 0 && a.shader != "light_volume") {
      EXPECT_EQ(a.constants, b.constants) << a.name << ": not a pass that prices its fetches";
      continue;
    }
    specialised.insert(a.name);
    const uint32_t id = a.shader == "light_volume" ? 0u : 5u;
    auto value = [&](const PassDecl& pass) {
      for (const SpecialisationConstant& c : pass.constants)
        if (c.id == id) return int(c.value);
      return -1;
    };
    EXPECT_EQ(value(a), 0) << a.name;
    EXPECT_EQ(value(b), 1) << b.name;
  }
  EXPECT_EQ(specialised, (std::set<std::string>{"cloud trace (quarter)",
                                                "cloud trace clear (quarter)", "light volume"}));
  size_t with_shader = 0;
  for (const PassDecl& pass : twice.passes()) with_shader += !pass.shader.empty();
  EXPECT_EQ(check_shaders(twice, &shaders::reflection), with_shader);
}

TEST(ShaderBindings, ReflectionGivesBindingsTypesAndPushConstantSizes) {
  ShaderInterface clouds = parse_reflection(shaders::reflection("clouds"));
  const DescriptorType U = DescriptorType::UniformBuffer, T = DescriptorType::SampledImage,
                       I = DescriptorType::StorageImage, B = DescriptorType::StorageBuffer;
  // ..., then the atmosphere's transmittance LUT, sky irradiance and aerial perspective.
  // ..., then the genus profile LUT.
  const std::vector<DescriptorType> want = {U, T, T, T, T, I, I, B, I, T, T, T, T};
  ASSERT_EQ(clouds.bindings.size(), want.size());
  for (uint32_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(clouds.bindings[i].set, 0u);
    EXPECT_EQ(clouds.bindings[i].binding, i);
    EXPECT_EQ(clouds.bindings[i].type, want[i]) << "binding " << i;
  }
  // The cloud image is read-write: the clear's dispatch keeps the march's rows (frame_rows.h).
  EXPECT_FALSE(clouds.bindings[5].writeonly);
  EXPECT_FALSE(clouds.bindings[7].readonly);  // the counters are added to atomically
  EXPECT_EQ(clouds.push_constant_bytes, sizeof(gpu::DispatchRows));

  EXPECT_EQ(parse_reflection(shaders::reflection("tonemap")).push_constant_bytes,
            sizeof(gpu::TonemapParams));
  EXPECT_EQ(parse_reflection(shaders::reflection("downsample_3d")).push_constant_bytes,
            sizeof(gpu::DownsampleParams));
  EXPECT_EQ(parse_reflection(shaders::reflection("bake_base_noise")).push_constant_bytes,
            sizeof(gpu::NoiseBakeParams));
  EXPECT_TRUE(parse_reflection(shaders::reflection("downsample_3d")).bindings[0].readonly);
  EXPECT_EQ(parse_reflection(shaders::reflection("fetch_probe")).push_constant_bytes,
            sizeof(gpu::FetchProbeParams));
  EXPECT_EQ(parse_reflection(shaders::reflection("fetch_probe_2d")).push_constant_bytes,
            sizeof(gpu::FetchProbeParams));
  EXPECT_EQ(parse_reflection(shaders::reflection("atmosphere_transmittance")).push_constant_bytes,
            sizeof(gpu::AtmosphereParams));
}

// What the real shaders do not use: see tests/shaders/test_reflection.comp.
TEST(ShaderBindings, ReflectionParserHandlesMatricesArraysStructsSetsAndOtherTypes) {
  ShaderInterface s = parse_reflection(test_shaders::reflection("test_reflection"));
  EXPECT_EQ(s.push_constant_bytes, 100u);  // mat4, float[3], {vec2, float}, uint
  ASSERT_EQ(s.bindings.size(), 3u);
  EXPECT_EQ(s.bindings[0].binding, 1u);
  EXPECT_EQ(s.bindings[0].type, DescriptorType::StorageBuffer);
  EXPECT_TRUE(s.bindings[0].writeonly);
  EXPECT_EQ(s.bindings[1].binding, 3u);
  EXPECT_EQ(s.bindings[1].type, std::nullopt);
  EXPECT_EQ(s.bindings[1].type_name, "uniform texel buffer");
  EXPECT_EQ(s.bindings[2].set, 1u);
  EXPECT_EQ(s.bindings[2].type, DescriptorType::SampledImage);
  EXPECT_EQ(s.bindings[2].count, 2u);
  EXPECT_THROW(parse_reflection("{ not json"), ReflectionError);
}

TEST(ShaderBindings, EveryPassOfTheRealFrameGraphMatchesItsShader) {
  std::set<std::string> used;
  for (bool light_volume : {false, true})
    for (bool temporal : {true, false})
      for (uint32_t view = NIMBUS_VIEW_NONE; view <= NIMBUS_VIEW_LIGHT_DENSITY; ++view) {
        SCOPED_TRACE((temporal ? "temporal, view " : "not temporal, view ") + std::to_string(view) +
                     (light_volume ? ", light volume" : ""));
        RenderGraph graph = real_frame(temporal, view, light_volume);
        size_t with_shader = 0;
        for (const PassDecl& pass : graph.passes()) {
          // A pass a shader sees resources of must name that shader, or nothing checks it.
          if (pass.binding_count > 0) {
            EXPECT_FALSE(pass.shader.empty()) << pass.name;
          }
          if (pass.shader.empty()) continue;
          ++with_shader;
          used.insert(pass.shader);
        }
        // Every pass with a shader was checked (which passes there are is pinned by the frame
        // plan tests; here it only matters that none is skipped).
        EXPECT_GT(with_shader, 0u);
        EXPECT_EQ(check_shaders(graph, &shaders::reflection), with_shader);
        EXPECT_EQ(graph.find_pass(temporal ? "reprojection" : "accumulate") >= 0, true);
      }
  // The graph `nimbus bench` measures the device's fetch rate with: the 3D probe's variants over
  // the base noise, the 2D probe over the curl map.
  {
    RenderGraph graph;
    CloudTextureHandles textures;
    add_noise_bake_passes(graph, textures);
    add_fetch_probe_pass(graph, "fetch probe (coherent)", textures.base,
                         fetch_probe_params(16, 8, false, 128));
    add_fetch_probe_pass(graph, "fetch probe (coherent, level 2)", textures.base,
                         fetch_probe_params(16, 8, false, 128, 2.0f));
    add_fetch_probe_pass(graph, "fetch probe (random)", textures.base,
                         fetch_probe_params(16, 8, true, 128));
    add_fetch_probe_pass(graph, "fetch probe (2D)", textures.noise2d,
                         fetch_probe_2d_params(16, 8, 256));
    EXPECT_EQ(check_shaders(graph, &shaders::reflection), graph.passes().size());
    for (const PassDecl& pass : graph.passes()) used.insert(pass.shader);
  }
  // The march without the base darkening (the reference test's flat_bases).
  {
    RenderGraph graph;
    CloudTextureHandles textures;
    add_noise_bake_passes(graph, textures);
    textures.weather = add_weather_pass(graph, gpu::WeatherParams{.size = 512});
    textures.profiles = profile_lut_stand_in(graph);
    FrameSettings settings{.scene = default_scene(), .width = 32, .height = 18};
    settings.flat_bases = true;
    build_frame_graph(graph, settings, textures);
    size_t with_shader = 0;
    for (const PassDecl& pass : graph.passes())
      if (!pass.shader.empty()) ++with_shader, used.insert(pass.shader);
    EXPECT_EQ(check_shaders(graph, &shaders::reflection), with_shader);
  }
  // The sky's and the reprojection's compiled variants (sky_pass.h, reprojection_pass.h): the
  // sky models with and without cirrus, temporal blocks 2 and 4 with and without lightning.
  for (const char* model : {"atmosphere", "preetham"})
    for (float cirrus : {0.0f, 0.5f})
      for (int block : {2, 4})
        for (bool lightning : {false, true}) {
          SCOPED_TRACE(std::string(model) + (cirrus > 0 ? ", cirrus" : "") + ", block " +
                       std::to_string(block) + (lightning ? ", lightning" : ""));
          RenderGraph graph;
          CloudTextureHandles textures;
          add_noise_bake_passes(graph, textures);
          textures.weather = add_weather_pass(graph, gpu::WeatherParams{.size = 512});
          textures.profiles = profile_lut_stand_in(graph);
          FrameSettings settings{.scene = default_scene(), .width = 32, .height = 18};
          settings.scene.sky.model = model;
          settings.scene.cirrus.coverage = cirrus;
          settings.scene.temporal.block = block;
          settings.scene.lightning.enabled = lightning;
          build_frame_graph(graph, settings, textures);
          size_t with_shader = 0;
          for (const PassDecl& pass : graph.passes())
            if (!pass.shader.empty()) ++with_shader, used.insert(pass.shader);
          EXPECT_EQ(check_shaders(graph, &shaders::reflection), with_shader);
        }
  // The path-traced reference's graph (nimbus reference).
  {
    RenderGraph graph;
    CloudTextureHandles textures;
    add_noise_bake_passes(graph, textures);
    textures.weather = add_weather_pass(graph, gpu::WeatherParams{.size = 512});
    textures.profiles = profile_lut_stand_in(graph);
    add_reference_passes(graph, {.scene = default_scene(), .width = 32, .height = 18}, textures);
    size_t with_shader = 0;
    for (const PassDecl& pass : graph.passes())
      if (!pass.shader.empty()) ++with_shader, used.insert(pass.shader);
    EXPECT_EQ(check_shaders(graph, &shaders::reflection), with_shader);
    EXPECT_GE(graph.find_pass("reference"), 0);
  }
  // A scene with weather states: the state atlas and the per-frame blend.
  {
    RenderGraph graph;
    HostBuffers buffers = HostBuffers::planning_only();
    add_weather_over_time(graph, embedded_scene("front"), buffers, nullptr);
    size_t with_shader = 0;
    for (const PassDecl& pass : graph.passes())
      if (!pass.shader.empty()) ++with_shader, used.insert(pass.shader);
    EXPECT_EQ(check_shaders(graph, &shaders::reflection), with_shader);
    EXPECT_GE(graph.find_pass("weather blend"), 0);
  }
  // Together the graphs use every shader Nimbus ships, so every shader was checked.
  std::set<std::string> all;
  for (std::string_view name : shaders::names()) all.insert(std::string(name));
  EXPECT_EQ(used, all);
}

// ---- each kind of disagreement, and what it says ----------------------------------------------

struct TonemapInputs {
  RenderGraph graph;
  ImageHandle hdr =
      graph.create_image("hdr", {.width = 8, .height = 8, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  ImageHandle ldr =
      graph.create_image("ldr", {.width = 8, .height = 8, .format = VK_FORMAT_R8G8B8A8_UNORM});
};

TEST(ShaderBindings, SwappedDeclarationsNameThePassTheBindingAndBothTypes) {
  TonemapInputs t;
  t.graph.add_pass("tonemap")
      .shader("tonemap")
      .push<gpu::TonemapParams>()
      .storage_write(t.ldr)
      .sampled_read(t.hdr);
  EXPECT_EQ(check_error(t.graph, &shaders::reflection),
            "pass 'tonemap': binding 0 is declared as storage image ('ldr', storage-write) but "
            "shader 'tonemap' has a combined image sampler there");
}

TEST(ShaderBindings, AWrongDescriptorTypeIsNamed) {
  RenderGraph graph;
  BufferHandle params = graph.create_buffer("frame params", {sizeof(gpu::FrameParams)});
  ImageHandle noise = graph.import_image("noise 2d", noise_2d_desc(), Access::SampledRead);
  ImageHandle sky =
      graph.create_image("sky", {.width = 8, .height = 8, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  graph.add_pass("sky").shader("sky").storage_read(params).sampled_read(noise).storage_write(sky);
  EXPECT_EQ(check_error(graph, &shaders::reflection),
            "pass 'sky': binding 0 is declared as storage buffer ('frame params', storage-read) "
            "but shader 'sky' has a uniform buffer there");
}

TEST(ShaderBindings, AnUndeclaredShaderBindingIsNamed) {
  TonemapInputs t;
  t.graph.add_pass("tonemap").shader("tonemap").push<gpu::TonemapParams>().sampled_read(t.hdr);
  EXPECT_EQ(check_error(t.graph, &shaders::reflection),
            "pass 'tonemap': binding 1 is not declared but shader 'tonemap' has a storage image "
            "there (the pass declares bindings 0-0 of set 0)");
}

TEST(ShaderBindings, ADeclarationTheShaderLacksIsNamed) {
  TonemapInputs t;
  ImageHandle extra = t.graph.create_image(
      "extra", {.width = 8, .height = 8, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  t.graph.add_pass("tonemap")
      .shader("tonemap")
      .push<gpu::TonemapParams>()
      .sampled_read(t.hdr)
      .storage_write(t.ldr)
      .sampled_read(extra);
  EXPECT_EQ(check_error(t.graph, &shaders::reflection),
            "pass 'tonemap': binding 2 is declared as combined image sampler ('extra', "
            "sampled-read) but shader 'tonemap' has no binding 2");
}

TEST(ShaderBindings, AReadDeclaredAsAWriteIsNamed) {
  RenderGraph graph;
  ImageHandle base = graph.import_image("base noise", base_noise_desc());
  // downsample_3d reads binding 0 and writes binding 1; this pass declares the opposite.
  graph.add_pass("base noise mip 1")
      .shader("downsample_3d")
      .push<gpu::DownsampleParams>()
      .storage_write(base, Mip{1})
      .storage_read(base, Mip{0});
  EXPECT_EQ(check_error(graph, &shaders::reflection),
            "pass 'base noise mip 1': binding 0 is declared as storage image ('base noise', "
            "storage-write) but shader 'downsample_3d' has a readonly storage image there");
}

TEST(ShaderBindings, APushConstantSizeMismatchIsNamed) {
  TonemapInputs t;
  t.graph.add_pass("tonemap")
      .shader("tonemap")
      .push<gpu::NoiseBakeParams>()
      .sampled_read(t.hdr)
      .storage_write(t.ldr);
  EXPECT_EQ(check_error(t.graph, &shaders::reflection),
            "pass 'tonemap': push constants are declared as 8 bytes but shader 'tonemap' has a "
            "32-byte push-constant block");
}

TEST(ShaderBindings, SpecialisationConstantsMustMatchTheShaders) {
  TonemapInputs t;
  t.graph.add_pass("tonemap")
      .shader("tonemap")
      .push<gpu::TonemapParams>()
      .specialise(3, 1)
      .sampled_read(t.hdr)
      .storage_write(t.ldr);
  EXPECT_EQ(check_error(t.graph, &shaders::reflection),
            "pass 'tonemap': sets specialisation constant 3 but shader 'tonemap' has no "
            "constant_id 3");
}

TEST(ShaderBindings, AnUnsetSpecialisationConstantIsNamed) {
  RenderGraph graph;
  ImageHandle image = graph.create_image(
      "filled", {.width = 8, .height = 8, .format = VK_FORMAT_R32G32B32A32_SFLOAT});
  graph.add_pass("fill").shader("test_specialised_fill").push_bytes(24).storage_write(image);
  EXPECT_EQ(check_error(graph, &test_shaders::reflection),
            "pass 'fill': does not set specialisation constant 0 of shader "
            "'test_specialised_fill'");
}

TEST(ShaderBindings, AnUnknownShaderIsNamed) {
  TonemapInputs t;
  t.graph.add_pass("tonemap").shader("tone_map").sampled_read(t.hdr).storage_write(t.ldr);
  EXPECT_EQ(check_error(t.graph, &shaders::reflection),
            "pass 'tonemap' names shader 'tone_map', which the shader library does not hold");
}

TEST(ShaderBindings, ShaderBindingsOutsideSetZeroOrOfOtherTypesAreNamed) {
  RenderGraph graph;
  BufferHandle out = graph.create_buffer("out", {16});
  graph.add_pass("reflect").shader("test_reflection").push_bytes(100).storage_write(out);
  // binding 0 is declared, but the shader has nothing there (its buffer is at binding 1)
  EXPECT_EQ(check_error(graph, &test_shaders::reflection),
            "pass 'reflect': binding 0 is declared as storage buffer ('out', storage-write) but "
            "shader 'test_reflection' has no binding 0");
  ShaderInterface s = parse_reflection(test_shaders::reflection("test_reflection"));
  s.bindings.erase(s.bindings.begin(), s.bindings.begin() + 2);  // keep set 1's sampler pair
  RenderGraph none;
  none.add_pass("reflect").shader("test_reflection").push_bytes(100).side_effect();
  try {
    check_pass_shader(none, none.passes()[0], s);
    ADD_FAILURE() << "a set 1 binding went unnoticed";
  } catch (const GraphError& e) {
    EXPECT_STREQ(e.what(),
                 "pass 'reflect': set 1 binding 0 is not declared but shader 'test_reflection' "
                 "has an array of 2 combined image samplers there (the pass declares no bindings)");
  }
}

}  // namespace
}  // namespace nimbus
