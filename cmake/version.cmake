# Writes version.hpp from version.hpp.in with the current `git describe`, at
# build time so that result files never carry a stale commit. Rewrites the
# file only when the text changes, so an unchanged tree rebuilds nothing.
# Inputs: SOURCE_DIR, INPUT, OUTPUT, PROJECT_VERSION.
execute_process(
  COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY "${SOURCE_DIR}"
  OUTPUT_VARIABLE GAITLAB_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT GAITLAB_GIT_DESCRIBE)
  set(GAITLAB_GIT_DESCRIBE "no git")
endif()
configure_file("${INPUT}" "${OUTPUT}.new" @ONLY)
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
