# ctest -P script: the core headers (include/raykit) never include Eigen, except eigen.hpp, the
# one header meant to (DESIGN.md section 2). Run with -DINCLUDE_DIR=<repository>/include.
file(GLOB_RECURSE headers "${INCLUDE_DIR}/raykit/*.hpp")
foreach(header IN LISTS headers)
  if(NOT header MATCHES "/raykit/eigen\\.hpp$")
    file(STRINGS "${header}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](Eigen/|raykit/eigen\\.hpp)")
    if(includes)
      message(FATAL_ERROR "${header} includes Eigen: ${includes}")
    endif()
  endif()
endforeach()
list(LENGTH headers count)
message(STATUS "${count} headers checked")
