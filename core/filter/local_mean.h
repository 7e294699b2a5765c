#pragma once
// The pose a particle cloud stands for, as the "pf" engine reports it (it maps at the
// best particle: a mean between two modes blurs the map, and the blur feeds back into
// the next matches — mapped at the mean, ACES seed 5 diverged, 1.55 m).
//
// The reports' filter (ECE276A reports 000–004) takes the particle with the largest
// weight. Along a direction the scans do not constrain (a corridor's axis, with
// correlation.degeneracyRatio the particles keep their predicted positions there) the
// weights do not tell the particles apart, so which one is largest changes from scan to
// scan among a cloud spread by the motion noise: the estimate jumps back and forth along
// the axis by that spread (0.1–0.15 m on long-corridor-2, where odometry's own error over
// one update is ~0.015 m). The local mean is the weighted mean of the particles within a
// radius of the best one — one mean-shift step from the mode (Comaniciu and Meer, IEEE
// T-PAMI 2002), so a second mode farther away does not pull it — and follows the centre
// of the spread instead. Reported, not mapped at, it leaves the filter and its map as
// they are with radius 0 and smooths only the trajectory.
#include <cstddef>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

// Weighted mean of the poses within `radius` metres (position distance) of
// poses[best], with heading averaged as wrapped differences from the best one's.
// weights: normalised or not, one per pose, ≥ 0. radius ≤ 0 returns poses[best].
Pose2 localMean(const std::vector<Pose2>& poses, const std::vector<double>& weights,
                std::size_t best, double radius);

}  // namespace pfslam
