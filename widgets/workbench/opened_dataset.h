#pragma once
// OpenedDataset: what the worker hands to the GUI when a dataset is open and its run is
// prepared — the dataset, its summary, the settings the run was built with (the
// dataset family's preset, full time range) and the relations file found beside a
// CARMEN log (scored in the report and the Error plot).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <QString>

#include "data/dataset.h"
#include "eval/relations.h"
#include "workbench/run_settings.h"

namespace pfslam {

using RelationsPtr = std::shared_ptr<const std::vector<Relation>>;

struct OpenedDataset {
  DatasetPtr dataset;
  QString path;     // as requested ("demo" for the built-in world)
  QString summary;  // `pfslam info` text
  RunSettings settings;
  QString preset;          // file name of the preset applied ("demo.json"); empty = defaults
  RelationsPtr relations;  // null when there is no relations file
  QString relationsFile;
  QString warning;  // a non-fatal problem (preset or relations file unreadable)
  // Why the laser cannot drive the particle filters (io's checkLaserUsable: too few
  // valid beams or too narrow a field of view); empty when it can (or there is none).
  QString laserProblem;
};

// <folder>/<stem>.relations beside a dataset file such as intel.clf.bz2 (the rule of
// `pfslam run`), or an empty path when there is none.
std::filesystem::path relationsFileFor(const std::string& sourcePath);

}  // namespace pfslam
