#pragma once
// StatsTapEngine: forwards every call to a real engine and appends the StepStats of
// each step to a list, so that the worker sees every step's statistics (for the N_eff,
// timing and error plots) while RunSession drives the engines.
#include <memory>
#include <vector>

#include "slam/slam_engine.h"

namespace pfslam {

class StatsTapEngine : public SlamEngine {
 public:
  StatsTapEngine(std::unique_ptr<SlamEngine> inner, std::shared_ptr<std::vector<StepStats>> sink)
      : inner_(std::move(inner)), sink_(std::move(sink)) {}

  std::string name() const override { return inner_->name(); }
  void reset(DatasetPtr dataset) override { inner_->reset(std::move(dataset)); }
  StepStats step(const Event& event) override {
    StepStats stats = inner_->step(event);
    sink_->push_back(stats);
    return stats;
  }
  SnapshotPtr snapshot() const override { return inner_->snapshot(); }

 private:
  std::unique_ptr<SlamEngine> inner_;
  std::shared_ptr<std::vector<StepStats>> sink_;
};

}  // namespace pfslam
