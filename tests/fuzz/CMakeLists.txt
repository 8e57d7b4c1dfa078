# The scene-loader fuzzer (libFuzzer + ASan + UBSan; clang only): -DNIMBUS_FUZZ=ON builds
# `scene_fuzzer` from the scene loader's own sources (no GPU code, so it builds in seconds) and
# `scene.dict`, the dictionary generated from the key table. docs/reliability.md has the
# commands.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "NIMBUS_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_executable(scene_dictionary scene_dictionary.cpp)
target_include_directories(scene_dictionary PRIVATE ${PROJECT_SOURCE_DIR}/shaders)
set(NIMBUS_SCENE_DICT ${CMAKE_CURRENT_BINARY_DIR}/scene.dict)
add_custom_command(OUTPUT ${NIMBUS_SCENE_DICT}
  COMMAND scene_dictionary ${NIMBUS_SCENE_DICT}
  DEPENDS scene_dictionary
  COMMENT "Generating the fuzzer's scene dictionary from the key table")
add_custom_target(scene_fuzzer_dict DEPENDS ${NIMBUS_SCENE_DICT})

add_executable(scene_fuzzer scene_fuzzer.cpp
  ${PROJECT_SOURCE_DIR}/engine/io/scene.cpp
  ${PROJECT_SOURCE_DIR}/engine/io/input_file.cpp)
target_include_directories(scene_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(scene_fuzzer PRIVATE nimbus_scenes nlohmann_json::nlohmann_json)
set(NIMBUS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
target_compile_options(scene_fuzzer PRIVATE ${NIMBUS_FUZZ_FLAGS} -O1 -g)
target_link_options(scene_fuzzer PRIVATE ${NIMBUS_FUZZ_FLAGS})
add_dependencies(scene_fuzzer scene_fuzzer_dict)
