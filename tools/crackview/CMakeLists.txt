find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(GLEW REQUIRED)
# Dear ImGui from Debian (libimgui-dev): a static library with the GLFW and
# OpenGL 3 backends compiled in; found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB view_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(crackview ${view_srcs})
target_link_libraries(crackview PRIVATE crackkit_view crackkit_fracture crackkit_cells crackkit_core
  PkgConfig::IMGUI glfw OpenGL::GL GLEW::GLEW ${CMAKE_DL_LIBS})
set_target_properties(crackview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS crackview RUNTIME DESTINATION bin)
crackkit_man_page(crackview)
