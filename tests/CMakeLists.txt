find_package(GTest REQUIRED)
include(GoogleTest)

function(catenary_test_tier name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE Catenary::core catenary_warnings GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    CATENARY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CATENARY_CLI_PATH="$<TARGET_FILE:catenary-cli>"
    $<$<BOOL:${CATENARY_BUILD_GUI}>:CATENARY_CLI_HAS_REPORT>) # the CLI's report command needs the GUI libraries
  add_dependencies(${name} catenary-cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${dir})
endfunction()

catenary_test_tier(catenary_unit_tests unit)
# The band factorization is checked against LAPACK's dpbtrf.
target_link_libraries(catenary_unit_tests PRIVATE LAPACK::LAPACK)
catenary_test_tier(catenary_verification_tests verification)
catenary_test_tier(catenary_regression_tests regression)

if(CATENARY_BUILD_GUI)
  add_subdirectory(ui)
endif()

add_subdirectory(install)
add_subdirectory(sweep)
add_subdirectory(csv)
add_subdirectory(fuzz)
