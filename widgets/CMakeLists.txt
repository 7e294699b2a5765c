# pfslam_scene (VTK, no Qt) and pfslam_widgets (Qt6 Widgets) land here.

# pfslam_scene: snapshot → VTK actors, charts, offscreen render and figure export.
# Links VTK and core only (no Qt).
add_library(pfslam_scene STATIC
  scene/camera_2d.cpp
  scene/charts.cpp
  scene/engine_labels.cpp
  scene/figure_export.cpp
  scene/history_recorder.cpp
  scene/map_figure.cpp
  scene/map_scene.cpp
  scene/offscreen_render.cpp
  scene/run_figures.cpp
  scene/run_overlay.cpp
  scene/detail/colour_maps.cpp
  scene/detail/glyph_shapes.cpp
  scene/detail/grid_layer.cpp
  scene/detail/legend_layer.cpp
  scene/detail/particle_layer.cpp
  scene/detail/polyline_layer.cpp
  scene/detail/robot_layer.cpp
  scene/detail/scale_bar.cpp
  scene/detail/scan_layer.cpp
  scene/detail/texture_layer.cpp)
set_target_properties(pfslam_scene PROPERTIES AUTOMOC OFF)
target_include_directories(pfslam_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_scene PUBLIC pfslam_core ${VTK_LIBRARIES} opencv_core
  PRIVATE opencv_imgcodecs opencv_imgproc ZLIB::ZLIB pfslam_warnings)
# VTK's object factories (OpenGL2 render window, FreeType text, GL2PS exporter, context
# device) register through generated autoinit code.
vtk_module_autoinit(TARGETS pfslam_scene MODULES ${VTK_LIBRARIES})

# pfslam_vtkview: the widget that hosts VTK renderers (the Qt ↔ VTK bridge).
add_library(pfslam_vtkview STATIC bridge/vtk_view_widget.cpp)
set_target_properties(pfslam_vtkview PROPERTIES AUTOMOC ON)
target_include_directories(pfslam_vtkview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_vtkview PUBLIC pfslam_scene Qt6::OpenGL Qt6::Widgets
  PRIVATE pfslam_warnings)

# pfslam_widgets: the workbench's Qt widgets — panels, plots, views, the main window,
# the SLAM worker and its controller (app → widgets → core).
add_library(pfslam_widgets STATIC
  panels/form_fields.cpp
  panels/dataset_panel.cpp
  panels/display_panel.cpp
  panels/parameters_panel.cpp
  panels/parameters_panel_rbpf.cpp
  panels/option_fields.cpp
  panels/playback_panel.cpp
  panels/runs_panel.cpp
  panels/sweeps_panel.cpp
  plots/plots_panel.cpp
  workbench/export_dialog.cpp
  workbench/figure_exporter.cpp
  workbench/fps_probe.cpp
  workbench/frame_mailbox.cpp
  workbench/main_window.cpp
  workbench/main_window_exports.cpp
  workbench/main_window_layout.cpp
  workbench/main_window_runs.cpp
  workbench/main_window_sweeps.cpp
  workbench/opened_dataset.cpp
  workbench/map_tools.cpp
  workbench/map_view.cpp
  workbench/recent_datasets.cpp
  workbench/run_cost_guard.cpp
  workbench/run_thumbnail.cpp
  workbench/session_controller.cpp
  workbench/shortcut_guard.cpp
  workbench/slam_worker.cpp
  workbench/snapshot_history.cpp
  workbench/workbench_actions.cpp)
set_target_properties(pfslam_widgets PROPERTIES AUTOMOC ON)
target_include_directories(pfslam_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_widgets
  PUBLIC pfslam_core pfslam_sweep pfslam_scene pfslam_vtkview Qt6::Widgets TBB::tbb
  PRIVATE pfslam_warnings)
