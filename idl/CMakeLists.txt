# Message types. The .msg files are the ROS-facing definitions (their trailing
# "# name [unit], ..." comments feed the CSV exporter); each .idl beside it is
# the same type in rosidl's IDL layout, from which fastddsgen generates the C++
# types and their PubSubTypes at build time. A test keeps .msg and .idl equal.
#
# fastddsgen regenerates every included IDL on each run, so all IDLs go through
# ONE invocation (per-file rules would race in parallel builds). It writes its
# output flat into one folder; the copies below put each file under
# <package>/msg/ so that the generated `#include "builtin_interfaces/msg/Time.h"`
# resolves, as with rosidl.
set(FAHV_IDL_FILES
  builtin_interfaces/msg/Time.idl
  rosgraph_msgs/msg/Clock.idl
  fahv_msgs/msg/PlantState.idl
  fahv_msgs/msg/Reference.idl
  fahv_msgs/msg/Control.idl
  fahv_msgs/msg/PlantStateBatch.idl
  fahv_msgs/msg/ControlBatch.idl
  fahv_msgs/msg/ReferenceBatch.idl)

set(FAHV_IDL_GEN_DIR ${CMAKE_BINARY_DIR}/idl_gen)
set(fahv_idl_flat_dir ${FAHV_IDL_GEN_DIR}/_fastddsgen)

set(fahv_idl_sources)
set(fahv_idl_headers)
set(fahv_idl_depends)
set(fahv_idl_copy_commands)
foreach(idl IN LISTS FAHV_IDL_FILES)
  get_filename_component(sub ${idl} DIRECTORY)
  get_filename_component(name ${idl} NAME_WE)
  set(dest ${FAHV_IDL_GEN_DIR}/${sub})
  list(APPEND fahv_idl_depends ${CMAKE_CURRENT_SOURCE_DIR}/${idl})
  list(APPEND fahv_idl_sources ${dest}/${name}.cxx ${dest}/${name}PubSubTypes.cxx)
  list(APPEND fahv_idl_headers ${dest}/${name}.h ${dest}/${name}PubSubTypes.h)
  list(APPEND fahv_idl_copy_commands
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dest}
    COMMAND ${CMAKE_COMMAND} -E copy
      ${fahv_idl_flat_dir}/${name}.h ${fahv_idl_flat_dir}/${name}.cxx
      ${fahv_idl_flat_dir}/${name}PubSubTypes.h ${fahv_idl_flat_dir}/${name}PubSubTypes.cxx
      ${dest}/)
endforeach()

add_custom_command(
  OUTPUT ${fahv_idl_sources} ${fahv_idl_headers}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${fahv_idl_flat_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fahv_idl_flat_dir}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -typeros2 -replace -d ${fahv_idl_flat_dir}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${FAHV_IDL_FILES}
  ${fahv_idl_copy_commands}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${fahv_idl_depends}
  COMMENT "fastddsgen: generating C++ types for ${FAHV_IDL_FILES}"
  VERBATIM)

# Generated code: compiled without fahv_warnings; its include dir is SYSTEM so
# that our targets are not warned about it either.
add_library(fahv_msgs STATIC ${fahv_idl_sources} ${fahv_idl_headers})
add_library(fahv::msgs ALIAS fahv_msgs)
target_include_directories(fahv_msgs SYSTEM PUBLIC ${FAHV_IDL_GEN_DIR})
target_link_libraries(fahv_msgs PUBLIC fastrtps fastcdr)
set_target_properties(fahv_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Where the message definitions live, for the .msg/.idl consistency test and
# for the recorder (MCAP schemas are the .msg text).
set(FAHV_IDL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "Folder of the .msg and .idl files")
