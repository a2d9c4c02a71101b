find_package(CLI11 REQUIRED)
add_executable(catenary-cli cli/main.cpp cli/Commands.cpp)
target_link_libraries(catenary-cli PRIVATE Catenary::core catenary_warnings CLI11::CLI11)
target_compile_definitions(catenary-cli PRIVATE CATENARY_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
install(TARGETS catenary-cli RUNTIME DESTINATION bin)

if(CATENARY_BUILD_GUI)
  add_executable(catenary-studio gui/main.cpp)
  target_link_libraries(catenary-studio PRIVATE Catenary::ui catenary_warnings)
  install(TARGETS catenary-studio RUNTIME DESTINATION bin)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/ DESTINATION share/catenary-studio/samples
    FILES_MATCHING PATTERN "*.json")
endif()
