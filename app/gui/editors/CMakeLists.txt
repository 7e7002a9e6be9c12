# SPDX-License-Identifier: GPL-3.0-or-later
# Project tree, property editor and the editors of telltale_gui_panels (see ../document).
target_sources(telltale_gui_panels PRIVATE
  item_ref.h
  property_fields.h property_fields.cpp
  project_tree.h project_tree.cpp
  property_editor.h property_editor.cpp
  sail_plan_editor.h sail_plan_editor.cpp
  section_view.h section_view.cpp
  mould_editor.h mould_editor.cpp
  trim_editor.h trim_editor.cpp
  wind_editor.h wind_editor.cpp
  gradient_plot.h gradient_plot.cpp
  fibre_plan.h fibre_plan.cpp
  fibre_canvas.h fibre_canvas.cpp side_view.h
  fibre_editor.h fibre_editor.cpp
  panels.h panels.cpp)
