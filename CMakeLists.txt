cmake_minimum_required(VERSION 3.25)
project(crackkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
set(CGAL_DISABLE_GMP OFF)

# SANITIZE=address,undefined from the Makefile.
set(CRACKKIT_SANITIZE "" CACHE STRING "comma-separated -fsanitize list")
if(CRACKKIT_SANITIZE)
  add_compile_options(-fsanitize=${CRACKKIT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CRACKKIT_SANITIZE})
  if(CRACKKIT_SANITIZE MATCHES "undefined")
    # CGAL 5.5's arrangement iterators downcast their base node types
    # (Arrangement_2_iterators.h:293), which UBSan's vptr check reports on every
    # arrangement walk (tests/bad/FINDINGS.md F16). The rest of UBSan stays on.
    add_compile_options(-fno-sanitize=vptr)
    add_link_options(-fno-sanitize=vptr)
  endif()
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# Bullet 3.24's BulletConfig.cmake gives relative paths: pkg-config instead.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)

add_subdirectory(src)
add_subdirectory(tools)

# (not include(CTest): a dependency's config pre-sets BUILD_TESTING=OFF)
option(CRACKKIT_TESTS "build the tests" ON)
enable_testing()
if(CRACKKIT_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

option(CRACKKIT_BENCH "build benchmarks" ON)
if(CRACKKIT_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
