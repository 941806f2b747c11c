# Controllers: the interface, the registry and one folder per controller.
# A new controller is a new folder here (picked up by the glob) plus one line
# in registry.cpp.
file(GLOB fahv_controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
fahv_add_module(control
  SOURCES controller.cpp adaptive_law.cpp registry.cpp ${fahv_controller_sources}
  DEPS fahv::model fahv::config fahv::gains)
