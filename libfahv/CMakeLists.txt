# libfahv: every piece of code that more than one program uses, one module a
# folder, one CMake target a module. Only fahv/transport includes Fast DDS.
#
#   config     strict YAML reading: errors that name file, key and value
#   model      the FAHV plant, Eq. 1, and its exact Jacobians (no integrator)
#   sim        CVODE wrapper that integrates the model over one control period
#   synthesis  trim, linearization, reference model, Theorem 1 LMI, gains file
#   reference  command prefilter and reference model (Eq. 4), Cases I and II
#   control    controller interface, registry, ASMC (Eq. 24-25), baseline
#   loop       the lockstep step logic shared by the nodes and the in-process runner
#   lockstep   that logic over DDS: message conversion and each node's run loop
#   transport  Fast DDS participants, topics and QoS
#   recording  MCAP writer and reader
set(FAHV_LIB_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# fahv_add_module(name SOURCES ... DEPS ... [PRIVATE_DEPS ...]): one static
# library per module; PRIVATE_DEPS are used by its sources, not its headers.
function(fahv_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(fahv_${name} STATIC ${ARG_SOURCES})
  add_library(fahv::${name} ALIAS fahv_${name})
  target_include_directories(fahv_${name} PUBLIC ${FAHV_LIB_ROOT})
  target_link_libraries(fahv_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} fahv_warnings)
  set_target_properties(fahv_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

foreach(module config app model sim gains synthesis reference control run transport recording lockstep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fahv/${module}/CMakeLists.txt)
    add_subdirectory(fahv/${module})
  endif()
endforeach()
