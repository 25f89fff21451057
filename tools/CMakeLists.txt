# One binary per stage; each main.cpp is thin (README.md, "The tools").
function(crackkit_tool name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/main.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

crackkit_tool(crackgrow crackkit_grow)
crackkit_tool(cracklayer crackkit_grow)
crackkit_tool(crackenclose crackkit_cells)
crackkit_tool(crackvolumize crackkit_cells)
crackkit_tool(crackmesh crackkit_cells)
crackkit_tool(crackgen crackkit_gen)
crackkit_tool(fracture crackkit_fracture)
crackkit_tool(crackdiff crackkit_core)
# crackdata writes the bundled 8/16-bit textures through OpenImageIO itself
# (not a pipeline stage: its start-up cost is paid once per data refresh).
crackkit_tool(crackdata crackkit_core OpenImageIO::OpenImageIO)
add_subdirectory(crackview)
