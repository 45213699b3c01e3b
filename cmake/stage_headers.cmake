# Installs the public headers under <prefix>/include/cautery/ (run by `cmake --install`):
# core/x.h becomes cautery/x.h and io/x.h becomes cautery/io/x.h, and the headers' own
# includes ("core/x.h", "io/x.h") are rewritten to those names, so that a user writes
# #include <cautery/solver.h> and no header of the package collides with another project's
# core/ or io/. Variables: SRC (the source tree), DEST (the include directory).
foreach(pair "core;" "io;io/")
  list(GET pair 0 dir)
  list(LENGTH pair n)
  set(sub "")
  if(n GREATER 1)
    list(GET pair 1 sub)
  endif()
  file(GLOB headers "${SRC}/${dir}/*.h")
  foreach(header ${headers})
    get_filename_component(name "${header}" NAME)
    if(name MATCHES "^test_helpers\\.h$")
      continue()
    endif()
    file(READ "${header}" text)
    string(REGEX REPLACE "#include \"core/" "#include \"cautery/" text "${text}")
    string(REGEX REPLACE "#include \"io/" "#include \"cautery/io/" text "${text}")
    set(target "${DEST}/cautery/${sub}${name}")
    message(STATUS "Installing: ${target}")
    file(WRITE "${target}.tmp" "${text}")
    file(RENAME "${target}.tmp" "${target}")
  endforeach()
endforeach()
