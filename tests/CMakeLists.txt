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
# Not in sanitized builds: they link the modules into the tools (src/
# CMakeLists.txt, crackkit_module) for LeakSanitizer's sake, which is a
# test build's layout, not an installable one.
if(NOT CRACKKIT_SANITIZE)
  add_test(NAME install.package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

# JSON Schemas (docs/schemas/, tests/schemas/README.md). Every cli case hands
# the JSON files it leaves to tests/schemas/collect.sh (run_case.sh; the
# determinism and golden scripts do the same for their pipeline runs), into
# ${json_collect}; schemas.outputs then validates them all in one process.
# As the fixture's cleanup it runs after every cli case of the run, and
# `ctest -R cli.X` runs it too (schemas.reset, the setup, empties the folder).
set(json_collect ${CMAKE_BINARY_DIR}/json-outputs)
set(validate_json ${PROJECT_SOURCE_DIR}/scripts/validate-json)
add_test(NAME schemas.reset COMMAND ${CMAKE_COMMAND} -E rm -rf ${json_collect})
set_tests_properties(schemas.reset PROPERTIES FIXTURES_SETUP json_outputs)
add_test(NAME schemas.outputs COMMAND ${validate_json} --allow-empty ${json_collect})
set_tests_properties(schemas.outputs PROPERTIES FIXTURES_CLEANUP json_outputs)
foreach(dir ${cli_cases})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/run.sh)
    get_filename_component(case ${dir} NAME)
    set_tests_properties(cli.${case} PROPERTIES FIXTURES_REQUIRED json_outputs
      ENVIRONMENT CRACKKIT_JSON_COLLECT=${json_collect})
  endif()
endforeach()
# The committed crackkit files (bundled data, golden references) against their schemas.
add_test(NAME schemas.files COMMAND ${validate_json} ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/tests/golden/ref)
# Broken files are refused with the expected messages; every format the docs
# or the sources name has a schema, and every schema's format is written by a
# tool (or bundled) and documented.
add_test(NAME schemas.negative COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/schemas/check.py negative ${PROJECT_SOURCE_DIR})
add_test(NAME schemas.coverage COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/schemas/check.py coverage ${PROJECT_SOURCE_DIR})
