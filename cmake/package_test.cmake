# Installs the build tree BUILD into WORK/prefix, then configures, builds and runs the consumer
# project CONSUMER against it with find_package(cautery VERSION) and nothing else on the path.
file(REMOVE_RECURSE "${WORK}")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix")
foreach(header cautery/solver.h cautery/tet_mesh.h cautery/manifold_validator.h cautery/io/mesh_io.h
    lib/cmake/cautery/cautery-config.cmake lib/cmake/cautery/cautery-config-version.cmake)
  string(REPLACE "cautery/" "include/cautery/" path "${header}")
  if(header MATCHES "^lib/")
    set(path "${header}")
  endif()
  if(NOT EXISTS "${WORK}/prefix/${path}")
    message(FATAL_ERROR "package test: the install has no ${path}")
  endif()
endforeach()
file(GLOB_RECURSE stray RELATIVE "${WORK}/prefix/include" "${WORK}/prefix/include/*")
foreach(f ${stray})
  if(NOT f MATCHES "^cautery/")
    message(FATAL_ERROR "package test: header installed outside include/cautery/: ${f}")
  endif()
endforeach()

run("configure the consumer" ${CMAKE_COMMAND} -S "${CONSUMER}" -B "${WORK}/consumer" -G "${GENERATOR}"
  -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
  -DCAUTERY_VERSION=${VERSION})
run("build the consumer" ${CMAKE_COMMAND} --build "${WORK}/consumer")
run("run the consumer" "${WORK}/consumer/consumer" "${WORK}/consumer/carved.vtk")
message(STATUS "${last_output}")
if(NOT last_output MATCHES "removed [0-9]+ tets, manifold")
  message(FATAL_ERROR "package test: unexpected consumer output:\n${last_output}")
endif()
