find_package(Threads REQUIRED)

# version.cpp: the project version and the git commit, regenerated at every build (cmake/version.cmake).
set(GAZELAB_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(gazelab_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${GAZELAB_VERSION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${GAZELAB_VERSION_CPP}
  COMMENT "gazelab version and git commit")
# The heavy headers (src/pch.hpp: Eigen, OpenCV's core and imgproc, json, yaml-cpp) precompiled once and reused by
# every library target and the program (gazelab_precompiled below): the same flags everywhere, so the compilers accept
# it (a file whose flags differ, as delay_stability.cpp's -O3 under coverage, parses the headers as text instead).
add_library(gazelab_pch OBJECT pch.cpp)
target_link_libraries(gazelab_pch PRIVATE Eigen3::Eigen opencv_core opencv_imgproc nlohmann_json::nlohmann_json yaml-cpp)
target_precompile_headers(gazelab_pch PRIVATE pch.hpp)
function(gazelab_precompiled)
  foreach(t ${ARGN})
    target_precompile_headers(${t} REUSE_FROM gazelab_pch)
  endforeach()
endfunction()

add_library(gazelab_core
  core/joint.cpp core/head.cpp core/camera.cpp core/error.cpp core/rng.cpp core/process.cpp core/worker.cpp ${GAZELAB_VERSION_CPP})
add_dependencies(gazelab_core gazelab_version)
target_include_directories(gazelab_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(gazelab_core PUBLIC Eigen3::Eigen opencv_core Threads::Threads)

add_library(gazelab_sim
  sim/egl_context.cpp sim/world.cpp sim/stimuli.cpp sim/sim_cameras.cpp sim/sim_actuators.cpp
  sim/disturbance.cpp sim/kinematics.cpp sim/view_canvas.cpp)
target_link_libraries(gazelab_sim PUBLIC gazelab_core mujoco::mujoco PRIVATE OpenGL::EGL opencv_imgproc)

add_library(gazelab_vision vision/tracker.cpp vision/truth_tracker.cpp vision/democratic_tracker.cpp vision/gabor_vergence.cpp
  vision/opencv_tracker.cpp vision/logpolar.cpp vision/colour_tracker.cpp vision/nose_tracker.cpp vision/blazeface.cpp vision/stereo.cpp)
target_link_libraries(gazelab_vision PUBLIC gazelab_core opencv_objdetect opencv_dnn PRIVATE opencv_imgproc opencv_video
  opencv_tracking opencv_imgcodecs nlohmann_json::nlohmann_json)

add_library(gazelab_control control/script_controller.cpp control/partitioned_controller.cpp
  control/centring_controller.cpp control/sensorimotor_controller.cpp control/sensorimotor_learning.cpp
  control/ptz_controller.cpp control/delay_stability.cpp)
target_link_libraries(gazelab_control PUBLIC gazelab_core gazelab_vision opencv_video nlohmann_json::nlohmann_json)
if(GAZELAB_COVERAGE)
  # The sampled-data interval's dense Schur steps (a 482-degree polynomial at 1 kHz) keep the release -O3 under the
  # coverage preset's -O2: gcc vectorises their loops only at -O3, and the two 1 kHz DelayStability tests took
  # 58-72 s each at -O2 in the suite, 14 s at -O3.
  set_source_files_properties(control/delay_stability.cpp PROPERTIES COMPILE_OPTIONS -O3)
endif()

add_library(gazelab_hw hw/urdf_limits.cpp hw/byte_transport.cpp hw/servo_protocols.cpp hw/dynamixel.cpp hw/visca.cpp hw/serial_backends.cpp
  hw/safe_actuators.cpp hw/video_cameras.cpp hw/line_faults.cpp)
target_link_libraries(gazelab_hw PUBLIC gazelab_core Threads::Threads PRIVATE urdfdom::urdfdom_model PkgConfig::SERIALPORT util
  opencv_videoio opencv_imgproc)

add_library(gazelab_report report/recorder.cpp report/frame_archive.cpp report/tracking_metrics.cpp
  report/report_builder.cpp)
target_link_libraries(gazelab_report PUBLIC gazelab_core PRIVATE opencv_imgproc opencv_imgcodecs opencv_videoio Threads::Threads nlohmann_json::nlohmann_json)

# Reading and checking scenarios, rigs and heads, and the registries of components and backends.
add_library(gazelab_scenario scenario/scenario.cpp scenario/rig.cpp scenario/components.cpp scenario/head_file.cpp
  scenario/backends.cpp scenario/expectations.cpp scenario/catalogue.cpp scenario/reference.cpp)
target_link_libraries(gazelab_scenario
  PUBLIC gazelab_sim gazelab_vision gazelab_control gazelab_hw gazelab_report yaml-cpp opencv_videoio
  PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml opencv_imgcodecs opencv_imgproc)
target_compile_definitions(gazelab_scenario PUBLIC GAZELAB_DATA_DIR="${GAZELAB_DATA_DIR}")

# The loop, and the run folder around it.
add_library(gazelab_loop loop/loop.cpp loop/sim_io.cpp loop/hardware_io.cpp loop/perception.cpp loop/columns.cpp
  loop/sensing_guard.cpp loop/runner.cpp)
target_link_libraries(gazelab_loop PUBLIC gazelab_scenario PRIVATE nlohmann_json::nlohmann_json opencv_imgproc)

# gazelab test and gazelab sweep (local and Slurm).
add_library(gazelab_batch batch/suite.cpp batch/sweep.cpp)
target_link_libraries(gazelab_batch PUBLIC gazelab_loop PRIVATE nlohmann_json::nlohmann_json)

# replay and the hw tools.
add_library(gazelab_tools tools/replay.cpp tools/hardware_tools.cpp)
target_link_libraries(gazelab_tools PUBLIC gazelab_loop PRIVATE nlohmann_json::nlohmann_json opencv_imgcodecs
  opencv_imgproc)

if(GAZELAB_VIEW)
  add_library(gazelab_view view/viewer.cpp view/playback.cpp view/view_parts.cpp view/window.cpp)
  target_include_directories(gazelab_view PRIVATE ${CSV_INCLUDE_DIR})
  target_link_libraries(gazelab_view PUBLIC gazelab_loop PRIVATE glfw OpenGL::GL ${CSV_LIBRARY} opencv_imgproc
    opencv_imgcodecs opencv_videoio Threads::Threads)
  target_compile_definitions(gazelab_view PUBLIC GAZELAB_VIEW=1)
endif()

add_executable(gazelab app/main.cpp)
target_link_libraries(gazelab PRIVATE gazelab_batch gazelab_tools CLI11::CLI11 nlohmann_json::nlohmann_json
  $<$<BOOL:${GAZELAB_VIEW}>:gazelab_view>)
set_target_properties(gazelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
set(GAZELAB_LIBRARIES gazelab_core gazelab_sim gazelab_vision gazelab_control gazelab_hw gazelab_report
  gazelab_scenario gazelab_loop gazelab_batch gazelab_tools)
gazelab_precompiled(${GAZELAB_LIBRARIES})
if(GAZELAB_PYTHON)
  # The libraries (and their shared precompiled header) go into the Python module, a shared object, too; the
  # program then compiles its own header (a PIE executable cannot use a -fPIC one).
  set_target_properties(${GAZELAB_LIBRARIES} gazelab_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_precompile_headers(gazelab PRIVATE pch.hpp)
else()
  gazelab_precompiled(gazelab)
endif()
if(GAZELAB_VIEW)
  gazelab_precompiled(gazelab_view)
  if(GAZELAB_PYTHON)
    set_target_properties(gazelab_view PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endif()

# The Python module: the compiled _gazelab beside the package's Python files, in BUILD/python/gazelab (PYTHONPATH=
# BUILD/python). The .py files are copied at each build.
if(GAZELAB_PYTHON)
  pybind11_add_module(_gazelab NO_EXTRAS python/module.cpp)  # (no LTO: it doubled the link)
  target_link_libraries(_gazelab PRIVATE gazelab_batch gazelab_tools)
  set(GAZELAB_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/gazelab)
  set_target_properties(_gazelab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GAZELAB_PYTHON_DIR})
  file(GLOB GAZELAB_PY CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/gazelab/*.py)
  set(copied)
  foreach(f ${GAZELAB_PY})
    get_filename_component(n ${f} NAME)
    add_custom_command(OUTPUT ${GAZELAB_PYTHON_DIR}/${n} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f}
                       ${GAZELAB_PYTHON_DIR}/${n} DEPENDS ${f})
    list(APPEND copied ${GAZELAB_PYTHON_DIR}/${n})
  endforeach()
  add_custom_target(gazelab_python ALL DEPENDS ${copied})
  add_dependencies(_gazelab gazelab_python)
endif()
