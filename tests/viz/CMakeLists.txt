# SPDX-License-Identifier: GPL-3.0-or-later
# viz tests: data side (no display) and offscreen renders against baselines/ (Xvfb).
telltale_add_gtest(test_viz_scene SOURCES scene_content_test.cpp colour_range_test.cpp camera_fit_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_scene PRIVATE ${PROJECT_SOURCE_DIR})
telltale_add_gtest(test_viz_render SOURCES render_test.cpp scene_update_test.cpp bubble_lines_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_render PRIVATE ${PROJECT_SOURCE_DIR})
telltale_add_gtest(test_viz_stream SOURCES snapshot_scene_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_stream PRIVATE ${PROJECT_SOURCE_DIR})
# The latest-wins mailbox (viz/latest_mailbox.h) alone: the ThreadSanitizer build
# (scripts/build.sh tsan) builds this program and runs it, without the snapshot scene tests.
telltale_add_gtest(test_viz_mailbox SOURCES mailbox_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_mailbox PRIVATE ${PROJECT_SOURCE_DIR})

# 3-D view overlays: streamlines, sections, centre of effort; from a real short run; renders.
telltale_add_gtest(test_viz_overlays SOURCES streamlines_test.cpp overlay_content_test.cpp overlays_snapshot_test.cpp
                   boundary_layer_lines_test.cpp readable_defaults_test.cpp
                   LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_overlays PRIVATE ${PROJECT_SOURCE_DIR})
telltale_add_gtest(test_viz_overlays_render SOURCES overlays_render_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_overlays_render PRIVATE ${PROJECT_SOURCE_DIR})

# The run's VTP files (written by hand in solver/io) read back by VTK itself. IOXML is
# listed here only: viz does not read files. No display needed; labelled with the folder.
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
telltale_add_gtest(test_viz_vtp_files SOURCES vtp_files_test.cpp
                   LIBS telltale::io VTK::CommonCore VTK::CommonDataModel VTK::IOXML LABELS gui)
vtk_module_autoinit(TARGETS test_viz_vtp_files MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
find_package(Qt6 REQUIRED COMPONENTS Test)
telltale_add_gtest(test_viz_overlays_gui SOURCES overlays_gui_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_viz_overlays_gui PRIVATE ${PROJECT_SOURCE_DIR})
