# Runs BIN with ARGS ('|'-separated) and fails unless it exits with CODE and its output (stdout
# and stderr together) matches REGEX. Used by the e2e tests that drive the `cautery` binary.
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${BIN}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT "${rc}" STREQUAL "${CODE}")
  message(FATAL_ERROR "expected exit code ${CODE}, got ${rc}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
