find_package(CLI11 REQUIRED)
add_executable(catenary-cli cli/main.cpp cli/Commands.cpp)
target_link_libraries(catenary-cli PRIVATE Catenary::core catenary_warnings CLI11::CLI11)
target_compile_definitions(catenary-cli PRIVATE CATENARY_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
install(TARGETS catenary-cli RUNTIME DESTINATION bin)

if(CATENARY_BUILD_GUI)
  # `catenary-cli report` writes the desktop application's PDF report (charts rendered off screen).
  target_sources(catenary-cli PRIVATE cli/ReportCommand.cpp)
  target_link_libraries(catenary-cli PRIVATE Catenary::ui)
  target_compile_definitions(catenary-cli PRIVATE CATENARY_HAVE_REPORT)

  add_executable(catenary-studio gui/main.cpp)
  target_link_libraries(catenary-studio PRIVATE Catenary::ui catenary_warnings)
  install(TARGETS catenary-studio RUNTIME DESTINATION bin)
endif()
