cmake_minimum_required(VERSION 3.25)
project(CatenaryStudio VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Design and dynamic simulation of railway overhead contact lines")

# ---- Options (declared here, printed at the end) ----
option(CATENARY_BUILD_GUI "Build the Qt 6 desktop application" OFF)
option(CATENARY_BUILD_TESTS "Build the test suite" ON)
option(CATENARY_BUILD_BENCH "Build the benchmarks" OFF)
option(CATENARY_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(CATENARY_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CATENARY_OPENMP "Use OpenMP in the core" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings for the project's own targets.
add_library(catenary_warnings INTERFACE)
target_compile_options(catenary_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
  # GCC 12 reports false positives for these inside the standard library at -O2 (GCC PR 105329).
  -Wno-restrict)
if(CATENARY_WARNINGS_AS_ERRORS)
  target_compile_options(catenary_warnings INTERFACE -Werror)
endif()

if(CATENARY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(LAPACK REQUIRED)
find_package(Threads REQUIRED)
if(CATENARY_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

add_subdirectory(core)
add_subdirectory(app)
if(CATENARY_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Gui OpenGL OpenGLWidgets Charts Concurrent)
  # Debian's VTK links VTK::mpi against MPI::MPI_C: find MPI first (C is enabled above).
  find_package(MPI COMPONENTS C)
  set(CATENARY_VTK_COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources FiltersCore
    RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${CATENARY_VTK_COMPONENTS})
  add_subdirectory(ui)
endif()
if(CATENARY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CATENARY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(installer/Packaging.cmake) # install rules for data files, desktop integration, CPack

message(STATUS "Catenary Studio ${PROJECT_VERSION}")
message(STATUS "  GUI:               ${CATENARY_BUILD_GUI}")
message(STATUS "  tests:             ${CATENARY_BUILD_TESTS}")
message(STATUS "  benchmarks:        ${CATENARY_BUILD_BENCH}")
message(STATUS "  warnings as errors:${CATENARY_WARNINGS_AS_ERRORS}")
message(STATUS "  sanitizers:        ${CATENARY_SANITIZE}")
message(STATUS "  OpenMP:            ${CATENARY_OPENMP}")
