cmake_minimum_required(VERSION 3.25)
project(nimbus VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(NIMBUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NIMBUS_TESTS "Build the tests" ON)

# -Wextra minus missing-field-initializers: `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` (sType first,
# the rest zero) is the Vulkan idiom and would warn on every struct.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(NIMBUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(NimbusShaders)

# Dependencies: Debian bookworm packages only (cmake/install-deps.sh installs them).
find_package(Vulkan 1.3 REQUIRED)
find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# ---- shaders and embedded scenes -----------------------------------------------------------
file(GLOB NIMBUS_SHADER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.comp)
nimbus_add_shader_library(nimbus_shaders NAMESPACE nimbus::shaders
  SOURCES ${NIMBUS_SHADER_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/shaders)

file(GLOB NIMBUS_SCENE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
nimbus_embed_text(nimbus_scenes NAMESPACE nimbus::scenes FILES ${NIMBUS_SCENE_FILES})

# ---- engine: everything but main(), so tests link the same code ------------------------------
add_library(nimbus_engine STATIC
  engine/vk/check.cpp
  engine/vk/context.cpp
  engine/vk/allocator.cpp
  engine/vk/resources.cpp
  engine/vk/compute_pipeline.cpp
  engine/vk/commands.cpp
  engine/vk/descriptor_arena.cpp
  engine/graph/access.cpp
  engine/vk/image_desc.cpp
  engine/graph/render_graph.cpp
  engine/graph/plan.cpp
  engine/graph/gpu_graph.cpp
  engine/graph/shader_reflection.cpp
  engine/graph/shader_check.cpp
  engine/graph/persistent_store.cpp
  engine/io/atomic_file.cpp
  engine/io/image_writer.cpp
  engine/io/scene.cpp
  engine/io/texture_files.cpp
  engine/renderer/frame_graph.cpp
  engine/renderer/frame_params.cpp
  engine/renderer/renderer.cpp
  engine/renderer/cloud_textures.cpp
  engine/renderer/frame_runner.cpp
  engine/renderer/host_buffers.cpp
  engine/timing/pass_timer.cpp
  engine/timing/capture_files.cpp
  passes/noise_bake_pass.cpp
  passes/texture_transfer_pass.cpp
  passes/weather_pass.cpp
  passes/frame_params_pass.cpp
  passes/sky_pass.cpp
  passes/cloud_trace_pass.cpp
  passes/reprojection_pass.cpp
  passes/god_rays_pass.cpp
  passes/composite_pass.cpp
  passes/accumulate_pass.cpp
  passes/tonemap_pass.cpp
  passes/readback_pass.cpp
  passes/present_pass.cpp
  engine/window/window.cpp
  engine/ui/scene_panel.cpp
  engine/ui/ui_layer.cpp)
target_include_directories(nimbus_engine PUBLIC
  ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(nimbus_engine PUBLIC
  Vulkan::Vulkan glm::glm OpenEXR::OpenEXR nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::STB
  glfw PkgConfig::IMGUI nimbus_shaders nimbus_scenes)

add_executable(nimbus engine/app/main.cpp engine/app/render_command.cpp
  engine/app/profile_command.cpp engine/app/bench_command.cpp engine/app/demo_command.cpp)
target_link_libraries(nimbus PRIVATE nimbus_engine CLI11::CLI11)
if(NIMBUS_SANITIZE)
  target_sources(nimbus PRIVATE engine/app/sanitizer_options.cpp)
endif()

if(NIMBUS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
