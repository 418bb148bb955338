# Screenshot regression tests (label "snapshot") and GUI-under-Xvfb tests (label "views").
#
#   chromaplan_add_snapshot_test(NAME n (WORLD w | LOG) VIEW v SIZE WxH BASELINE b.png
#                                [THRESHOLD t] [ARGS extra snapshot args...]
#                                [EXPECT_DIFFERENT] [PERTURB])
# renders WORLD (a path relative to the source tree; chromaplan-snapshot runs the
# learning with seed 1 unless ARGS say otherwise) or, with LOG, the run log written
# by the snapshot.make_log fixture (`chromaplan learn worlds/default.json --seed 1`)
# with chromaplan-snapshot (no X server) and compares it against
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
  cmake_parse_arguments(S "EXPECT_DIFFERENT;PERTURB;LOG" "NAME;WORLD;VIEW;SIZE;BASELINE;THRESHOLD" "ARGS" ${ARGN})
  if(S_LOG)
    set(S_WORLD ${CHROMAPLAN_SNAPSHOT_LOG})
  endif()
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
      -DWORLD=${S_WORLD}
      -DVIEW=${S_VIEW} -DSIZE=${S_SIZE} "-DEXTRA=${extra}"
      -DBASELINE=${CHROMAPLAN_BASELINE_DIR}/${S_BASELINE}
      -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR} -DNAME=${S_NAME}
      -DTHRESHOLD=${S_THRESHOLD} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_snapshot_test.cmake)
  set_tests_properties(snapshot.${S_NAME} PROPERTIES LABELS snapshot TIMEOUT 120)
  if(S_LOG)
    set_tests_properties(snapshot.${S_NAME} PROPERTIES FIXTURES_REQUIRED snapshot_log)
  endif()
endfunction()

# Fixture: a run log of the default world (seed 1) for the replay snapshots.
set(CHROMAPLAN_SNAPSHOT_LOG ${CMAKE_CURRENT_BINARY_DIR}/run_default/run.cplog)
add_test(NAME snapshot.make_log
  COMMAND ${CMAKE_COMMAND} -DCHROMAPLAN=$<TARGET_FILE:chromaplan> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run_default -P ${CMAKE_CURRENT_SOURCE_DIR}/make_run_log.cmake)
set_tests_properties(snapshot.make_log PROPERTIES LABELS snapshot TIMEOUT 120 FIXTURES_SETUP snapshot_log)

# One line per test. Runs: worlds/default.json, seed 1 (~20 s robot time, 5 colors).
# Points of the run are named by planner events, not times, so planner tuning that
# shifts the timing keeps the tests meaningful (the pixels still change: update the
# baselines): start (frame 0), --after-color green (the first color), --learning blue
# (mid-run: blue's pixels being learnt; the camera shows expected/found/accepted), --end.
chromaplan_add_snapshot_test(NAME all_green          WORLD worlds/default.json VIEW all        SIZE 1280x720 BASELINE all_green.png ARGS --after-color green)
chromaplan_add_snapshot_test(NAME all_end            WORLD worlds/default.json VIEW all        SIZE 1280x720 BASELINE all_end.png ARGS --end)
chromaplan_add_snapshot_test(NAME field_default      WORLD worlds/default.json VIEW field      SIZE 640x480  BASELINE field_default.png)
chromaplan_add_snapshot_test(NAME field_mid          WORLD worlds/default.json VIEW field      SIZE 640x480  BASELINE field_mid.png ARGS --learning blue)
chromaplan_add_snapshot_test(NAME field_topdown_end  WORLD worlds/default.json VIEW field      SIZE 640x480  BASELINE field_topdown_end.png ARGS --top-down --end)
chromaplan_add_snapshot_test(NAME camera_green       WORLD worlds/default.json VIEW camera     SIZE 640x480  BASELINE camera_green.png ARGS --after-color green)
chromaplan_add_snapshot_test(NAME camera_learn_blue  WORLD worlds/default.json VIEW camera     SIZE 640x480  BASELINE camera_learn_blue.png ARGS --learning blue)
chromaplan_add_snapshot_test(NAME camera_learn_pink  WORLD worlds/default.json VIEW camera     SIZE 640x480  BASELINE camera_learn_pink.png ARGS --learning pink)
chromaplan_add_snapshot_test(NAME camera_end         WORLD worlds/default.json VIEW camera     SIZE 640x480  BASELINE camera_end.png ARGS --end)
chromaplan_add_snapshot_test(NAME colorspace_green   WORLD worlds/default.json VIEW colorspace SIZE 640x480  BASELINE colorspace_green.png ARGS --after-color green)
chromaplan_add_snapshot_test(NAME colorspace_end     WORLD worlds/default.json VIEW colorspace SIZE 640x480  BASELINE colorspace_end.png ARGS --end)
# Color space you can read (issue 11 item 2): the 3D view fitted to the data (Gaussians'
# 3 sigma and the map's cells) with Y/Cb/Cr axes, ticks every 32 and the legend; the
# whole cube (the "Full cube" button); the 1-sigma shells alone; the 2D projections
# through a slice of the third channel with the map's plane under the ellipses, Cb-Cr with
# the hover tooltip (--mouse, window pixels), the 1-sigma view with the tooltip of yellow's mean.
chromaplan_add_snapshot_test(NAME colorspace_full_cube WORLD worlds/default.json VIEW colorspace SIZE 640x480 BASELINE colorspace_full_cube.png ARGS --end --full-cube)
chromaplan_add_snapshot_test(NAME colorspace_sigma1  WORLD worlds/default.json VIEW colorspace SIZE 640x480  BASELINE colorspace_sigma1.png ARGS --end --shells 1 --mouse 300,232)
chromaplan_add_snapshot_test(NAME colorspace_cbcr    WORLD worlds/default.json VIEW colorspace-cbcr SIZE 640x480 BASELINE colorspace_cbcr.png ARGS --end --map-slice 120 --mouse 222,330)
chromaplan_add_snapshot_test(NAME colorspace_ycb     WORLD worlds/default.json VIEW colorspace-ycb SIZE 640x480 BASELINE colorspace_ycb.png ARGS --end --map-slice 128)
chromaplan_add_snapshot_test(NAME colorspace_ycr     WORLD worlds/default.json VIEW colorspace-ycr SIZE 640x480 BASELINE colorspace_ycr.png ARGS --end --map-slice 120)
# ... and their negative twins: the other view, slice, shells or no hover must be rejected.
chromaplan_add_snapshot_test(NAME negative_fitted_vs_full WORLD worlds/default.json VIEW colorspace SIZE 640x480 BASELINE colorspace_end.png EXPECT_DIFFERENT ARGS --end --full-cube)
chromaplan_add_snapshot_test(NAME negative_sigma_all  WORLD worlds/default.json VIEW colorspace SIZE 640x480 BASELINE colorspace_sigma1.png EXPECT_DIFFERENT ARGS --end --mouse 300,232)
chromaplan_add_snapshot_test(NAME negative_cbcr_slice WORLD worlds/default.json VIEW colorspace-cbcr SIZE 640x480 BASELINE colorspace_cbcr.png EXPECT_DIFFERENT ARGS --end --map-slice 60 --mouse 222,330)
chromaplan_add_snapshot_test(NAME negative_ycb_as_ycr WORLD worlds/default.json VIEW colorspace-ycr SIZE 640x480 BASELINE colorspace_ycb.png EXPECT_DIFFERENT ARGS --end --map-slice 128)
chromaplan_add_snapshot_test(NAME negative_ycr_no_ellipses WORLD worlds/default.json VIEW colorspace-ycr SIZE 640x480 BASELINE colorspace_ycr.png EXPECT_DIFFERENT ARGS --end --map-slice 120 --shells none)
chromaplan_add_snapshot_test(NAME negative_cbcr_no_hover WORLD worlds/default.json VIEW colorspace-cbcr SIZE 640x480 BASELINE colorspace_cbcr.png EXPECT_DIFFERENT ARGS --end --map-slice 120)
# Workbench color selection (Colors table click): Camera shows only yellow's label, Color
# space dims the other colors, Field 3D outlines yellow's regions and dims the rest.
chromaplan_add_snapshot_test(NAME all_select_yellow  WORLD worlds/default.json VIEW all        SIZE 1280x720 BASELINE all_select_yellow.png ARGS --end --select-color yellow)
chromaplan_add_snapshot_test(NAME editor_violation   WORLD tests/data/snapshot_violation.json VIEW editor SIZE 800x500 BASELINE editor_violation.png ARGS --select beacon_blue_pink --no-run)
chromaplan_add_snapshot_test(NAME editor_violation_green WORLD tests/data/snapshot_violation.json VIEW editor SIZE 800x500 BASELINE editor_violation_green.png ARGS --select beacon_blue_pink --after-color green)
chromaplan_add_snapshot_test(NAME editor_violation_end   WORLD tests/data/snapshot_violation.json VIEW editor SIZE 800x500 BASELINE editor_violation_end.png ARGS --select beacon_blue_pink --end)
# Map corrections (issue 11 item 1): a box of the wall painted pink (every pixel sharing its
# cells turns pink), the inspector's crosshair and readout on a pixel, and the corrected
# map's slice at that pixel's luma.
chromaplan_add_snapshot_test(NAME camera_corrected   WORLD worlds/default.json VIEW camera     SIZE 640x480  BASELINE camera_corrected.png ARGS --end --correct 90,10,40,20=pink --inspect 100,20)
chromaplan_add_snapshot_test(NAME colorspace_corrected WORLD worlds/default.json VIEW colorspace-cbcr SIZE 640x480 BASELINE colorspace_corrected.png ARGS --end --correct 90,10,40,20=pink --map-slice 129)
chromaplan_add_snapshot_test(NAME negative_uncorrected WORLD worlds/default.json VIEW camera   SIZE 640x480  BASELINE camera_corrected.png EXPECT_DIFFERENT ARGS --end --inspect 100,20)
# Camera overlays (issue 11 item 4): the accepted pixels outlined (translucent cyan, the
# default) with the legend; filled ("fill") they must differ.
chromaplan_add_snapshot_test(NAME camera_accepted_outline WORLD worlds/default.json VIEW camera SIZE 640x480 BASELINE camera_accepted_outline.png ARGS --learning yellow)
chromaplan_add_snapshot_test(NAME negative_accepted_fill  WORLD worlds/default.json VIEW camera SIZE 640x480 BASELINE camera_accepted_outline.png EXPECT_DIFFERENT ARGS --learning yellow --accepted-fill)
# Replays of the fixture's run log (the planner re-run over the logged frames). The
# camera replay shares the live run's baseline: replaying must reproduce the live pixels.
chromaplan_add_snapshot_test(NAME replay_all_end     LOG VIEW all        SIZE 1280x720 BASELINE replay_all_end.png ARGS --end)
chromaplan_add_snapshot_test(NAME replay_camera_pink LOG VIEW camera     SIZE 640x480  BASELINE camera_learn_pink.png ARGS --learning pink)
# Negative tests: the comparison must reject these.
# Issue 11 item 3: the timeline's event ticks (run view) and Field 3D's 0.5 m grid and
# marker legend (top-down, while blue is learnt); each negative switches the feature off.
chromaplan_add_snapshot_test(NAME run_timeline_end   WORLD worlds/default.json VIEW run   SIZE 1280x720 BASELINE run_timeline_end.png ARGS --end)
chromaplan_add_snapshot_test(NAME negative_no_event_ticks WORLD worlds/default.json VIEW run SIZE 1280x720 BASELINE run_timeline_end.png EXPECT_DIFFERENT ARGS --end --no-event-ticks)
# --mouse hovers: the tooltip of the ticks at the run's end (the mouse on the strip's right end,
# under the slider), and Field 3D's cursor x/y; without the mouse they must be gone.
chromaplan_add_snapshot_test(NAME run_timeline_tooltip WORLD worlds/default.json VIEW run SIZE 1280x720 BASELINE run_timeline_tooltip.png ARGS --end --mouse 1262,586)
chromaplan_add_snapshot_test(NAME negative_no_tooltip WORLD worlds/default.json VIEW run SIZE 1280x720 BASELINE run_timeline_tooltip.png EXPECT_DIFFERENT ARGS --end)
chromaplan_add_snapshot_test(NAME field_cursor       WORLD worlds/default.json VIEW field SIZE 640x480  BASELINE field_cursor.png ARGS --top-down --learning blue --mouse 200,150)
chromaplan_add_snapshot_test(NAME negative_no_cursor WORLD worlds/default.json VIEW field SIZE 640x480  BASELINE field_cursor.png EXPECT_DIFFERENT ARGS --top-down --learning blue)
chromaplan_add_snapshot_test(NAME field_grid_legend  WORLD worlds/default.json VIEW field SIZE 640x480  BASELINE field_grid_legend.png ARGS --top-down --learning blue)
chromaplan_add_snapshot_test(NAME negative_no_field_guides WORLD worlds/default.json VIEW field SIZE 640x480 BASELINE field_grid_legend.png EXPECT_DIFFERENT ARGS --top-down --learning blue --no-field-guides)
# Issue 13 item 4: an unknown start's bootstrap, top-down, at the middle of the frames that
# show its pose modes (the chosen one green, the others amber, dropped grey, each labelled,
# with legend entries); without them (--no-modes) the picture must differ.
chromaplan_add_snapshot_test(NAME field_bootstrap_modes WORLD worlds/default.json VIEW field SIZE 640x480 BASELINE field_bootstrap_modes.png ARGS --unknown-start --modes --top-down)
chromaplan_add_snapshot_test(NAME negative_no_modes  WORLD worlds/default.json VIEW field SIZE 640x480  BASELINE field_bootstrap_modes.png EXPECT_DIFFERENT ARGS --unknown-start --modes --top-down --no-modes)

chromaplan_add_snapshot_test(NAME negative_other_world WORLD worlds/swapped_pink_blue.json VIEW field SIZE 640x480 BASELINE field_default.png EXPECT_DIFFERENT)
chromaplan_add_snapshot_test(NAME negative_3x3_block   WORLD worlds/default.json VIEW field SIZE 640x480 BASELINE field_default.png PERTURB)
chromaplan_add_snapshot_test(NAME negative_other_time  WORLD worlds/default.json VIEW camera SIZE 640x480 BASELINE camera_learn_blue.png EXPECT_DIFFERENT ARGS --learning pink)
chromaplan_add_snapshot_test(NAME negative_other_seed  WORLD worlds/default.json VIEW field SIZE 640x480 BASELINE field_mid.png EXPECT_DIFFERENT ARGS --learning blue --seed 7)

# Refresh every baseline (normal snapshot tests only) from the current build.
add_custom_target(update-baselines
  COMMAND ${CMAKE_COMMAND} -E env CHROMAPLAN_UPDATE_BASELINES=1
          ${CMAKE_CTEST_COMMAND} --test-dir ${PROJECT_BINARY_DIR} -L snapshot -E "negative_" --output-on-failure
  DEPENDS chromaplan chromaplan-snapshot chromaplan-image-compare
  USES_TERMINAL)

# ---- Arguments of the GUI executables (label "views", no display): the same parser as
# the CLI (app/common/args.hpp), so a bad number or unknown option is exit 2 naming it.
#   chromaplan_add_usage_test(NAME EXE RC REGEX ARGS...)
function(chromaplan_add_usage_test name exe rc match)
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME usage.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> "-DARGS=${args}" -DEXPECT_RC=${rc} "-DMATCH=${match}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_usage_test.cmake)
  set_tests_properties(usage.${name} PROPERTIES LABELS views TIMEOUT 30)
endfunction()
set(w ${PROJECT_SOURCE_DIR}/worlds/default.json)
set(o ${CMAKE_CURRENT_BINARY_DIR}/usage_never_written.png)
chromaplan_add_usage_test(snapshot_frame_abc     chromaplan-snapshot 2 "option --frame expects an integer, got 'abc'" ${w} --frame abc --out ${o})
chromaplan_add_usage_test(snapshot_frame_negative chromaplan-snapshot 2 "option --frame" ${w} --frame -3 --out ${o})
chromaplan_add_usage_test(snapshot_at_suffix     chromaplan-snapshot 2 "option --at expects a number, got '1.5s'" ${w} --at 1.5s --out ${o})
chromaplan_add_usage_test(snapshot_seed_negative chromaplan-snapshot 2 "option --seed" ${w} --seed -1 --out ${o})
chromaplan_add_usage_test(snapshot_map_slice     chromaplan-snapshot 2 "option --map-slice" ${w} --map-slice 300 --out ${o})
chromaplan_add_usage_test(snapshot_map_slice_3d  chromaplan-snapshot 2 "option --map-slice needs a 2D color space view" ${w} --map-slice 10 --out ${o})
chromaplan_add_usage_test(snapshot_plane_view    chromaplan-snapshot 2 "option --view: unknown view 'colorspace-crcb'" ${w} --view colorspace-crcb --out ${o})
chromaplan_add_usage_test(snapshot_shells        chromaplan-snapshot 2 "option --shells expects sigmas from 1,2,3" ${w} --shells 1,4 --out ${o})
chromaplan_add_usage_test(snapshot_mouse         chromaplan-snapshot 2 "option --mouse expects X,Y" ${w} --mouse 3 --out ${o})
chromaplan_add_usage_test(snapshot_size          chromaplan-snapshot 2 "option --size" ${w} --size 10x10 --out ${o})
chromaplan_add_usage_test(snapshot_view          chromaplan-snapshot 2 "option --view: unknown view 'nope'" ${w} --view nope --out ${o})
chromaplan_add_usage_test(snapshot_unknown       chromaplan-snapshot 2 "unknown option --bogus" ${w} --bogus --out ${o})
chromaplan_add_usage_test(snapshot_no_out        chromaplan-snapshot 2 "--out" ${w})
chromaplan_add_usage_test(snapshot_two_worlds    chromaplan-snapshot 2 "expected one WORLD or LOG" ${w} ${w} --out ${o})
chromaplan_add_usage_test(snapshot_help          chromaplan-snapshot 0 "usage: chromaplan-snapshot" --help)
chromaplan_add_usage_test(snapshot_modes_known   chromaplan-snapshot 1 "--modes: the run shows no bootstrap pose modes" ${w} --modes --out ${o})
chromaplan_add_usage_test(snapshot_correct       chromaplan-snapshot 2 "option --correct expects X,Y,W,H=COLOR" ${w} --correct 1,2,3=pink --out ${o})
chromaplan_add_usage_test(snapshot_correct_empty chromaplan-snapshot 2 "option --correct expects" ${w} --correct 1,2,0,4=pink --out ${o})
chromaplan_add_usage_test(snapshot_inspect       chromaplan-snapshot 2 "option --inspect expects X,Y, got '1,x'" ${w} --inspect 1,x --out ${o})
chromaplan_add_usage_test(gui_benchmark_abc      chromaplan-gui 2 "option --benchmark-frames expects an integer, got 'abc'" --benchmark-frames abc)
chromaplan_add_usage_test(gui_benchmark_zero     chromaplan-gui 2 "option --benchmark-frames expects a positive integer" --benchmark-frames 0)
chromaplan_add_usage_test(gui_seed               chromaplan-gui 2 "option --seed" --seed x1)
chromaplan_add_usage_test(gui_size               chromaplan-gui 2 "option --size" --size 1600)
chromaplan_add_usage_test(gui_unknown            chromaplan-gui 2 "unknown option -x" ${w} -x)
chromaplan_add_usage_test(gui_two_worlds         chromaplan-gui 2 "expected at most one WORLD or LOG" ${w} ${w})
chromaplan_add_usage_test(gui_help               chromaplan-gui 0 "usage: chromaplan-gui" --help)
chromaplan_add_usage_test(gui_ui_scale_abc       chromaplan-gui 2 "option --ui-scale expects a number, got 'abc'" --ui-scale abc)
chromaplan_add_usage_test(gui_ui_scale_range     chromaplan-gui 2 "option --ui-scale expects a number from 0.5 to 4, got '9'" --ui-scale 9)
chromaplan_add_usage_test(gui_ini_and_no_ini     chromaplan-gui 2 "--no-ini and --ini" --no-ini --ini x.ini)

# ---- The Workbench's GL-free parts (run player, panel table, texture pixels): label "views"
# The panel table pulls in the draw functions and so the Workbench's GL calls: link a GL
# (the executables get theirs from the GLFW / OSMesa backends). No context is created.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
add_executable(test_workbench_parts test_workbench_parts.cpp test_frame_damage.cpp)
target_link_libraries(test_workbench_parts PRIVATE chromaplan_views OpenGL::GL GTest::gtest_main chromaplan_warnings)
gtest_discover_tests(test_workbench_parts PROPERTIES LABELS views DISCOVERY_TIMEOUT 60)

# ---- GUI under a real (virtual) display: label "views"
find_program(CHROMAPLAN_XVFB_RUN xvfb-run)
if(CHROMAPLAN_XVFB_RUN)
  #   chromaplan_add_gui_test(NAME CHECK [LOG] [SIZE WxH] [ARGS more chromaplan-gui arguments...])
  # LOG: needs the snapshot.make_log fixture (@OUTDIR@/run_default/run.cplog and colormap.cpmap).
  # A NAME.ini.in next to the script is configured to @OUTDIR@/NAME.ini before the run, and a
  # NAME.pre.cmake is run first (with CHROMAPLAN, the CLI) to make its input files.
  function(chromaplan_add_gui_test name check)
    cmake_parse_arguments(G "LOG" "SIZE" "ARGS" ${ARGN})
    string(REPLACE ";" "|" extra "${G_ARGS}")  # decoded in run_gui_test.cmake
    add_test(NAME views.${name}
      COMMAND ${CMAKE_COMMAND}
        -DGUI=$<TARGET_FILE:chromaplan-gui> -DCHROMAPLAN=$<TARGET_FILE:chromaplan>
        -DSCRIPT_IN=${CMAKE_CURRENT_SOURCE_DIR}/${name}.script.in
        -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DNAME=${name} -DCHECK=${check} "-DARGS=${extra}" -DSIZE=${G_SIZE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.cmake)
    set_tests_properties(views.${name} PROPERTIES LABELS views TIMEOUT 180)
    if(G_LOG)
      set_tests_properties(views.${name} PROPERTIES FIXTURES_REQUIRED snapshot_log)
    endif()
  endfunction()
  chromaplan_add_gui_test(gui_move_violation moved-json)
  chromaplan_add_gui_test(gui_smoke screenshot)
  chromaplan_add_gui_test(gui_run run)
  chromaplan_add_gui_test(gui_benchmark benchmark)
  # Issue 11 item 5: idle frames re-render no VTK view; camera, run state and the old mode do.
  chromaplan_add_gui_test(gui_render_on_demand none)
  # ... and a drawn frame redraws only what changed, to the same pixels as a whole redraw.
  chromaplan_add_gui_test(gui_partial_redraw partial-redraw)
  # ... and its window check fails when a drawn frame is not presented.
  chromaplan_add_gui_test(gui_window_shown_negative window-not-shown)
  chromaplan_add_gui_test(gui_bad_number script-error)
  # Issue 11 fixes: Ctrl+Q, shortcuts vs. dialogs, a missing world, stale runs, window size
  # and UI scale. Arguments with @OUTDIR@ are substituted by run_gui_test.cmake.
  chromaplan_add_gui_test(gui_quit_shortcut none)
  chromaplan_add_gui_test(gui_quit_prompt none)
  chromaplan_add_gui_test(gui_shortcut_focus none)
  chromaplan_add_gui_test(gui_menu_focus none)
  chromaplan_add_gui_test(gui_missing_world none ARGS @OUTDIR@/no_such_world.json)
  chromaplan_add_gui_test(gui_stale_run none)
  chromaplan_add_gui_test(gui_map_corrections corrections)
  # Issue 11 item 4, files, layout and menus: the file dialog; File > Open run log / color map
  # and recent files (kept in the ini file, a missing one dropped); export next to the world,
  # final models, the camera frame at native size; --camera/--map without a world; tiling and
  # View > Reset layout; menu items and Ctrl+R from the script; the quit prompt for unexported
  # map corrections.
  chromaplan_add_gui_test(gui_file_dialog none)
  chromaplan_add_gui_test(gui_open_log_map none LOG)
  chromaplan_add_gui_test(gui_recent_files recent-ini ARGS --ini @OUTDIR@/gui_recent_files.ini)
  chromaplan_add_gui_test(gui_export_defaults export-final)
  chromaplan_add_gui_test(gui_export_current_frame export-frame-ini ARGS --no-run --ini @OUTDIR@/gui_export_current_frame.ini)
  chromaplan_add_gui_test(gui_camera_map_only none LOG
                          ARGS --camera @SOURCE_DIR@/assets/samples/static-default/frames
                               --map @OUTDIR@/gui_camera_map_only.cpmap)
  chromaplan_add_gui_test(gui_map_colors screenshot LOG)
  chromaplan_add_gui_test(gui_layout none)
  chromaplan_add_gui_test(gui_menu_actions none)
  chromaplan_add_gui_test(gui_quit_corrections none)
  # Issue 11 item 4: Ctrl+R, Run > Run learning... and Ctrl+Q as real X events (xdotool), not
  # GLFW callbacks. Skipped (not passed) when xdotool is missing.
  chromaplan_add_gui_test(gui_xdotool_keys xdotool SIZE 1280x720)
  set_tests_properties(views.gui_xdotool_keys PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: xdotool is not installed")
  # Issue 11 item 2: the Color space panel's full cube, sigma toggles and projections, rendered on demand.
  chromaplan_add_gui_test(gui_colorspace none)
  # Issue 11 item 3: Home/End go to the first/last frame, [ and ] change the speed (0.25x..4x).
  chromaplan_add_gui_test(gui_timeline none)
  # `cmake --install` into a fresh prefix: the installed chromaplan, chromaplan-snapshot and
  # chromaplan-gui run from outside the tree and find the installed assets (font, icon, layout).
  add_test(NAME views.install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
            -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
  set_tests_properties(views.install PROPERTIES LABELS views TIMEOUT 300)
  chromaplan_add_gui_test(gui_window_ui_scale ui-scale-ini SIZE 2400x1400
                          ARGS --ui-scale 1.5 --ini @OUTDIR@/gui_window_ui_scale.ini)
endif()
