# The git revision of the source tree, recorded in every output file (provenance). It is stamped at build time,
# not configure time, so that a binary built after a commit (without re-running cmake) names that commit:
#   adem_stamp_revision(TARGET TEMPLATE OUTPUT) runs cmake/WriteRevision.cmake before every build of TARGET; the
#   header is rewritten only when the revision changed, so an unchanged tree recompiles nothing.
set(ADEM_REVISION_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/WriteRevision.cmake)

function(adem_stamp_revision target template output)
  set(args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTEMPLATE=${template} -DOUTPUT=${output}
           -DPROJECT_VERSION=${PROJECT_VERSION})
  execute_process(COMMAND ${CMAKE_COMMAND} ${args} -P ${ADEM_REVISION_SCRIPT})  # present before the first build
  add_custom_target(${target}_revision COMMAND ${CMAKE_COMMAND} ${args} -P ${ADEM_REVISION_SCRIPT}
                    BYPRODUCTS ${output} COMMENT "" VERBATIM)
  add_dependencies(${target} ${target}_revision)
endfunction()
