cmake_minimum_required(VERSION 3.20)
# C is required: Debian's VTK is built with MPI and find_package(MPI C) must precede VTK.
project(chromaplan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CHROMAPLAN_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(CHROMAPLAN_BUILD_GUI "Build views/ and the GUI executables (needs VTK, ImGui, GLFW, OSMesa)" ON)
option(CHROMAPLAN_BUILD_TESTS "Build tests" ON)
option(CHROMAPLAN_BUILD_BENCH "Build benchmarks" ON)
option(CHROMAPLAN_SANITIZE "Build with ASan+UBSan, halting on the first report" OFF)
option(CHROMAPLAN_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; docs/fuzzing.md)" OFF)

add_library(chromaplan_warnings INTERFACE)
target_compile_options(chromaplan_warnings INTERFACE -Wall -Wextra)
if(CHROMAPLAN_WERROR)
  target_compile_options(chromaplan_warnings INTERFACE -Werror)
endif()
if(CHROMAPLAN_SANITIZE)
  # Halt on the first report: UBSan otherwise prints and carries on, and a test passes.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(CHROMAPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CHROMAPLAN_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  # Coverage instrumentation and halting sanitizers everywhere; the targets add -fsanitize=fuzzer at link.
  # ASan+UBSan by default; "undefined" alone gives a build without ASan. The bulk loops over whole
  # color tables are left out of all instrumentation (tests/fuzz/bulk_loops.ignorelist, and
  # docs/fuzzing.md, "Speed").
  set(CHROMAPLAN_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzz build (address,undefined or undefined)")
  add_compile_options(-fsanitize=fuzzer-no-link,${CHROMAPLAN_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/bulk_loops.ignorelist
                      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/bulk_loops.ignorelist)
  add_link_options(-fsanitize=${CHROMAPLAN_FUZZ_SANITIZERS})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio ml)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(views)  # the GUI-free document always; the GUI only with CHROMAPLAN_BUILD_GUI
add_subdirectory(app)

# Install: the executables to bin/; the worlds and assets/ (icon, layout, sample photos)
# to share/chromaplan, where an installed GUI finds them from its own bin/ directory
# (views/asset_paths.cpp). The UI font stays in fonts-dejavu-core (views/views.cmake).
include(GNUInstallDirs)
install(TARGETS chromaplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET chromaplan-gui)
  install(TARGETS chromaplan-gui chromaplan-snapshot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY assets worlds DESTINATION ${CMAKE_INSTALL_DATADIR}/chromaplan PATTERN "*.py" EXCLUDE)

if(CHROMAPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
