# Screenshot regression tests (label "snapshot") and GUI-under-Xvfb tests (label "views").
#
#   chromaplan_add_snapshot_test(NAME n WORLD w VIEW v SIZE WxH BASELINE b.png
#                                [THRESHOLD t] [ARGS extra snapshot args...]
#                                [EXPECT_DIFFERENT] [PERTURB])
# renders WORLD with chromaplan-snapshot (no X server) and compares it against
# tests/baselines/BASELINE with vtkImageDifference. On failure <n>.actual.png and
# <n>.diff.png are left in this build directory and the update command is printed.
# EXPECT_DIFFERENT / PERTURB make negative tests: the comparison must reject.
# Baselines: scripts/update-baselines.sh [NAME...]  or  cmake --build BUILD --target update-baselines

# Imported VTK targets are directory-scoped: find them again here (MPI first, as in views.cmake).
find_package(MPI COMPONENTS C REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage ImagingCore)

add_executable(chromaplan-image-compare image_compare.cpp)
target_link_libraries(chromaplan-image-compare PRIVATE VTK::IOImage VTK::ImagingCore VTK::CommonCore
                                                       VTK::CommonDataModel chromaplan_warnings)
vtk_module_autoinit(TARGETS chromaplan-image-compare MODULES VTK::IOImage VTK::ImagingCore)

set(CHROMAPLAN_BASELINE_DIR ${PROJECT_SOURCE_DIR}/tests/baselines)

function(chromaplan_add_snapshot_test)
  cmake_parse_arguments(S "EXPECT_DIFFERENT;PERTURB" "NAME;WORLD;VIEW;SIZE;BASELINE;THRESHOLD" "ARGS" ${ARGN})
  if(NOT S_THRESHOLD)
    set(S_THRESHOLD 0.15)
  endif()
  if(NOT S_SIZE)
    set(S_SIZE 640x480)
  endif()
  set(mode normal)
  if(S_EXPECT_DIFFERENT)
    set(mode expect-different)
  elseif(S_PERTURB)
    set(mode perturb)
  endif()
  string(REPLACE ";" "|" extra "${S_ARGS}")  # decoded in run_snapshot_test.cmake
  add_test(NAME snapshot.${S_NAME}
    COMMAND ${CMAKE_COMMAND}
      -DSNAPSHOT=$<TARGET_FILE:chromaplan-snapshot>
      -DCOMPARE=$<TARGET_FILE:chromaplan-image-compare>
      -DWORLD=${PROJECT_SOURCE_DIR}/${S_WORLD}
      -DVIEW=${S_VIEW} -DSIZE=${S_SIZE} "-DEXTRA=${extra}"
      -DBASELINE=${CHROMAPLAN_BASELINE_DIR}/${S_BASELINE}
      -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR} -DNAME=${S_NAME}
      -DTHRESHOLD=${S_THRESHOLD} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_snapshot_test.cmake)
  set_tests_properties(snapshot.${S_NAME} PROPERTIES LABELS snapshot TIMEOUT 120)
endfunction()

# One line per test.
chromaplan_add_snapshot_test(NAME all_default        WORLD worlds/default.json VIEW all        SIZE 1280x720 BASELINE all_default.png ARGS --frame 250)
chromaplan_add_snapshot_test(NAME field_default      WORLD worlds/default.json VIEW field      SIZE 640x480  BASELINE field_default.png)
chromaplan_add_snapshot_test(NAME field_topdown      WORLD worlds/default.json VIEW field      SIZE 640x480  BASELINE field_topdown.png ARGS --top-down --frame 150)
chromaplan_add_snapshot_test(NAME camera_default     WORLD worlds/default.json VIEW camera     SIZE 640x480  BASELINE camera_default.png ARGS --frame 60)
chromaplan_add_snapshot_test(NAME colorspace_end     WORLD worlds/default.json VIEW colorspace SIZE 640x480  BASELINE colorspace_end.png ARGS --frame end)
chromaplan_add_snapshot_test(NAME editor_violation   WORLD tests/data/snapshot_violation.json VIEW editor SIZE 800x500 BASELINE editor_violation.png ARGS --select beacon_blue_pink)
# Negative tests: the comparison must reject these.
chromaplan_add_snapshot_test(NAME negative_other_world WORLD worlds/swapped_pink_blue.json VIEW field SIZE 640x480 BASELINE field_default.png EXPECT_DIFFERENT)
chromaplan_add_snapshot_test(NAME negative_3x3_block   WORLD worlds/default.json VIEW field SIZE 640x480 BASELINE field_default.png PERTURB)

# Refresh every baseline (normal snapshot tests only) from the current build.
add_custom_target(update-baselines
  COMMAND ${CMAKE_COMMAND} -E env CHROMAPLAN_UPDATE_BASELINES=1
          ${CMAKE_CTEST_COMMAND} --test-dir ${PROJECT_BINARY_DIR} -L snapshot -E "negative_" --output-on-failure
  DEPENDS chromaplan-snapshot chromaplan-image-compare
  USES_TERMINAL)

# ---- GUI under a real (virtual) display: label "views"
find_program(CHROMAPLAN_XVFB_RUN xvfb-run)
if(CHROMAPLAN_XVFB_RUN)
  function(chromaplan_add_gui_test name check)
    add_test(NAME views.${name}
      COMMAND ${CMAKE_COMMAND}
        -DGUI=$<TARGET_FILE:chromaplan-gui>
        -DSCRIPT_IN=${CMAKE_CURRENT_SOURCE_DIR}/${name}.script.in
        -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DNAME=${name} -DCHECK=${check}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.cmake)
    set_tests_properties(views.${name} PROPERTIES LABELS views TIMEOUT 180)
  endfunction()
  chromaplan_add_gui_test(gui_move_violation moved-json)
  chromaplan_add_gui_test(gui_smoke screenshot)
  chromaplan_add_gui_test(gui_benchmark benchmark)
endif()
