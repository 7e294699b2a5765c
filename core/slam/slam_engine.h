#pragma once
// SlamEngine: one estimator over the event stream (DESIGN.md, Data flow). Dead
// reckoning and the particle filter both implement it so that they run side by side
// on the same events.
#include <memory>
#include <string>

#include "data/dataset.h"
#include "data/event_stream.h"
#include "slam/snapshot.h"

namespace pfslam {

class SlamEngine {
 public:
  virtual ~SlamEngine() = default;
  // Short identifier: "dr", "pf", "rbpf".
  virtual std::string name() const = 0;
  // Starts over on `dataset` (kept alive by the engine for image/scan lookups).
  virtual void reset(DatasetPtr dataset) = 0;
  // Consumes one event; returns what happened.
  virtual StepStats step(const Event& event) = 0;
  // An immutable copy of the current state for views.
  virtual SnapshotPtr snapshot() const = 0;
};

}  // namespace pfslam
