# Writes `#define TEXFILTER_GIT_COMMIT "<git describe --always --dirty>"` ("unknown" outside a git
# checkout or without git) to OUTPUT, rewriting the file only when the text changed so that a build
# without a new commit recompiles nothing. Run at every build by the git_commit target.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR commit STREQUAL "")
  set(commit unknown)
endif()
file(WRITE "${OUTPUT}.new" "#define TEXFILTER_GIT_COMMIT \"${commit}\"\n")
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
