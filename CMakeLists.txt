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
option(NIMBUS_FUZZ "Build the scene-loader fuzzer (tests/fuzz; clang, libFuzzer)" OFF)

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
file(GLOB NIMBUS_PROFILE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/profiles/*.json)
nimbus_embed_text(nimbus_profiles NAMESPACE nimbus::profiles FILES ${NIMBUS_PROFILE_FILES})

# ---- the layers, lowest first (docs/architecture.md draws them) -----------------------------
# Each is a library of the .cpp files in its folders; a layer may include only the layers it
# USES and theirs (cmake/NimbusLayers.cmake enforces it with per-layer include trees).
include(NimbusLayers)
nimbus_layer(shared DIRS shaders/shared LIBS glm::glm)
nimbus_layer(vk DIRS engine/vk LIBS Vulkan::Vulkan glm::glm)
nimbus_layer(graph DIRS engine/graph USES vk LIBS nlohmann_json::nlohmann_json)
nimbus_layer(io DIRS engine/io USES vk shared
  LIBS OpenEXR::OpenEXR nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::STB nimbus_scenes nimbus_profiles)
nimbus_layer(timing DIRS engine/timing USES io vk shared LIBS nlohmann_json::nlohmann_json)
nimbus_layer(passes DIRS passes USES graph shared)
nimbus_layer(renderer DIRS engine/renderer USES passes io timing LIBS nimbus_shaders)
nimbus_layer(window DIRS engine/window USES vk LIBS glfw)
nimbus_layer(ui DIRS engine/ui USES renderer window LIBS PkgConfig::IMGUI nlohmann_json::nlohmann_json)

file(GLOB NIMBUS_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/app/*.cpp)
list(FILTER NIMBUS_APP_SOURCES EXCLUDE REGEX "/sanitizer_options\\.cpp$")
add_executable(nimbus ${NIMBUS_APP_SOURCES})
nimbus_use_layers(nimbus ui)
_nimbus_include_tree(nimbus nimbus-app engine/app)
target_link_libraries(nimbus PRIVATE CLI11::CLI11 PkgConfig::IMGUI glfw)
if(NIMBUS_SANITIZE)
  target_sources(nimbus PRIVATE engine/app/sanitizer_options.cpp)
endif()

if(NIMBUS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NIMBUS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
