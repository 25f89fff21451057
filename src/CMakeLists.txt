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
# A library core loads with dlopen() when a file needs it (the OpenImageIO
# module for images): build/lib/crackkit/ beside build/bin/ (and
# PREFIX/lib/crackkit/ when installed), found relative to the tool. `define`
# tells core it is linked.
function(crackkit_module name source define)
  if(CRACKKIT_SANITIZE)
    # LeakSanitizer (GCC 12) crashes at exit walking the dynamic TLS of a
    # library dlopen'ed after start ("Tracer caught signal 11"), as
    # OpenImageIO's is when its module is loaded late: sanitized builds link
    # the modules, so they load at start; dlopen() then finds them loaded.
    add_library(crackkit_${name} SHARED ${source})
    target_link_libraries(crackkit_core PUBLIC crackkit_${name})
    target_compile_definitions(crackkit_core PRIVATE ${define})
  else()
    add_library(crackkit_${name} MODULE ${source})
    # Every tool that reads such files needs the module built beside it.
    add_dependencies(crackkit_core crackkit_${name})
  endif()
  target_include_directories(crackkit_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(crackkit_${name} PRIVATE ${ARGN})
  set_target_properties(crackkit_${name} PROPERTIES PREFIX "lib" OUTPUT_NAME crackkit_${name}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/crackkit)
  install(TARGETS crackkit_${name} LIBRARY DESTINATION lib/crackkit)
endfunction()
crackkit_module(oiio imageio/oiio_module.cpp CRACKKIT_OIIO_LINKED OpenImageIO::OpenImageIO)
# The Assimp importer for FBX/COLLADA/.x/3DS meshes: a program core runs for
# each such file (crackkit/assimp_module.h), in the modules' folder.
add_executable(crackkit_assimp_import assimp/assimp_module.cpp assimp/import_main.cpp)
target_include_directories(crackkit_assimp_import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(crackkit_assimp_import PRIVATE assimp::assimp)
set_target_properties(crackkit_assimp_import PROPERTIES OUTPUT_NAME crackkit-assimp-import
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/crackkit)
add_dependencies(crackkit_core crackkit_assimp_import)  # every tool that reads meshes needs it beside it
install(TARGETS crackkit_assimp_import RUNTIME DESTINATION lib/crackkit)
# grow: crackgrow + cracklayer.
crackkit_component(grow crackkit_core)
# cells: enclose, volumize (CGAL arrangements), mesh (CGAL CDT), library.
crackkit_component(cells crackkit_core CGAL::CGAL)
# gen: crackgen's pattern generators (3D Voronoi by exact clipping; the
# planar modes through the cells stages' arrangement and loft), and the
# in-process chain that grows a pattern for one impact (crackkit/grown.hpp).
crackkit_component(gen crackkit_grow crackkit_cells crackkit_core CGAL::CGAL)
# fracture: placement, clipping, sealing, pieces.
crackkit_component(fracture crackkit_cells crackkit_core CGAL::CGAL)
# view: the viewer's logic that needs no window (camera, picking, Bullet's
# rigid bodies),
# so it can be unit-tested; the GLFW/OpenGL program is tools/crackview.
crackkit_component(view crackkit_gen crackkit_grow crackkit_fracture crackkit_cells crackkit_core PkgConfig::BULLET)

# libcrackkit: what a game or an engine links to break meshes at run time
# (docs/api.md): load a pattern library, resolve an impact, fracture a mesh
# in memory, write the pieces. One shared library of the core, cells and
# fracture components, built from the same objects as the tools (which link
# the static components and so start in milliseconds): those are compiled
# position-independent, without semantic interposition so that calls inside
# the library stay direct and inlinable.
foreach(component core cells fracture)
  set_target_properties(crackkit_${component} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(crackkit_${component} PRIVATE -fno-semantic-interposition)
endforeach()
add_library(crackkit SHARED crackkit/crackkit.hpp)
set_target_properties(crackkit PROPERTIES LINKER_LANGUAGE CXX VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Every object of the three archives (a program may call any public function),
# then the archives themselves for their dependencies (OpenMesh, tinygltf,
# GMP, ...). (CMake's WHOLE_ARCHIVE feature refuses an archive that also
# comes in through another's dependencies.)
target_link_libraries(crackkit PRIVATE
  -Wl,--whole-archive $<TARGET_FILE:crackkit_fracture> $<TARGET_FILE:crackkit_cells> $<TARGET_FILE:crackkit_core>
  -Wl,--no-whole-archive crackkit_fracture)
target_link_libraries(crackkit PUBLIC nlohmann_json::nlohmann_json)
target_include_directories(crackkit INTERFACE $<INSTALL_INTERFACE:include>)
target_compile_features(crackkit INTERFACE cxx_std_20)
# The public API and every header it includes (docs/api.md); the install
# test compiles a program against exactly these.
set(CRACKKIT_PUBLIC_HEADERS crackkit bvh error fracture geometry hold impact json mesh pattern physical_material repair vec)
foreach(h ${CRACKKIT_PUBLIC_HEADERS})
  install(FILES crackkit/${h}.hpp DESTINATION include/crackkit)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gen/crackkit/version.hpp DESTINATION include/crackkit)
install(TARGETS crackkit EXPORT crackkitTargets LIBRARY DESTINATION lib)
install(EXPORT crackkitTargets NAMESPACE crackkit:: DESTINATION lib/cmake/crackkit)
include(CMakePackageConfigHelpers)
set(CRACKKIT_SHARE_DIR share/crackkit)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/crackkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/crackkitConfig.cmake INSTALL_DESTINATION lib/cmake/crackkit
  PATH_VARS CRACKKIT_SHARE_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/crackkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/crackkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/crackkitConfigVersion.cmake
  DESTINATION lib/cmake/crackkit)
configure_file(${PROJECT_SOURCE_DIR}/cmake/crackkit.pc.in ${CMAKE_CURRENT_BINARY_DIR}/crackkit.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/crackkit.pc DESTINATION lib/pkgconfig)
