find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB NIMBUS_TEST_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
nimbus_add_shader_library(nimbus_test_shaders NAMESPACE nimbus::test_shaders
  SOURCES ${NIMBUS_TEST_SHADER_SOURCES}
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# nimbus_test(<name> [GPU] <sources...>)
# Every GPU test runs with validation and synchronization validation; a message fails the test.
function(nimbus_test name)
  cmake_parse_arguments(ARG "GPU" "" "" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE nimbus_engine nimbus_test_shaders GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
  target_compile_definitions(${name} PRIVATE
    NIMBUS_BINARY="$<TARGET_FILE:nimbus>"
    NIMBUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NIMBUS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  if(NIMBUS_SANITIZE AND ARG_GPU)
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/engine/app/sanitizer_options.cpp)
  endif()
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT NIMBUS_VALIDATION=1 DISCOVERY_TIMEOUT 60
                       NO_PRETTY_VALUES)
endfunction()

nimbus_test(graph_plan_test graph_plan_test.cpp)
nimbus_test(shader_bindings_test shader_bindings_test.cpp)
nimbus_test(gpu_graph_test GPU gpu_graph_test.cpp)
nimbus_test(scene_test scene_test.cpp)
nimbus_test(cloud_math_test cloud_math_test.cpp)
nimbus_test(frame_params_test frame_params_test.cpp)
nimbus_test(gpu_params_layout_test gpu_params_layout_test.cpp)
target_link_libraries(gpu_params_layout_test PRIVATE nimbus_shaders)
nimbus_test(scene_panel_test scene_panel_test.cpp)
nimbus_test(render_test GPU render_test.cpp)
nimbus_test(temporal_test GPU temporal_test.cpp)
nimbus_test(profile_test GPU profile_test.cpp)
nimbus_test(demo_test GPU demo_test.cpp)
add_dependencies(demo_test nimbus)
add_dependencies(profile_test nimbus)
nimbus_test(image_writer_test image_writer_test.cpp)
nimbus_test(cli_test GPU cli_test.cpp)
add_dependencies(cli_test nimbus)
nimbus_test(frame_plan_test GPU frame_plan_test.cpp)
add_dependencies(frame_plan_test nimbus)
