# SPDX-License-Identifier: GPL-3.0-or-later
# telltale: the Qt 6 desktop application. The window code is a library so that the
# GUI tests (tests/app) can build a MainWindow without starting the executable.
# The editing side (document model, editors, plots): telltale_gui_panels.
add_subdirectory(document)
add_subdirectory(editors)
add_subdirectory(plots)

add_library(telltale_gui STATIC
  main_window.h main_window.cpp
  default_scene.h default_scene.cpp
  warm_up.h warm_up.cpp
  first_frame_capture.h first_frame_capture.cpp
  main_window_run.cpp
  main_window_project.cpp
  main_window_view.cpp
  main_window_run_control.cpp
  main_window_export.cpp
  main_window_colour.cpp
  main_window_import.cpp
  run/run_controller.h run/run_controller.cpp
  run/run_panel.h run/run_panel.cpp
  run/live_text.h run/live_text.cpp
  run/run_guard.h run/run_guard.cpp
  run/series_export.h run/series_export.cpp
  run/flow_slice_controls.h run/flow_slice_controls.cpp)
add_library(telltale::gui ALIAS telltale_gui)
set_target_properties(telltale_gui PROPERTIES AUTOMOC ON)
target_include_directories(telltale_gui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(telltale_gui PUBLIC telltale::viz telltale::gui_panels)

add_executable(telltale main.cpp telltale.qrc)
set_target_properties(telltale PROPERTIES AUTORCC ON)
target_link_libraries(telltale PRIVATE telltale::gui)
install(TARGETS telltale RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
