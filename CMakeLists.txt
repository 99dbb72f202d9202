cmake_minimum_required(VERSION 3.25)
project(gazelab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GAZELAB_BUILD_TESTS "Build unit and scenario tests" ON)
option(GAZELAB_BUILD_BENCH "Build benchmarks" ON)
option(GAZELAB_SANITIZE "Build with ASan and UBSan" OFF)
option(GAZELAB_FUZZ "Instrument for libFuzzer and build the fuzz targets (clang: the asan preset)" OFF)
option(GAZELAB_BUILD_SCENARIO_TESTS "Build the closed-loop scenario tests (the asan preset leaves them out)" ON)
option(GAZELAB_COVERAGE "Count executed lines and branches with gcov (gcc: the coverage preset)" OFF)
option(GAZELAB_PYTHON "Build the Python module (python/gazelab, pybind11) into BUILD/python" ON)
# The test programs' own code (the test bodies, the fuzz harnesses) is not what the suite measures, and is cold; the
# coverage and asan presets compile it with less optimisation (these options come after the build type's), which
# takes a third to a half off each test file's compile. The libraries and the gazelab binary keep the build type's.
# Several options go as a ;-list (-O1;-g).
set(GAZELAB_TEST_OPTIMIZE "" CACHE STRING "compile options for the test programs' own code (a ;-list, e.g. -O1)")

add_compile_options(-Wall -Wextra -Wpedantic)
if(GAZELAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GAZELAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAZELAB_FUZZ needs clang with libFuzzer (Debian's clang-14): use the asan preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(GAZELAB_COVERAGE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(FATAL_ERROR "GAZELAB_COVERAGE counts with gcc's gcov (gcovr reads it): use the coverage preset")
  endif()
  # Optimised code plus counters (the coverage preset: -O2, which compiles a quarter faster than the release -O3; the
  # suite's time goes mostly to OpenCV, Mesa and MuJoCo; src/CMakeLists.txt keeps -O3 for the one file whose Eigen
  # arithmetic it slows); each process merges its counts into the
  # .gcda files under build-cov/ when it exits. Single-threaded counter updates: gcc can then keep a loop's counter
  # in a register, where atomic updates made the delay-stability arithmetic 17x slower (282 s for a 16 s test).
  # Threads racing on one counter may lose increments, but every write is at least 1, so what is covered and what
  # is not is exact; only the counts may come out low.
  add_compile_options(--coverage -fprofile-update=single -fprofile-abs-path)
  add_link_options(--coverage)
endif()

find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio video tracking objdetect dnn)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)
# The viewer (gazelab view) needs a window: GLFW and desktop GL, and libcsv to read a finished run's log. Without
# them the rest builds as before and `view` says what it lacks.
find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
find_path(CSV_INCLUDE_DIR csv.h)
find_library(CSV_LIBRARY csv)
if(glfw3_FOUND AND TARGET OpenGL::GL AND CSV_INCLUDE_DIR AND CSV_LIBRARY)
  set(GAZELAB_VIEW ON)
else()
  set(GAZELAB_VIEW OFF)
  message(STATUS "gazelab view: off (needs libglfw3-dev, libgl-dev and libcsv-dev)")
endif()

if(GAZELAB_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
endif()

# Where models/, scenarios/ and rigs/ live when no GAZELAB_DATA_DIR is set at run time.
set(GAZELAB_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(src)
if(GAZELAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GAZELAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
