# Runs ldd on each of BINARIES and fails if any shared library whose name
# matches FORBIDDEN (a regex) is linked; with EXPECT_PRESENT=ON it fails unless
# every binary links one (the control that shows the check can see them).
#   cmake -DBINARIES="a;b" -DFORBIDDEN="ipopt|sdp|slicot" [-DEXPECT_PRESENT=ON] -P this
foreach(bin IN LISTS BINARIES)
  if(NOT EXISTS "${bin}")
    message(FATAL_ERROR "${bin}: not built")
  endif()
  execute_process(COMMAND ldd "${bin}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${bin} failed (${rc})")
  endif()
  string(REGEX MATCHALL "[^\n]*lib[^ \n]*(${FORBIDDEN})[^ \n]*\\.so[^\n]*" hits "${out}")
  if(EXPECT_PRESENT)
    if(NOT hits)
      message(FATAL_ERROR "${bin}: expected a shared library matching '${FORBIDDEN}', ldd shows none:\n${out}")
    endif()
    message(STATUS "${bin}: links ${hits}")
  elseif(hits)
    message(FATAL_ERROR "${bin}: links an optimizer library (${FORBIDDEN}):\n${hits}")
  else()
    message(STATUS "${bin}: no shared library matching '${FORBIDDEN}'")
  endif()
endforeach()
