# msg_to_idl.cmake: writes each ROS 2 .msg file as the .idl file rosidl would
# write for it, so that the .msg files are the one definition of the message
# types (fastddsgen reads only .idl). idl/CMakeLists.txt runs it at build time:
#
#   cmake -DMSG_ROOT=<dir> "-DMSG_FILES=<pkg>/msg/<Type>.msg;..." -DIDL_ROOT=<dir>
#         -P msg_to_idl.cmake
#
# It writes <IDL_ROOT>/<pkg>/msg/<Type>.idl for each file of MSG_FILES (paths
# relative to MSG_ROOT), leaves a file untouched when its text is unchanged,
# and deletes every other <IDL_ROOT>/*/msg/*.idl, so that the folder holds
# exactly the types of MSG_FILES.
#
# What it reads, with rosidl's rules (rosidl_adapter/parser.py): one field a
# line, "TYPE NAME", the type at the start of the line; TYPE a primitive, a
# message type "pkg/Type" or "Type" (same package) that MSG_FILES defines, or
# either as a fixed-size array TYPE[N]; "#" comments and blank lines. Package,
# type and field names must match rosidl's patterns, so what builds here also
# builds as a ROS 2 package. Not supported, each an error naming the file, the
# line, the value and what was expected: strings, unbounded and bounded arrays
# (fahvsim's messages are fixed-size, see README), constants, default values
# and the ROS 1 types time and duration.
#
# Types map as rosidl_adapter maps them (MSG_TYPE_TO_IDL: float64 -> double,
# float32 -> float, bool -> boolean, byte -> octet, char -> uint8, intN/uintN
# unchanged), nested types become pkg::msg::Type with an #include of
# "pkg/msg/Type.idl", and a message without fields gets rosidl's placeholder
# member. Two deliberate differences from rosidl's output: arrays are declared
# inline (double u[2];) where rosidl declares a typedef (double__2 u;), the same
# IDL type and CDR layout but fastddsgen would emit each typedef as a C++ alias
# in our headers; and comments are not carried over (fastddsgen ignores them).
#
# All errors of all files are printed, one per line as "<file>:<line>: error:
# ...", before the script fails; no .idl file is written unless all are valid.
cmake_minimum_required(VERSION 3.25)

foreach(var MSG_ROOT MSG_FILES IDL_ROOT)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "msg_to_idl.cmake: -D${var}=... is required (see the comment at the top).")
  endif()
endforeach()

# rosidl_adapter's MSG_TYPE_TO_IDL, without string and wstring (not fixed-size).
set(_idl_bool boolean)
set(_idl_byte octet)
set(_idl_char uint8)
set(_idl_int8 int8)
set(_idl_uint8 uint8)
set(_idl_int16 int16)
set(_idl_uint16 uint16)
set(_idl_int32 int32)
set(_idl_uint32 uint32)
set(_idl_int64 int64)
set(_idl_uint64 uint64)
set(_idl_float32 float)
set(_idl_float64 double)
set(_primitives bool byte char int8 uint8 int16 uint16 int32 uint32 int64 uint64 float32 float64)
string(REPLACE ";" ", " _primitives_text "${_primitives}")

# IDL 4.2 keywords (section 7.2.4; identifiers that collide with one, ignoring
# case, are illegal; fastddsgen fails on them with a parse error about the
# .idl, not the .msg), the lower-case ones a rosidl field name can spell.
set(_idl_keywords
  abstract any alias attribute bitfield bitmask bitset boolean case char component
  connector const consumes context custom default double exception emits enum
  eventtype factory false finder fixed float getraises getter home import in inout
  int8 int16 int32 int64 interface local long manages map mirrorport module multiple
  native object octet oneway out primarykey private port porttype provides public
  publishes raises readonly setraises setter sequence short string struct supports
  switch true truncatable typedef typeid typename typeprefix uint8 uint16 uint32
  uint64 union unsigned uses valuebase valuetype void wchar wstring)

# rosidl's VALID_PACKAGE_NAME_PATTERN (also its field name pattern) and
# VALID_MESSAGE_NAME_PATTERN; CMake regexes have no look-ahead, so the "no __"
# and "no trailing _" parts are separate tests.
function(_is_valid_lower_name name out)
  if(name MATCHES "^[a-z][a-z0-9_]*$" AND NOT name MATCHES "__" AND NOT name MATCHES "_$")
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()
set(_lower_name_rule "a lower-case letter, then lower-case letters, digits and single underscores, not ending with one (rosidl's ^[a-z][a-z0-9_]*$ without __ or a trailing _)")
set(_type_name_rule "an upper-case letter, then letters and digits (rosidl's ^[A-Z][A-Za-z0-9]*$)")

# Errors are collected, so that one run reports all of them.
set(_errors "")
set(_error_count 0)
function(_error where text)
  math(EXPR n "${_error_count} + 1")
  set(_error_count ${n} PARENT_SCOPE)
  set(_errors "${_errors}${where}: error: ${text}\n" PARENT_SCOPE)
endfunction()

# Pass 1: every file's package and type name, so that fields can refer to any type of MSG_FILES.
set(_known_types "")
foreach(rel IN LISTS MSG_FILES)
  set(path "${MSG_ROOT}/${rel}")
  if(NOT rel MATCHES "^([^/]+)/msg/([^/]+)\\.msg$")
    _error("${path}" "the path '${rel}' is not a message file; expected <package>/msg/<Type>.msg")
    continue()
  endif()
  set(pkg "${CMAKE_MATCH_1}")
  set(type "${CMAKE_MATCH_2}")
  _is_valid_lower_name("${pkg}" ok)
  if(NOT ok)
    _error("${path}" "the package name '${pkg}' is invalid; expected ${_lower_name_rule}")
  endif()
  if(NOT type MATCHES "^[A-Z][A-Za-z0-9]*$")
    _error("${path}" "the message name '${type}' is invalid; expected ${_type_name_rule}")
  endif()
  if(NOT EXISTS "${path}")
    _error("${path}" "the file does not exist")
    continue()
  endif()
  if("${pkg}/${type}" IN_LIST _known_types)
    _error("${path}" "the type '${pkg}/${type}' is given twice")
    continue()
  endif()
  list(APPEND _known_types "${pkg}/${type}")
  set(_file_of_${pkg}/${type} "${path}")
endforeach()

# Pass 2: the fields of each file, into the IDL text of its struct.
foreach(rel IN LISTS MSG_FILES)
  if(NOT rel MATCHES "^([^/]+)/msg/([^/]+)\\.msg$")
    continue()
  endif()
  set(pkg "${CMAKE_MATCH_1}")
  set(type "${CMAKE_MATCH_2}")
  set(self "${pkg}/${type}")
  if(NOT DEFINED _file_of_${self})
    continue()
  endif()
  set(path "${_file_of_${self}}")
  file(READ "${path}" content)
  string(REPLACE "\t" " " content "${content}")

  set(members "")
  set(field_names "")
  set(includes "")
  set(_deps_of_${self} "")
  set(lineno 0)
  set(rest "${content}")
  # Lines are cut one by one with string(FIND), never through a CMake list, so
  # that ';', '[' and ']' in comments cannot split or join lines.
  while(NOT rest STREQUAL "")
    string(FIND "${rest}" "\n" nl)
    if(nl EQUAL -1)
      set(line "${rest}")
      set(rest "")
    else()
      string(SUBSTRING "${rest}" 0 ${nl} line)
      math(EXPR next "${nl} + 1")
      string(SUBSTRING "${rest}" ${next} -1 rest)
    endif()
    math(EXPR lineno "${lineno} + 1")
    set(where "${path}:${lineno}")

    string(FIND "${line}" "#" hash)
    if(NOT hash EQUAL -1)
      string(SUBSTRING "${line}" 0 ${hash} line)
    endif()
    string(REGEX REPLACE "[ \r]+$" "" line "${line}")
    if(line STREQUAL "")
      continue()  # blank or comment line
    endif()
    if(line MATCHES "^ ")
      string(STRIP "${line}" stripped)
      _error("${where}" "'${stripped}' starts with white space; expected the type at the start of the line, as rosidl requires")
      continue()
    endif()
    if(NOT line MATCHES "^([^ ]+) +(.+)$")
      _error("${where}" "'${line}' has no field name; expected 'TYPE NAME'")
      continue()
    endif()
    set(type_string "${CMAKE_MATCH_1}")
    set(decl "${CMAKE_MATCH_2}")
    if(decl MATCHES "=")
      _error("${where}" "'${line}' is a constant, which is not supported; expected a field 'TYPE NAME'")
      continue()
    endif()
    if(decl MATCHES "^([^ ]+) +(.+)$")
      _error("${where}" "'${line}' gives the default value '${CMAKE_MATCH_2}', which is not supported; expected 'TYPE NAME' alone")
      continue()
    endif()
    set(name "${decl}")

    # TYPE[N]
    set(base "${type_string}")
    set(suffix "")
    if(type_string MATCHES "\\]$")
      string(FIND "${type_string}" "[" open REVERSE)
      if(open EQUAL -1)
        _error("${where}" "the type '${type_string}' ends with ']' but has no '['; expected TYPE or TYPE[N]")
        continue()
      endif()
      string(SUBSTRING "${type_string}" 0 ${open} base)
      math(EXPR size_begin "${open} + 1")
      string(LENGTH "${type_string}" len)
      math(EXPR size_len "${len} - ${size_begin} - 1")
      string(SUBSTRING "${type_string}" ${size_begin} ${size_len} size)
      if(size STREQUAL "")
        _error("${where}" "the unbounded array '${type_string}' is not supported (fahvsim's messages are fixed-size); expected a fixed-size array TYPE[N]")
        continue()
      endif()
      if(size MATCHES "^<=")
        _error("${where}" "the bounded array '${type_string}' is not supported (fahvsim's messages are fixed-size); expected a fixed-size array TYPE[N]")
        continue()
      endif()
      # Leading zeros are allowed, as by rosidl's int(); at most 9 digits keeps math() in range.
      string(REGEX REPLACE "^0+([0-9])" "\\1" size_digits "${size}")
      if(NOT size_digits MATCHES "^[1-9][0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?[0-9]?$")
        _error("${where}" "the array size '${size}' of '${type_string}' is invalid; expected an integer from 1 to 999999999")
        continue()
      endif()
      set(suffix "[${size_digits}]")
    endif()

    # The base type.
    if(base IN_LIST _primitives)
      set(idl_type "${_idl_${base}}")
    elseif(base MATCHES "^w?string(<=.*)?$")
      _error("${where}" "the string type '${base}' is not supported (fahvsim's messages are fixed-size); expected a primitive such as uint8[N] or a message type")
      continue()
    elseif(base STREQUAL "time" OR base STREQUAL "duration")
      _error("${where}" "the ROS 1 type '${base}' is not supported; expected builtin_interfaces/Time or builtin_interfaces/Duration")
      continue()
    else()
      string(REPLACE "/" ";" parts "${base}")
      list(LENGTH parts nparts)
      if(nparts EQUAL 1)
        set(dep_pkg "${pkg}")
        set(dep_type "${base}")
      elseif(nparts EQUAL 2 AND NOT base MATCHES "^/" AND NOT base MATCHES "/$")
        list(GET parts 0 dep_pkg)
        list(GET parts 1 dep_type)
      else()
        _error("${where}" "the type '${base}' is invalid; expected a primitive, 'Type' or 'package/Type' (a .msg file names no 'msg/' part)")
        continue()
      endif()
      _is_valid_lower_name("${dep_pkg}" ok)
      if(NOT ok)
        _error("${where}" "the package name '${dep_pkg}' of the type '${base}' is invalid; expected ${_lower_name_rule}")
        continue()
      endif()
      if(NOT dep_type MATCHES "^[A-Z][A-Za-z0-9]*$")
        _error("${where}" "'${base}' is neither a primitive type nor a valid message type name; expected a primitive (${_primitives_text}) or a message type of ${_type_name_rule}")
        continue()
      endif()
      set(dep "${dep_pkg}/${dep_type}")
      if(dep STREQUAL self)
        _error("${where}" "the type '${self}' contains itself, which has no fixed size; expected another type")
        continue()
      endif()
      if(NOT dep IN_LIST _known_types)
        string(REPLACE ";" ", " known "${_known_types}")
        _error("${where}" "the type '${dep}' is not defined by any of the .msg files; expected one of: ${known}")
        continue()
      endif()
      set(idl_type "${dep_pkg}::msg::${dep_type}")
      list(APPEND includes "${dep_pkg}/msg/${dep_type}.idl")
      list(APPEND _deps_of_${self} "${dep}")
      set(_dep_line_${self}/${dep} "${where}")
    endif()

    # The field name.
    _is_valid_lower_name("${name}" ok)
    if(NOT ok)
      _error("${where}" "the field name '${name}' is invalid; expected ${_lower_name_rule}")
      continue()
    endif()
    if(name IN_LIST _idl_keywords)
      _error("${where}" "the field name '${name}' is an IDL keyword; expected another name")
      continue()
    endif()
    if(name IN_LIST field_names)
      _error("${where}" "the field name '${name}' is used twice; expected each field once")
      continue()
    endif()
    list(APPEND field_names "${name}")
    string(APPEND members "      ${idl_type} ${name}${suffix};\n")
  endwhile()

  if(members STREQUAL "")
    # What rosidl declares for a message without fields (IDL structs cannot be empty).
    set(members "      boolean structure_needs_at_least_one_member;\n")
  endif()
  set(text "// Generated from ${rel} by idl/msg_to_idl.cmake at build time; edit the .msg file.\n")
  if(includes)
    list(REMOVE_DUPLICATES includes)
    list(SORT includes)  # rosidl sorts them too
    foreach(inc IN LISTS includes)
      string(APPEND text "#include \"${inc}\"\n")
    endforeach()
  endif()
  string(APPEND text "\nmodule ${pkg} {\n  module msg {\n    struct ${type} {\n${members}    };\n  };\n};\n")
  set(_idl_of_${self} "${text}")
endforeach()

# A type may not contain itself through other types (no fixed size, and
# fastddsgen cannot order the structs). Resolve types whose nested types are
# all resolved until nothing changes; what is left is in or behind a cycle.
set(_resolved "")
set(_pending "${_known_types}")
set(progress TRUE)
while(progress AND _pending)
  set(progress FALSE)
  set(still "")
  foreach(t IN LISTS _pending)
    set(ready TRUE)
    foreach(d IN LISTS _deps_of_${t})
      if(NOT d IN_LIST _resolved)
        set(ready FALSE)
        break()
      endif()
    endforeach()
    if(ready)
      list(APPEND _resolved "${t}")
      set(progress TRUE)
    else()
      list(APPEND still "${t}")
    endif()
  endforeach()
  set(_pending "${still}")
endwhile()
string(REPLACE ";" ", " _pending_text "${_pending}")
foreach(t IN LISTS _pending)
  foreach(d IN LISTS _deps_of_${t})
    if(d IN_LIST _pending)
      _error("${_dep_line_${t}/${d}}" "the type '${d}' is in or contains a cycle of nested types (among ${_pending_text}), which has no fixed size; expected types that do not contain themselves")
      break()
    endif()
  endforeach()
endforeach()

if(_error_count GREATER 0)
  # Printed as they are (message(FATAL_ERROR) would rewrap them), one error a line.
  string(REGEX REPLACE "\n$" "" _errors "${_errors}")
  message(NOTICE "${_errors}")
  message(FATAL_ERROR "msg_to_idl.cmake: ${_error_count} error(s) in the .msg files above; no .idl file written.")
endif()

set(written "")
foreach(rel IN LISTS MSG_FILES)
  string(REGEX REPLACE "\\.msg$" ".idl" out_rel "${rel}")
  string(REGEX REPLACE "/msg/([^/]+)\\.msg$" "/\\1" self "${rel}")
  set(out "${IDL_ROOT}/${out_rel}")
  list(APPEND written "${out}")
  set(old "")
  if(EXISTS "${out}")
    file(READ "${out}" old)
  endif()
  if(NOT "${old}" STREQUAL "${_idl_of_${self}}")
    file(WRITE "${out}" "${_idl_of_${self}}")
  endif()
endforeach()
file(GLOB existing "${IDL_ROOT}/*/msg/*.idl")
foreach(f IN LISTS existing)
  if(NOT f IN_LIST written)
    file(REMOVE "${f}")
  endif()
endforeach()
