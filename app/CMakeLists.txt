find_package(CLI11 REQUIRED)
add_executable(catenary-cli cli/main.cpp cli/Commands.cpp cli/BenchCommand.cpp cli/SweepCommand.cpp cli/ConvergeCommand.cpp)
target_link_libraries(catenary-cli PRIVATE Catenary::core catenary_warnings CLI11::CLI11)
target_compile_definitions(catenary-cli PRIVATE CATENARY_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
install(TARGETS catenary-cli RUNTIME DESTINATION bin)

# `catenary-cli sweep` spreads cases over processes under mpirun when MPI is available; without
# it the sweep runs on threads only.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(catenary-cli PRIVATE MPI::MPI_C)
  # OMPI_SKIP_MPICXX: the C API only (the deprecated C++ bindings need libmpi_cxx).
  target_compile_definitions(catenary-cli PRIVATE CATENARY_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()

if(CATENARY_BUILD_GUI)
  # `catenary-cli report` writes the desktop application's PDF report (charts rendered off screen).
  target_sources(catenary-cli PRIVATE cli/ReportCommand.cpp)
  target_link_libraries(catenary-cli PRIVATE Catenary::ui)
  target_compile_definitions(catenary-cli PRIVATE CATENARY_HAVE_REPORT)

  add_executable(catenary-studio gui/main.cpp)
  target_link_libraries(catenary-studio PRIVATE Catenary::ui catenary_warnings)
  install(TARGETS catenary-studio RUNTIME DESTINATION bin)
endif()
