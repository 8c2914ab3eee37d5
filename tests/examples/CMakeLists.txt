# Every example meshes with a plain `imp mesh FILE -o OUT`, is a closed 2-manifold,
# and passes the glTF validator. The lab's visualisations (gradient lines, the cut
# plane) and the other file formats are checked on one example each.
file(GLOB example_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.imp)
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/mesh_example.sh)
set(out ${CMAKE_CURRENT_BINARY_DIR})

foreach(script ${example_scripts})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME examples.mesh.${name}
    COMMAND ${runner} $<TARGET_FILE:imp> ${script} ${out}/${name}.glb)
  set_tests_properties(examples.mesh.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

set(gradients_example ${PROJECT_SOURCE_DIR}/examples/lab_gradients.imp)
add_test(NAME examples.visualisations
  COMMAND ${runner} $<TARGET_FILE:imp> ${gradients_example} ${out}/visualisations.glb
          --gradients=300 --slice z=0 --colormap jet)
add_test(NAME examples.visualisations_gltf
  COMMAND ${runner} $<TARGET_FILE:imp> ${gradients_example} ${out}/visualisations.gltf
          --gradients=200 --gradient-scale 2 --slice x=0.2 --unlit --resolution 64)
foreach(format stl obj ply)
  add_test(NAME examples.format_${format}
    COMMAND ${runner} $<TARGET_FILE:imp> ${gradients_example} ${out}/formats.${format} --resolution 48)
endforeach()
set_tests_properties(examples.visualisations examples.visualisations_gltf PROPERTIES SKIP_RETURN_CODE 77)
