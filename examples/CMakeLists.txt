# One short program per method, on Surface_mesh and on Polyhedron_3.
function(reeb_skeleton_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Reeb_skeleton::IO)
  target_compile_definitions(${name} PRIVATE REEB_SKELETON_DATA_DIR="${REEB_SKELETON_DATA_DIR}")
  if(BUILD_TESTING)
    add_test(NAME example_${name} COMMAND ${name})
  endif()
endfunction()

reeb_skeleton_add_example(enhanced_topological_skeleton_sm)
reeb_skeleton_add_example(enhanced_topological_skeleton_polyhedron)
reeb_skeleton_add_example(deform_part)
reeb_skeleton_add_example(affine_invariant_skeleton_sm)
reeb_skeleton_add_example(affine_invariant_skeleton_polyhedron)
# A user's own distance and feature-point policies, composed with both graph builders.
reeb_skeleton_add_example(user_policies)
