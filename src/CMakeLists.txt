# One shared library folder, split into components so a tool links (and a
# build compiles) only what it uses: the CGAL-heavy parts stay out of the
# small tools. Headers of every concern live in src/crackkit/.
set(CRACKKIT_VERSION_STRING ${PROJECT_VERSION})
configure_file(crackkit/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/gen/crackkit/version.hpp @ONLY)

function(crackkit_component name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(srcs)
    add_library(crackkit_${name} STATIC ${srcs})
    set(scope PUBLIC)
  else()  # a component whose issue has not landed yet
    add_library(crackkit_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(crackkit_${name} ${scope} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gen)
  target_link_libraries(crackkit_${name} ${scope} ${ARGN})
endfunction()

# core: errors, files, JSON, RNG, CLI, images, meshes and their IO, drawing.
# Images: stb_image/stb_image_write built in; OpenImageIO only in the module
# below, which core loads with dlopen() when a file needs it (docs/formats.md);
# likewise Assimp for the mesh formats it reads (docs/format-mesh.md).
crackkit_component(core nlohmann_json::nlohmann_json CLI11::CLI11
  OpenMeshCore TinyGLTF::TinyGLTF Threads::Threads OpenSSL::Crypto ${CMAKE_DL_LIBS})
target_compile_definitions(crackkit_core PUBLIC _USE_MATH_DEFINES)
target_compile_definitions(crackkit_core PRIVATE
  CRACKKIT_MODULE_DIR_INSTALLED="${CMAKE_INSTALL_PREFIX}/lib/crackkit")
# The OpenImageIO module: build/lib/crackkit/ beside build/bin/ (and
# PREFIX/lib/crackkit/ when installed), found relative to the tool.
if(CRACKKIT_SANITIZE)
  # LeakSanitizer (GCC 12) crashes at exit walking the dynamic TLS of a library
  # dlopen'ed after start ("Tracer caught signal 11"), as OpenImageIO's is when
  # the module is loaded late: sanitized builds link the module, so it and
  # OpenImageIO load at start as they did before; dlopen() then finds it loaded.
  add_library(crackkit_oiio SHARED imageio/oiio_module.cpp)
  target_link_libraries(crackkit_core PUBLIC crackkit_oiio)
  target_compile_definitions(crackkit_core PRIVATE CRACKKIT_OIIO_LINKED)
else()
  add_library(crackkit_oiio MODULE imageio/oiio_module.cpp)
endif()
target_include_directories(crackkit_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crackkit_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(crackkit_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME crackkit_oiio
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/crackkit)
install(TARGETS crackkit_oiio LIBRARY DESTINATION lib/crackkit)
# Every tool that reads images needs the module built beside it.
if(NOT CRACKKIT_SANITIZE)
  add_dependencies(crackkit_core crackkit_oiio)
endif()
# The Assimp module (FBX, COLLADA, .x, 3DS meshes), built and found as the
# OpenImageIO one; sanitized builds link it for the same LeakSanitizer reason.
if(CRACKKIT_SANITIZE)
  add_library(crackkit_assimp SHARED assimp/assimp_module.cpp)
  target_link_libraries(crackkit_core PUBLIC crackkit_assimp)
  target_compile_definitions(crackkit_core PRIVATE CRACKKIT_ASSIMP_LINKED)
else()
  add_library(crackkit_assimp MODULE assimp/assimp_module.cpp)
endif()
target_include_directories(crackkit_assimp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crackkit_assimp PRIVATE assimp::assimp)
set_target_properties(crackkit_assimp PROPERTIES PREFIX "lib" OUTPUT_NAME crackkit_assimp
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/crackkit)
install(TARGETS crackkit_assimp LIBRARY DESTINATION lib/crackkit)
if(NOT CRACKKIT_SANITIZE)
  add_dependencies(crackkit_core crackkit_assimp)
endif()
# grow: crackgrow + cracklayer.
crackkit_component(grow crackkit_core)
# cells: enclose, volumize (CGAL arrangements), mesh (CGAL CDT), library.
crackkit_component(cells crackkit_core CGAL::CGAL)
# fracture: placement, clipping, sealing, pieces.
crackkit_component(fracture crackkit_cells crackkit_core CGAL::CGAL)
# view: the viewer's logic that needs no window (camera, picking, simulation),
# so it can be unit-tested; the GLFW/OpenGL program is tools/crackview.
crackkit_component(view crackkit_fracture crackkit_cells crackkit_core)
