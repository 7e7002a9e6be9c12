# SPDX-License-Identifier: GPL-3.0-or-later
# viz tests: data side (no display) and offscreen renders against baselines/ (Xvfb).
telltale_add_gtest(test_viz_scene SOURCES scene_content_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_scene PRIVATE ${PROJECT_SOURCE_DIR})
telltale_add_gtest(test_viz_render SOURCES render_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_render PRIVATE ${PROJECT_SOURCE_DIR})
telltale_add_gtest(test_viz_stream SOURCES mailbox_test.cpp snapshot_scene_test.cpp LIBS telltale::viz LABELS gui)
target_include_directories(test_viz_stream PRIVATE ${PROJECT_SOURCE_DIR})
