# Installs the open-dis npm package for the interop tests: cmake -DNPM=<npm> -DDIR=<dir> -P this.
# A failure (no registry) is a warning, not a build error: the interop tests then fail with a
# message saying open-dis is missing, and the rest of the build and tests are unaffected.
execute_process(
  COMMAND ${NPM} install --prefix ${DIR} --no-audit --no-fund --no-save open-dis@1.3.6
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(WARNING "npm install open-dis@1.3.6 failed (${result}); DisInterop tests will fail:\n"
                  "${output}")
endif()
