#pragma once
// Writes a dataset with odometry poses and laser scans as a CARMEN text log
// (data/README.md, carmen/) that CarmenLoader reads back to the same records:
//   PARAM robot_frontlaser_offset <x>   (FLASER logs: the laser's offset along body x)
//   PARAM robot_front_laser_max <m>     (the laser's maximum range)
//   ODOM x y theta tv rv accel ipc_timestamp hostname logger_timestamp
//   FLASER n r_1 … r_n x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_ts
//   ROBOTLASER1 type start fov res max_range accuracy remission_mode n r… 0 laser_x laser_y
//     laser_theta robot_x robot_y robot_theta tv rv fwd_safety side_safety turn_axis
//     ipc_timestamp hostname logger_timestamp
// ODOM and laser lines are written in time order. FLASER has no field of view: its
// scans must follow the loader's convention (180° from −90°) and a laser mounted on the
// body x axis; anything else (other field of view, a lateral offset or a yaw) needs
// ROBOTLASER1. Numbers are written in the shortest form that parses back to the same
// double (float for ranges), so the round trip is exact. Written atomically.
#include <filesystem>

#include "data/dataset.h"

namespace pfslam::sim {

struct CarmenWriteOptions {
  bool robotLaser = false;  // ROBOTLASER1 lines (else FLASER)
  std::string hostname = "pfslam-sim";
};

// Throws ConfigError when the scans cannot be written as asked (FLASER geometry), or
// when a scan carries no odometry pose; Error when the file cannot be written.
void writeCarmenLog(const Dataset& d, const std::filesystem::path& file,
                    const CarmenWriteOptions& options);

}  // namespace pfslam::sim
