# SPDX-License-Identifier: GPL-3.0-or-later
# telltale_gui_panels: the document model (here), the project tree, property editor and
# editors (../editors), the 2-D plots (../plots). The main window links it and calls
# telltale::gui::install_panels (editors/panels.h).
find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
add_library(telltale_gui_panels STATIC
  units.h units.cpp
  default_project.h default_project.cpp
  edit_command.h edit_command.cpp
  autosave.h autosave.cpp
  recent_files.h recent_files.cpp
  document.h document.cpp)
add_library(telltale::gui_panels ALIAS telltale_gui_panels)
set_target_properties(telltale_gui_panels PROPERTIES AUTOMOC ON)
target_include_directories(telltale_gui_panels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(telltale_gui_panels PUBLIC telltale::solver Qt6::Widgets Qt6::Charts)
