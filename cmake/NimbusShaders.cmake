# Build-time SPIR-V: every compute shader is compiled with glslc (Vulkan 1.3, warnings as errors),
# checked with spirv-val, reflected with spirv-cross (JSON: descriptor sets, bindings and types,
# push-constant block), and embedded with its reflection in a static library, so the executable
# never looks for .spv files at run time and the render graph can check each pass's declarations
# against its shader without a GPU. glslc writes a depfile, so editing a shared .glsl include
# rebuilds exactly the shaders that include it.

find_program(NIMBUS_GLSLC glslc REQUIRED)
find_program(NIMBUS_SPIRV_VAL spirv-val REQUIRED)
find_program(NIMBUS_SPIRV_CROSS spirv-cross REQUIRED)

# nimbus_add_shader_library(<target> NAMESPACE <c++ namespace> SOURCES <.comp...>
#                           [INCLUDE_DIRS <dir...>])
# Creates <target>, a static library with `std::span<const uint32_t> <namespace>::spirv(name)`
# and `std::string_view <namespace>::reflection(name)` (spirv-cross --reflect JSON), where name
# is the shader's file name without extension.
function(nimbus_add_shader_library target)
  cmake_parse_arguments(ARG "" "NAMESPACE" "SOURCES;INCLUDE_DIRS" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${target})
  file(MAKE_DIRECTORY ${out_dir})
  set(include_flags "")
  foreach(dir ${ARG_INCLUDE_DIRS})
    list(APPEND include_flags -I${dir})
  endforeach()
  set(flags --target-env=vulkan1.3 -Werror -O ${include_flags})

  set(generated "")
  set(table_entries "")
  set(array_defs "")
  foreach(src ${ARG_SOURCES})
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME_WE)
    set(spv ${out_dir}/${name}.spv)
    set(words ${out_dir}/${name}.spv.inc)
    set(reflection ${out_dir}/${name}.json)
    add_custom_command(
      OUTPUT ${spv} ${words} ${reflection} ${reflection}.inc
      COMMAND ${NIMBUS_GLSLC} ${flags} -MD -MF ${spv}.d -MT ${spv} -o ${spv} ${abs}
      COMMAND ${NIMBUS_SPIRV_VAL} --target-env vulkan1.3 ${spv}
      COMMAND ${NIMBUS_GLSLC} ${flags} -mfmt=num -o ${words} ${abs}
      COMMAND ${NIMBUS_SPIRV_CROSS} ${spv} --reflect --output ${reflection}
      COMMAND ${CMAKE_COMMAND} -DIN=${reflection} -DOUT=${reflection}.inc
              -P ${PROJECT_SOURCE_DIR}/cmake/wrap_raw_string.cmake
      DEPENDS ${abs} ${PROJECT_SOURCE_DIR}/cmake/wrap_raw_string.cmake
      DEPFILE ${spv}.d
      COMMENT "SPIR-V ${name}"
      VERBATIM)
    list(APPEND generated ${spv} ${words} ${reflection} ${reflection}.inc)
    string(APPEND array_defs "const uint32_t k_${name}[] = {\n#include \"${name}.spv.inc\"\n};\n")
    string(APPEND array_defs "const char k_${name}_reflection[] =\n#include \"${name}.json.inc\"\n;\n")
    string(APPEND table_entries
           "    {\"${name}\", std::span<const uint32_t>(k_${name}), k_${name}_reflection},\n")
  endforeach()

  set(NIMBUS_SHADER_NAMESPACE ${ARG_NAMESPACE})
  set(NIMBUS_SHADER_ARRAYS ${array_defs})
  set(NIMBUS_SHADER_TABLE ${table_entries})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/shader_registry.cpp.in ${out_dir}/registry.cpp @ONLY)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/shader_registry.h.in
                 ${out_dir}/include/${target}.h @ONLY)

  add_library(${target} STATIC ${out_dir}/registry.cpp ${generated})
  set_source_files_properties(${generated} PROPERTIES HEADER_FILE_ONLY ON GENERATED ON)
  target_include_directories(${target} PRIVATE ${out_dir} PUBLIC ${out_dir}/include)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# nimbus_embed_text(<target> NAMESPACE <ns> FILES <file...>)
# Embeds text files (scenes) as string_views: `<ns>::text(name)`, name = file name without
# extension; `<ns>::names()` lists them. Re-configures when a file changes.
function(nimbus_embed_text target)
  cmake_parse_arguments(ARG "" "NAMESPACE" "FILES" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${target})
  set(entries "")
  foreach(f ${ARG_FILES})
    get_filename_component(abs ${f} ABSOLUTE)
    get_filename_component(name ${f} NAME_WE)
    file(READ ${abs} content)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${abs})
    string(APPEND entries "    {\"${name}\", R\"nimbus_embed(${content})nimbus_embed\"},\n")
  endforeach()
  set(NIMBUS_TEXT_NAMESPACE ${ARG_NAMESPACE})
  set(NIMBUS_TEXT_ENTRIES ${entries})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/embedded_text.cpp.in ${out_dir}/embedded.cpp @ONLY)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/embedded_text.h.in ${out_dir}/include/${target}.h
                 @ONLY)
  add_library(${target} STATIC ${out_dir}/embedded.cpp)
  target_include_directories(${target} PUBLIC ${out_dir}/include)
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()
