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

# The sample the browser opens: an example freshly exported by `imp mesh` once the imp
# executable has that command (its mesh.cpp is built in), else a generated torus of the
# same layout.
set(viewer_sample ${CMAKE_CURRENT_BINARY_DIR}/viewer-sample.glb)
# A part with flat faces, fillets and holes: curvature of both signs, and some vertices
# where it is undefined.
set(viewer_example ${PROJECT_SOURCE_DIR}/examples/machined_part.imp)
set(imp_can_mesh OFF)
if(TARGET imp)
  get_target_property(imp_sources imp SOURCES)
  list(FILTER imp_sources INCLUDE REGEX "(^|/)mesh\\.cpp$")
  if(imp_sources)
    set(imp_can_mesh ON)
  endif()
endif()
if(imp_can_mesh)
  add_test(NAME viewer.export_sample
    COMMAND $<TARGET_FILE:imp> mesh ${viewer_example} -o ${viewer_sample})
else()
  message(STATUS "viewer tests: imp has no mesh command yet, the browser opens a generated torus")
  add_test(NAME viewer.export_sample
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/make-fixture.mjs ${viewer_sample})
endif()
set_tests_properties(viewer.export_sample PROPERTIES FIXTURES_SETUP viewer_sample)

# The viewer's colours must be the exporter's, sample for sample: compare its colormaps
# with the C++ ones, and recolour the exported sample to see it reproduce its COLOR_0.
# The browser test holds pixels to the C++ colormaps too.
set(viewer_reference)
if(TARGET imp_export)
  add_executable(viewer_colormap_samples colormap_samples.cpp)
  target_link_libraries(viewer_colormap_samples PRIVATE imp_export)
  add_test(NAME viewer.colormaps_match_export
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/match-export.mjs
            --samples $<TARGET_FILE:viewer_colormap_samples>)
  set(viewer_reference --colormap-samples $<TARGET_FILE:viewer_colormap_samples>)
endif()

add_test(NAME viewer.e2e
  COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e.mjs
          --glb ${viewer_sample} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/e2e ${viewer_reference})
set_tests_properties(viewer.e2e PROPERTIES
  FIXTURES_REQUIRED viewer_sample
  SKIP_RETURN_CODE 77
  TIMEOUT 300)
# imp's export has the automatic range, which the viewer's rule finds again from the
# file's curvature; the generated torus has its extent.
set(viewer_sample_range)
if(imp_can_mesh)
  set(viewer_sample_range --auto-range)
endif()
# The same example compressed (--compress): the viewer's loader decodes it to the plain
# file's mesh, and the browser shows it as it shows the plain one.
if(imp_can_mesh)
  set(viewer_compressed ${CMAKE_CURRENT_BINARY_DIR}/viewer-sample-compressed.glb)
  add_test(NAME viewer.export_compressed
    COMMAND $<TARGET_FILE:imp> mesh ${viewer_example} -o ${viewer_compressed} --compress --quiet)
  set_tests_properties(viewer.export_compressed PROPERTIES FIXTURES_SETUP viewer_compressed)
  add_test(NAME viewer.compressed_matches_plain
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/compressed.mjs ${viewer_sample} ${viewer_compressed})
  set_tests_properties(viewer.compressed_matches_plain PROPERTIES FIXTURES_REQUIRED "viewer_sample;viewer_compressed")
  add_test(NAME viewer.e2e_compressed
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e.mjs
            --glb ${viewer_compressed} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/e2e-compressed ${viewer_reference})
  set_tests_properties(viewer.e2e_compressed PROPERTIES
    FIXTURES_REQUIRED viewer_compressed
    SKIP_RETURN_CODE 77
    TIMEOUT 300)
endif()

# Sharp edges shade and colour sharp: a turned box's faces, and a bored box's coloured
# by curvature, are even up to their edges.
function(imp_viewer_crease_test name script resolution)
  set(glb ${CMAKE_CURRENT_BINARY_DIR}/${name}.glb)
  add_test(NAME viewer.export_${name}
    COMMAND $<TARGET_FILE:imp> mesh ${CMAKE_CURRENT_SOURCE_DIR}/${script} -o ${glb} --resolution ${resolution} --quiet)
  set_tests_properties(viewer.export_${name} PROPERTIES FIXTURES_SETUP viewer_${name})
  add_test(NAME viewer.${name}_creases
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/creases.mjs --glb ${glb} --artifacts ${CMAKE_CURRENT_BINARY_DIR}/creases)
  set_tests_properties(viewer.${name}_creases PROPERTIES
    FIXTURES_REQUIRED viewer_${name}
    SKIP_RETURN_CODE 77
    TIMEOUT 300)
endfunction()
if(imp_can_mesh)
  imp_viewer_crease_test(turned_box turned_box.imp 64)
  imp_viewer_crease_test(bored_box bored_box.imp 48)
endif()

add_test(NAME viewer.colours_match_export
  COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/match-export.mjs ${viewer_sample_range} --glb ${viewer_sample})
set_tests_properties(viewer.colours_match_export PROPERTIES FIXTURES_REQUIRED viewer_sample)

# imp view: its server's file policy, and the live page following edits of a script.
if(TARGET imp)
  add_test(NAME viewer.live
    COMMAND ${IMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/live.mjs --imp $<TARGET_FILE:imp>)
  set_tests_properties(viewer.live PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
