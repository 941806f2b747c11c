# libfahv: every piece of code that more than one program uses, one module a
# folder, one CMake target a module. Only fahv/transport includes Fast DDS.
#
#   config     strict YAML reading and the declared parameter schemas
#   app        around main(): exit codes, command line, stop flag, watchdog
#   model      the FAHV plant, Eq. 1, and its exact Jacobians (no integrator)
#   sim        integrators of the model over one control period (CVODE, ERK)
#   theorem1   Theorem 1 (Eq. 19) as a check in double precision, pure Eigen
#   gains      the gains file: format, reading, provenance, its mathematics re-checked
#   synthesis  trim, linearization, reference model, Theorem 1 LMI, gains
#   reference  command prefilter and reference model (Eq. 4), Cases I and II
#   control    controller interface, registry, ASMC (Eq. 24-25), baseline
#   flight     what a flight is, whatever carries it: its configuration, the
#              plant, reference and controller step logic, summary, metrics,
#              trace, and the whole loop in one process
#   transport  Fast DDS participants, topics and QoS (the only Fast DDS user)
#   recording  MCAP writer and reader, rosbag2 metadata
#   node       the flight over DDS: message conversion, peer guard, feeds,
#              the node command line (each node's loop is in its program folder)
#   campaign   campaigns over the uncertainty box (fahv_campaign)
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

foreach(module config app model sim theorem1 gains synthesis reference control flight transport recording node campaign)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fahv/${module}/CMakeLists.txt)
    add_subdirectory(fahv/${module})
  endif()
endforeach()
