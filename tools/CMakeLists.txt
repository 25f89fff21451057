# One binary per stage; each main.cpp is thin (README.md, "The tools").
function(crackkit_tool name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}/main.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
  crackkit_man_page(${name})
endfunction()

# A man page per tool, from its own --help (scripts/manpage.py), installed
# to PREFIX/share/man/man1.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
function(crackkit_man_page name)
  set(page ${CMAKE_BINARY_DIR}/share/man/man1/${name}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/man/man1
    # (No leak check: a sanitized build's tool exits from --help with
    # CLI11's parser alive, which is not a leak worth failing a build on.)
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            $<TARGET_FILE:Python3::Interpreter> ${PROJECT_SOURCE_DIR}/scripts/manpage.py $<TARGET_FILE:${name}> ${page}
    DEPENDS ${name} ${PROJECT_SOURCE_DIR}/scripts/manpage.py VERBATIM)
  add_custom_target(${name}_man ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION share/man/man1)
endfunction()

crackkit_tool(crackgrow crackkit_grow)
crackkit_tool(cracklayer crackkit_grow)
crackkit_tool(crackenclose crackkit_cells)
crackkit_tool(crackvolumize crackkit_cells)
crackkit_tool(crackmesh crackkit_cells)
crackkit_tool(crackgen crackkit_gen)
crackkit_tool(fracture crackkit_fracture crackkit_gen crackkit_grow)
crackkit_tool(crackdiff crackkit_core)
# crackdata writes the bundled 8/16-bit textures through OpenImageIO itself
# (not a pipeline stage: its start-up cost is paid once per data refresh).
crackkit_tool(crackdata crackkit_core OpenImageIO::OpenImageIO)
target_sources(crackdata PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/crackdata/meshes.cpp)
add_subdirectory(crackview)
