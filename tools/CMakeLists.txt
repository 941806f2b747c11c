# Command-line tools for people: reports, recording inspection, export, plots.
foreach(tool model_report inprocess bag config)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
