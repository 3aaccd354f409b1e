# ctest -P script: including a fast method's header never pulls in the exact arithmetic
# (include/raykit/exact/, DESIGN.md section 1). Follows the raykit includes of each header
# recursively. Run with -DINCLUDE_DIR=<repository>/include.
cmake_policy(SET CMP0057 NEW)
set(fast_headers
  raykit/triangle/moller_trumbore.hpp
  raykit/triangle/watertight.hpp
  raykit/triangle/projected.hpp
  raykit/plane/naive.hpp
  raykit/polygon/projected.hpp
  raykit/polygon/triangulated.hpp
  raykit/sphere/naive.hpp
  raykit/sphere/stable.hpp)
foreach(start IN LISTS fast_headers)
  set(pending "${start}")
  set(seen "")
  while(pending)
    list(POP_FRONT pending header)
    if(header IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${header}")
    if(header MATCHES "^raykit/exact/")
      message(FATAL_ERROR "${start} includes ${header} (through ${seen})")
    endif()
    if(NOT EXISTS "${INCLUDE_DIR}/${header}")
      message(FATAL_ERROR "${start}: ${header} not found under ${INCLUDE_DIR}")
    endif()
    file(STRINGS "${INCLUDE_DIR}/${header}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"raykit/")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*$" "\\1" included "${line}")
      list(APPEND pending "${included}")
    endforeach()
  endwhile()
  list(LENGTH seen count)
  message(STATUS "${start}: ${count} raykit headers, none in exact/")
endforeach()
