# Layers as CMake libraries, and a build that refuses an include running up a layer.
#
#   nimbus_layer(<name> DIRS <folders> [USES <lower layers>] [LIBS <libraries>])
#
# makes the library nimbus_<name> from every .cpp in DIRS (folders relative to the source root;
# a layer of headers only becomes an INTERFACE library). USES names the layers it builds on, whose
# own USES come along. Each layer compiles against an include tree of its own in the build
# folder, holding links to exactly the folders of the layers it may use, so `#include
# "renderer/x.h"` in a vk file is a compile error ("No such file"), not a convention.
# A folder is linked under its last path component: engine/vk is included as "vk/...", passes
# as "passes/...", shaders/shared as "shared/...".

set(NIMBUS_LAYER_TREES ${CMAKE_BINARY_DIR}/layer-include)

# The folders a layer may include: its own and, transitively, those of every layer it uses.
function(_nimbus_layer_visible_dirs name out)
  get_property(dirs GLOBAL PROPERTY NIMBUS_LAYER_${name}_DIRS)
  get_property(uses GLOBAL PROPERTY NIMBUS_LAYER_${name}_USES)
  foreach(used IN LISTS uses)
    _nimbus_layer_visible_dirs(${used} used_dirs)
    list(APPEND dirs ${used_dirs})
  endforeach()
  list(REMOVE_DUPLICATES dirs)
  set(${out} ${dirs} PARENT_SCOPE)
endfunction()

# Compiles `target` against an include tree `tree_name` holding a link to each folder in ARGN.
function(_nimbus_include_tree target tree_name)
  set(tree ${NIMBUS_LAYER_TREES}/${tree_name})
  file(REMOVE_RECURSE ${tree})
  file(MAKE_DIRECTORY ${tree})
  foreach(dir IN LISTS ARGN)
    get_filename_component(leaf ${dir} NAME)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${tree}/${leaf} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PRIVATE ${tree})
endfunction()

function(nimbus_layer name)
  cmake_parse_arguments(ARG "" "" "DIRS;USES;LIBS" ${ARGN})
  foreach(used IN LISTS ARG_USES)
    if(NOT TARGET nimbus_${used})
      message(FATAL_ERROR "layer ${name} uses ${used}, which is not declared before it")
    endif()
  endforeach()
  set_property(GLOBAL PROPERTY NIMBUS_LAYER_${name}_DIRS ${ARG_DIRS})
  set_property(GLOBAL PROPERTY NIMBUS_LAYER_${name}_USES ${ARG_USES})
  set(sources "")
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  list(FILTER sources EXCLUDE REGEX "/sanitizer_options\\.cpp$")
  list(TRANSFORM ARG_USES PREPEND nimbus_ OUTPUT_VARIABLE used_targets)
  if(sources)
    add_library(nimbus_${name} STATIC ${sources})
    _nimbus_layer_visible_dirs(${name} visible)
    _nimbus_include_tree(nimbus_${name} ${name} ${visible})
    # PRIVATE: what a layer uses is its own business; static libraries still pass the link
    # on. A target that includes a library's headers itself links that library itself.
    target_link_libraries(nimbus_${name} PRIVATE ${used_targets} ${ARG_LIBS})
  else()
    add_library(nimbus_${name} INTERFACE)
    target_link_libraries(nimbus_${name} INTERFACE ${used_targets} ${ARG_LIBS})
  endif()
endfunction()

# Lets `target` (an executable, a test) include and link the given layers and those below them.
function(nimbus_use_layers target)
  set(dirs "")
  foreach(layer IN LISTS ARGN)
    _nimbus_layer_visible_dirs(${layer} visible)
    list(APPEND dirs ${visible})
  endforeach()
  list(REMOVE_DUPLICATES dirs)
  _nimbus_include_tree(${target} ${target} ${dirs})
  list(TRANSFORM ARGN PREPEND nimbus_ OUTPUT_VARIABLE targets)
  target_link_libraries(${target} PRIVATE ${targets})
endfunction()
