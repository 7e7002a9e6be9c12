# SPDX-License-Identifier: GPL-3.0-or-later
# Desktop application tests (label gui; they need Xvfb: scripts/test.sh runs ctest
# under xvfb-run -a).
find_package(Qt6 REQUIRED COMPONENTS Test)

add_test(NAME app_links_no_qt5
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:telltale> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.cmake)
set_tests_properties(app_links_no_qt5 PROPERTIES LABELS gui)

telltale_add_gtest(test_app_smoke SOURCES smoke_test.cpp LIBS telltale::viz Qt6::Core LABELS gui)
target_include_directories(test_app_smoke PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_app_smoke PRIVATE TELLTALE_GUI_BINARY="$<TARGET_FILE:telltale>")
add_dependencies(test_app_smoke telltale)

telltale_add_gtest(test_app_window SOURCES main_window_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_window PRIVATE ${PROJECT_SOURCE_DIR})

# Editing side of the desktop application (app/gui/document, editors, plots): telltale_gui_panels.
foreach(t document editors trim_editor plots fibre_editor sweep_plot vpp_polar)
  telltale_add_gtest(test_gui_${t} SOURCES ${t}_test.cpp LIBS telltale::gui_panels Qt6::Test LABELS gui)
  target_include_directories(test_gui_${t} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

telltale_add_gtest(test_app_run SOURCES run_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_run PRIVATE ${PROJECT_SOURCE_DIR})

# Image baselines of the 2-D views (tests/app/baselines), compared by viz/image.h's SSIM / RMS.
telltale_add_gtest(test_gui_baseline_2d SOURCES baseline_2d_test.cpp LIBS telltale::gui_panels telltale::viz Qt6::Test LABELS gui)
target_include_directories(test_gui_baseline_2d PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})

# Pause / continue, apply trim & continue, File > Export (app/gui/run, main_window_export.cpp).
telltale_add_gtest(test_app_run_control SOURCES run_control_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_run_control PRIVATE ${PROJECT_SOURCE_DIR})

# A trim the runner refuses (sails that touch) leaves the run continuable (app/gui/run/run_controller.cpp).
telltale_add_gtest(test_app_trim_refusal SOURCES trim_refusal_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_trim_refusal PRIVATE ${PROJECT_SOURCE_DIR})

# The run's step budget comes from the Runner (app/gui/run/run_controller.cpp).
telltale_add_gtest(test_app_run_budget SOURCES run_budget_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_run_budget PRIVATE ${PROJECT_SOURCE_DIR})

# A run's presentation is one flush of the window (app/gui/plots, app/gui/run/live_text.h).
telltale_add_gtest(test_app_window_flush SOURCES window_flush_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_window_flush PRIVATE ${PROJECT_SOURCE_DIR})

# Closing with unsaved edits (main_window.cpp closeEvent, ~Document).
telltale_add_gtest(test_app_quit SOURCES quit_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_quit PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})

# The Run menu's actions and the background File > Export (app/gui/run/series_export.*).
telltale_add_gtest(test_app_menu_export SOURCES run_menu_test.cpp export_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_menu_export PRIVATE ${PROJECT_SOURCE_DIR})

# New / Open / Recent / Save as, clearing the run, Esc and the stale banner, kill -9 recovery
# (app/gui/main_window_project.cpp, app/gui/document).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingAnnotation)
telltale_add_gtest(test_app_project_life SOURCES project_life_test.cpp
                   LIBS telltale::gui Qt6::Test VTK::CommonCore VTK::RenderingCore VTK::RenderingAnnotation LABELS gui)
target_include_directories(test_app_project_life PRIVATE ${PROJECT_SOURCE_DIR})

# The results panel against the CLI's summary.json and history.csv (app/gui/plots/results_*).
telltale_add_gtest(test_app_results SOURCES results_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_results PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_app_results PRIVATE TELLTALE_CLI_BINARY="$<TARGET_FILE:telltale-cli>")
add_dependencies(test_app_results telltale-cli)

# File > Import > Sailcut sail (app/gui/main_window_import.cpp).
telltale_add_gtest(test_app_import SOURCES import_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_import PRIVATE ${PROJECT_SOURCE_DIR})
# The mast and hull drawn in the 3-D view after a run (viz/scene.cpp, viz/snapshot_scene.cpp).
telltale_add_gtest(test_app_bodies_view SOURCES bodies_view_test.cpp
                   LIBS telltale::gui Qt6::Test VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore LABELS gui)
target_include_directories(test_app_bodies_view PRIVATE ${PROJECT_SOURCE_DIR})

# The new user's story of docs/new-user.md (open, edit a trim, run, results, compare two
# trims, export); TELLTALE_TOUR_DIR=folder also writes its pictures.
telltale_add_gtest(test_app_tour SOURCES tour_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_tour PRIVATE ${PROJECT_SOURCE_DIR})

# The memory estimate before a run and the output-folder lock for the exports
# (app/gui/run/run_guard.h, io/output_folder.h).
telltale_add_gtest(test_app_run_guard SOURCES run_guard_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_run_guard PRIVATE ${PROJECT_SOURCE_DIR})

# What the new user's tour found rough: the run strip before a run, the legend's place, the
# Properties dock's height, the mast line over the luff (app/gui, viz/overlays.cpp).
telltale_add_gtest(test_app_tour_items SOURCES tour_items_test.cpp
                   LIBS telltale::gui Qt6::Test VTK::CommonCore VTK::RenderingCore LABELS gui)
target_include_directories(test_app_tour_items PRIVATE ${PROJECT_SOURCE_DIR})

# The off-body slice plane a designer moves (app/gui/run/flow_slice_controls.h).
telltale_add_gtest(test_app_flow_slice SOURCES flow_slice_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_flow_slice PRIVATE ${PROJECT_SOURCE_DIR})

# A run's first frames compile no shaders (app/gui/warm_up.h).
telltale_add_gtest(test_app_first_frame SOURCES first_frame_test.cpp LIBS telltale::gui Qt6::Test LABELS gui)
target_include_directories(test_app_first_frame PRIVATE ${PROJECT_SOURCE_DIR})
