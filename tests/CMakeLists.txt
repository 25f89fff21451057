include(GoogleTest)

# One GoogleTest binary per library component: tests/unit/<component>/*.cpp.
function(crackkit_unit_tests component)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${component}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${component} ${srcs})
  target_link_libraries(test_${component} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(test_${component} PRIVATE
    CRACKKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CRACKKIT_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(test_${component} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "CRACKKIT_BIN=${CMAKE_BINARY_DIR}/bin" DISCOVERY_TIMEOUT 60)
endfunction()

crackkit_unit_tests(core crackkit_core)
crackkit_unit_tests(grow crackkit_grow)
crackkit_unit_tests(cells crackkit_cells)
crackkit_unit_tests(gen crackkit_gen crackkit_fracture)
crackkit_unit_tests(fracture crackkit_fracture)
crackkit_unit_tests(view crackkit_view)

# Shell regression cases: tests/cli/<case>/run.sh (+ in/, ref/), see tests/cli/README.md.
file(GLOB cli_cases CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cli/*)
foreach(dir ${cli_cases})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/run.sh)
    get_filename_component(case ${dir} NAME)
    add_test(NAME cli.${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.sh ${dir} ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  endif()
endforeach()

# Bad-input corpus: tests/bad/<tool>/<case>/ (see tests/bad/README.md).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bad/run_bad.sh)
  file(GLOB bad_tools CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/bad/*)
  foreach(dir ${bad_tools})
    if(IS_DIRECTORY ${dir})
      get_filename_component(tool ${dir} NAME)
      add_test(NAME bad.${tool}
        COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad/run_bad.sh ${dir} ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
    endif()
  endforeach()
endif()

# The installed package: a program outside the tree built against it by
# find_package(crackkit) and by pkg-config breaks a mesh (tests/install/run.sh).
# A sanitized libcrackkit needs its runtime in the program too.
add_test(NAME install.package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
if(CRACKKIT_SANITIZE)
  set_tests_properties(install.package PROPERTIES
    ENVIRONMENT "CONSUMER_FLAGS=-fsanitize=${CRACKKIT_SANITIZE} -fno-sanitize=vptr")
endif()
