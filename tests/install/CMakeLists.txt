# Release packages: builds the .deb and .tar.gz with CPack and runs the CLI from the unpacked
# packages. Needs the whole tree built first (cpack installs from it).
add_test(NAME install.package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package-test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    $<BOOL:${CATENARY_BUILD_GUI}> ${CMAKE_CPACK_COMMAND})
set_tests_properties(install.package PROPERTIES LABELS install TIMEOUT 300)
