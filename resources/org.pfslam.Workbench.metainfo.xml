<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.pfslam.Workbench</id>
  <name>PF-SLAM Workbench</name>
  <summary>Particle-filter SLAM workbench for 2D LiDAR</summary>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <description>
    <p>Load a recorded run, run dead reckoning and a particle filter side by side, tune
    parameters while the occupancy grid updates, score against ground truth and export
    figures, maps and trajectories.</p>
  </description>
  <launchable type="desktop-id">pfslam-workbench.desktop</launchable>
</component>
