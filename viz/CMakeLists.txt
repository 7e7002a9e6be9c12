# SPDX-License-Identifier: GPL-3.0-or-later
# telltale::viz: VTK scene pipelines and the Qt 6 bridge widget (app -> viz -> solver).
# VTK components are listed explicitly: without COMPONENTS Debian's VTK 9.1 pulls its
# Qt 5 modules (GUISupportQt, RenderingQt, ViewsQt) and Qt 5 + Qt 6 cannot share a process.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
# Debian's VTK config defines VTK::mpi, which links MPI::MPI_C (the root enables C).
find_package(MPI COMPONENTS C)
set(TELLTALE_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingUI RenderingFreeType RenderingAnnotation
  InteractionStyle IOImage)
find_package(VTK 9.1 REQUIRED COMPONENTS ${TELLTALE_VTK_COMPONENTS})

add_library(telltale_viz STATIC
  vtk_view_widget.h vtk_view_widget.cpp
  scene.h scene.cpp bar_layout.cpp detail/bar_layout.h camera_fit.cpp detail/camera_fit.h
  scene_fit.cpp detail/scene_fit.h
  scene_content.h scene_content.cpp
  colour_range.h colour_range.cpp
  sail_mesh.cpp detail/sail_mesh.h body_mesh.cpp detail/body_mesh.h detail/vtk_view_impl.h vtk_view_events.cpp
  view_presets.h view_presets.cpp
  offscreen.h offscreen.cpp offscreen_sequence.h offscreen_sequence.cpp
  image.h image.cpp
  latest_mailbox.h
  snapshot_scene.h snapshot_scene.cpp
  streamlines.h streamlines.cpp section.h section.cpp
  overlay_content.h overlay_content.cpp overlays_from_snapshot.h overlays_from_snapshot.cpp
  boundary_layer_lines.h boundary_layer_lines.cpp
  overlays.h overlays.cpp legend_text.h legend_text.cpp overlays_vtk.cpp detail/overlays_vtk.h overlays_offscreen.h overlays_offscreen.cpp)
add_library(telltale::viz ALIAS telltale_viz)
# The off-body flow survey's drawing (viz/detail/flow_layer.h).
target_sources(telltale_viz PRIVATE flow_layer.cpp detail/flow_layer.h)
set_target_properties(telltale_viz PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(telltale_viz PUBLIC ${PROJECT_SOURCE_DIR})
# VTK stays private: the public headers forward-declare the few VTK types they name.
target_link_libraries(telltale_viz
  PUBLIC telltale::solver Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL
  PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS telltale_viz MODULES ${VTK_LIBRARIES})
