find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB NIMBUS_TEST_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
nimbus_add_shader_library(nimbus_test_shaders NAMESPACE nimbus::test_shaders
  SOURCES ${NIMBUS_TEST_SHADER_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# nimbus_test(<name> [GPU] [RUNS_BINARY] LAYERS <layers...> SOURCES <sources...>)
# RUNS_BINARY: the test runs the `nimbus` executable (NIMBUS_BINARY), so it is built first.
# LAYERS: the layers the test may include and links (and those below them), so a GPU-free test
# of the graph links neither GLFW nor Dear ImGui. Every GPU test runs with validation and
# synchronization validation; a message fails the test.
# Tests carry the label `gpu` or `cpu` (GPU-free: `ctest -L cpu` runs them in seconds).
function(nimbus_test name)
  cmake_parse_arguments(ARG "GPU;RUNS_BINARY" "" "LAYERS;SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  nimbus_use_layers(${name} ${ARG_LAYERS})
  if(ARG_RUNS_BINARY)
    add_dependencies(${name} nimbus)
  endif()
  # Tests read the images they check with stb and OpenEXR directly.
  target_link_libraries(${name} PRIVATE nimbus_test_shaders GTest::gtest GTest::gtest_main
                        PkgConfig::STB OpenEXR::OpenEXR)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
  target_compile_definitions(${name} PRIVATE
    NIMBUS_BINARY="$<TARGET_FILE:nimbus>"
    NIMBUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NIMBUS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  if(NIMBUS_SANITIZE AND ARG_GPU)
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/app/sanitizer_options.cpp)
  endif()
  if(ARG_GPU)
    set(label gpu)
  else()
    set(label cpu)
  endif()
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT NIMBUS_VALIDATION=1 LABELS ${label}
                       DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

nimbus_test(graph_plan_test LAYERS graph SOURCES graph_plan_test.cpp)
nimbus_test(plan_hazard_test LAYERS graph SOURCES plan_hazard_test.cpp)
nimbus_test(shader_bindings_test LAYERS renderer SOURCES shader_bindings_test.cpp)
target_link_libraries(shader_bindings_test PRIVATE nimbus_shaders)
nimbus_test(gpu_graph_test GPU LAYERS graph shared SOURCES gpu_graph_test.cpp)
nimbus_test(scene_test LAYERS io SOURCES scene_test.cpp)
nimbus_test(cloud_math_test LAYERS shared SOURCES cloud_math_test.cpp)
nimbus_test(cloud_profiles_test LAYERS renderer SOURCES cloud_profiles_test.cpp)
nimbus_test(preetham_test LAYERS shared SOURCES preetham_test.cpp)
nimbus_test(atmosphere_math_test LAYERS renderer SOURCES atmosphere_math_test.cpp)
nimbus_test(frame_params_test LAYERS renderer SOURCES frame_params_test.cpp)
nimbus_test(occupied_band_test LAYERS renderer SOURCES occupied_band_test.cpp)
nimbus_test(frame_rows_test LAYERS renderer SOURCES frame_rows_test.cpp)
nimbus_test(lightning_test LAYERS renderer SOURCES lightning_test.cpp)
nimbus_test(gpu_params_layout_test LAYERS shared SOURCES gpu_params_layout_test.cpp)
target_link_libraries(gpu_params_layout_test PRIVATE nimbus_shaders)
nimbus_test(scene_panel_test LAYERS ui SOURCES scene_panel_test.cpp)
target_link_libraries(scene_panel_test PRIVATE PkgConfig::IMGUI)
nimbus_test(solar_position_test LAYERS ui SOURCES solar_position_test.cpp)
nimbus_test(input_script_test LAYERS ui SOURCES input_script_test.cpp)
target_link_libraries(input_script_test PRIVATE glfw)
nimbus_test(weather_canvas_test LAYERS ui SOURCES weather_canvas_test.cpp)
nimbus_test(scene_changes_test LAYERS ui SOURCES scene_changes_test.cpp)
target_link_libraries(scene_changes_test PRIVATE nlohmann_json::nlohmann_json)
nimbus_test(render_test GPU LAYERS renderer SOURCES render_test.cpp)
nimbus_test(temporal_test GPU LAYERS renderer SOURCES temporal_test.cpp)
nimbus_test(profile_test GPU RUNS_BINARY LAYERS renderer SOURCES profile_test.cpp)
nimbus_test(demo_test GPU RUNS_BINARY LAYERS io SOURCES demo_test.cpp)
nimbus_test(demo_authoring_test GPU RUNS_BINARY LAYERS io SOURCES demo_authoring_test.cpp)
target_link_libraries(demo_authoring_test PRIVATE nlohmann_json::nlohmann_json)
nimbus_test(image_writer_test LAYERS io SOURCES image_writer_test.cpp)
nimbus_test(cli_test GPU RUNS_BINARY LAYERS io SOURCES cli_test.cpp)
nimbus_test(frame_plan_test GPU RUNS_BINARY LAYERS io SOURCES frame_plan_test.cpp)
nimbus_test(pass_property_test GPU LAYERS renderer SOURCES pass_property_test.cpp)
target_link_libraries(pass_property_test PRIVATE nimbus_shaders)  # pass_rig.h runs real shaders
nimbus_test(temporal_property_test GPU LAYERS renderer SOURCES temporal_property_test.cpp)
target_link_libraries(temporal_property_test PRIVATE nimbus_shaders)
nimbus_test(scene_keys_test LAYERS io SOURCES scene_keys_test.cpp)
nimbus_test(cloud_march_reference_test GPU LAYERS renderer SOURCES cloud_march_reference_test.cpp)
nimbus_test(input_files_test LAYERS io SOURCES input_files_test.cpp)
nimbus_test(env_switch_test LAYERS vk SOURCES env_switch_test.cpp)
nimbus_test(input_cli_test GPU RUNS_BINARY LAYERS io SOURCES input_cli_test.cpp)
# What the scene fuzzer found (tests/fuzz/regressions/), as ordinary GPU-free cases.
nimbus_test(fuzz_regressions_test LAYERS io SOURCES fuzz/regressions_test.cpp)
nimbus_test(bench_test GPU RUNS_BINARY LAYERS timing SOURCES bench_test.cpp)
nimbus_test(bench_report_test LAYERS timing SOURCES bench_report_test.cpp)
nimbus_test(compare_test RUNS_BINARY LAYERS timing SOURCES compare_test.cpp)
nimbus_test(compare_render_test GPU RUNS_BINARY LAYERS io SOURCES compare_render_test.cpp)
nimbus_test(fault_injection_test GPU RUNS_BINARY LAYERS io SOURCES fault_injection_test.cpp)
nimbus_test(gpu_wait_test GPU RUNS_BINARY LAYERS vk SOURCES gpu_wait_test.cpp)
nimbus_test(soak_test GPU RUNS_BINARY LAYERS io SOURCES soak_test.cpp)
nimbus_test(frame_limits_test LAYERS renderer SOURCES frame_limits_test.cpp)
nimbus_test(up_front_checks_test GPU RUNS_BINARY LAYERS io SOURCES up_front_checks_test.cpp)
nimbus_test(signal_test GPU RUNS_BINARY LAYERS io SOURCES signal_test.cpp)
nimbus_test(sequence_test GPU RUNS_BINARY LAYERS io SOURCES sequence_test.cpp)
nimbus_test(light_volume_test GPU LAYERS renderer SOURCES light_volume_test.cpp)
nimbus_test(atmosphere_test GPU LAYERS renderer SOURCES atmosphere_test.cpp)
nimbus_test(cloud_shadow_test GPU LAYERS renderer SOURCES cloud_shadow_test.cpp)
nimbus_test(lightning_render_test GPU LAYERS renderer SOURCES lightning_render_test.cpp)
nimbus_test(cloud_genera_test GPU LAYERS renderer SOURCES cloud_genera_test.cpp)
nimbus_test(profile_cli_test GPU RUNS_BINARY LAYERS io SOURCES profile_cli_test.cpp)
nimbus_test(weather_states_test LAYERS io SOURCES weather_states_test.cpp)
nimbus_test(weather_transition_test GPU RUNS_BINARY LAYERS renderer SOURCES weather_transition_test.cpp)
target_link_libraries(weather_transition_test PRIVATE nimbus_shaders)

# ---- layering: what the build enforces, checked ----------------------------------------------
# A file of the vk layer cannot include the renderer: vk's include tree has no renderer folder.
# The second test is the control: the same probe sees vk itself.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/layer_probe_up.cpp "#include \"renderer/renderer.h\"\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/layer_probe_own.cpp "#include \"vk/image_desc.h\"\n")
add_test(NAME Layers.VkCannotIncludeTheRenderer
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${NIMBUS_LAYER_TREES}/vk
          ${CMAKE_CURRENT_BINARY_DIR}/layer_probe_up.cpp)
set_tests_properties(Layers.VkCannotIncludeTheRenderer PROPERTIES
  PASS_REGULAR_EXPRESSION "renderer/renderer.h: No such file")
add_test(NAME Layers.VkIncludesItself
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${NIMBUS_LAYER_TREES}/vk
          ${CMAKE_CURRENT_BINARY_DIR}/layer_probe_own.cpp)
# The GPU-free tests of the graph and the scene files contain no Dear ImGui code (Debian's libimgui
# is static) and import no GLFW symbol; the panel test, which draws ImGui, is the control that nm
# sees them.
add_test(NAME Layers.GpuFreeTestsLinkNoWindowOrUiLibrary
  COMMAND sh -c "nm -C \"$1\" | grep -q 'ImGui::' && ! nm -C \"$2\" \"$3\" | grep -E 'ImGui::| glfw'"
          sh $<TARGET_FILE:scene_panel_test> $<TARGET_FILE:graph_plan_test> $<TARGET_FILE:scene_test>)
nimbus_test(reference_test GPU LAYERS renderer SOURCES reference_test.cpp)
nimbus_test(reference_cli_test GPU RUNS_BINARY LAYERS io SOURCES reference_cli_test.cpp)
