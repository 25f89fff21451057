# libFuzzer targets for crackkit's readers (fuzz/README.md). A project of its
# own, configured by scripts/fuzz.sh with clang:
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
# It compiles the library sources the readers need (not whole components: the
# CGAL-heavy files stay out) with -fsanitize=fuzzer-no-link,address,undefined.
cmake_minimum_required(VERSION 3.25)
project(crackkit_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)

file(READ ${root}/CMakeLists.txt top)
string(REGEX MATCH "project\\(crackkit VERSION ([0-9.]+)" _ "${top}")
set(CRACKKIT_VERSION_STRING ${CMAKE_MATCH_1})
configure_file(${root}/src/crackkit/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/gen/crackkit/version.hpp @ONLY)

find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(Threads REQUIRED)

set(san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# Sections per function, and the linker drops those nothing calls: a reader's
# source file also holds its stage's run_*() (which calls the CGAL-heavy
# stage code the fuzzers never reach), so the CGAL files need not be built.
add_compile_options(-fsanitize=fuzzer-no-link ${san} -Wno-unused-parameter -ffunction-sections -fdata-sections)
add_link_options(${san} -Wl,--gc-sections)

file(GLOB core_srcs CONFIGURE_DEPENDS ${root}/src/core/*.cpp)
add_library(fz_core STATIC ${core_srcs})
target_include_directories(fz_core PUBLIC ${root}/src ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_compile_definitions(fz_core PUBLIC _USE_MATH_DEFINES)
target_link_libraries(fz_core PUBLIC nlohmann_json::nlohmann_json CLI11::CLI11 OpenImageIO::OpenImageIO OpenMeshCore
  TinyGLTF::TinyGLTF Threads::Threads)

# The readers of the stages, by source file; a file that is not there yet
# (its stage has not landed) drops its targets. The CGAL stage code the
# readers' files also reference is stubbed (stubs_cells.cpp).
function(fz_lib name)
  set(srcs)
  foreach(f ${ARGN})
    if(NOT EXISTS ${root}/src/${f})
      return()
    endif()
    list(APPEND srcs ${root}/src/${f})
  endforeach()
  add_library(fz_${name} STATIC ${srcs})
  target_link_libraries(fz_${name} PUBLIC fz_core)
endfunction()
file(GLOB grow_srcs RELATIVE ${root}/src CONFIGURE_DEPENDS ${root}/src/grow/*.cpp)
fz_lib(grow ${grow_srcs})
fz_lib(pslg_io cells/pslg_io.cpp)
fz_lib(enclose_io cells/enclose_io.cpp cells/pslg_io.cpp)
fz_lib(volumize_io cells/volumize_io.cpp cells/pslg_io.cpp)
foreach(l enclose_io volumize_io)
  if(TARGET fz_${l})
    target_sources(fz_${l} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/stubs_cells.cpp)
  endif()
endforeach()
fz_lib(pattern_io cells/pattern_io.cpp)

function(fz_target name src lib)
  if(NOT TARGET ${lib})
    return()
  endif()
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  target_link_libraries(${name} PRIVATE ${lib})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  set(${name}_ok 1 PARENT_SCOPE)
endfunction()
fz_target(fuzz_json fuzz_json.cpp fz_core)
fz_target(fuzz_grow fuzz_grow.cpp fz_grow)
fz_target(fuzz_material fuzz_material.cpp fz_grow)
fz_target(fuzz_layers fuzz_layers.cpp fz_enclose_io)
fz_target(fuzz_pslg fuzz_pslg.cpp fz_pslg_io)
fz_target(fuzz_cells fuzz_cells.cpp fz_volumize_io)
fz_target(fuzz_pattern fuzz_pattern.cpp fz_pattern_io)
fz_target(fuzz_library fuzz_library.cpp fz_pattern_io)
foreach(ext obj off ply stl gltf glb)
  fz_target(fuzz_mesh_${ext} fuzz_mesh.cpp fz_core)
  target_compile_definitions(fuzz_mesh_${ext} PRIVATE FUZZ_MESH_EXT="${ext}")
endforeach()
