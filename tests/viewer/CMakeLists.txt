# Tests of the web viewer (docs/viewer), run with Node: unit tests of its modules, and an
# end-to-end test in headless chromium (Debian's, driven by playwright-core; both come
# from scripts/bootstrap) on an example freshly exported by `imp mesh`.
find_program(IMP_NODE node)
if(NOT IMP_NODE)
  message(STATUS "node not found: the viewer tests are not registered (scripts/bootstrap installs it)")
  return()
endif()

add_test(NAME viewer.unit
  COMMAND ${IMP_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/unit.test.mjs)

# The sample the browser opens: a real export when the imp executable is part of the
# build, else (while it is not) a generated torus of the same layout.
set(viewer_sample ${CMAKE_CURRENT_BINARY_DIR}/viewer-sample.glb)
if(TARGET imp)
  add_test(NAME viewer.export_sample
    COMMAND $<TARGET_FILE:imp> mesh ${PROJECT_SOURCE_DIR}/examples/hello.imp -o ${viewer_sample})
else()
  message(STATUS "viewer e2e: no imp executable in this build, the browser test opens a generated torus")
  add_test(NAME viewer.export_sample
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/make-fixture.mjs ${viewer_sample})
endif()
set_tests_properties(viewer.export_sample PROPERTIES FIXTURES_SETUP viewer_sample)

add_test(NAME viewer.e2e
  COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e.mjs
          --glb ${viewer_sample} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set_tests_properties(viewer.e2e PROPERTIES
  FIXTURES_REQUIRED viewer_sample
  SKIP_RETURN_CODE 77
  TIMEOUT 300)
