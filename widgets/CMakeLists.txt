# pfslam_scene (VTK, no Qt) and pfslam_widgets (Qt6 Widgets) land here.
