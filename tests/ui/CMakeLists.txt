# UI tests: widgets and charts on the offscreen platform, the 3D view and the command line
# (--screenshot) under Xvfb.
find_package(GTest REQUIRED)
set(CMAKE_AUTOMOC ON)
file(GLOB UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(catenary_ui_tests ${UI_TEST_SOURCES})
target_link_libraries(catenary_ui_tests PRIVATE Catenary::ui catenary_warnings GTest::gtest)
target_compile_definitions(catenary_ui_tests PRIVATE
  CATENARY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../.."
  CATENARY_STUDIO_PATH="$<TARGET_FILE:catenary-studio>"
  CATENARY_CLI_PATH="$<TARGET_FILE:catenary-cli>")
add_dependencies(catenary_ui_tests catenary-studio catenary-cli)

add_test(NAME ui_widgets COMMAND catenary_ui_tests --gtest_filter=-View3D*:CommandLine*:Layout*)
set_tests_properties(ui_widgets PROPERTIES LABELS ui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
add_test(NAME ui_render COMMAND xvfb-run -a $<TARGET_FILE:catenary_ui_tests> --gtest_filter=View3D*:CommandLine*:Layout*)
set_tests_properties(ui_render PROPERTIES LABELS ui TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
