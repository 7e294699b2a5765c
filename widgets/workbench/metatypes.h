#pragma once
// Types that cross the GUI/worker thread boundary in queued signals (DESIGN.md,
// Threading); registered once by SessionController (registerWorkbenchMetaTypes()).
#include <QMetaType>

#include "data/dataset.h"
#include "workbench/finished_run.h"
#include "workbench/opened_dataset.h"
#include "workbench/run_frame.h"
#include "workbench/run_settings.h"

Q_DECLARE_METATYPE(pfslam::SnapshotPtr)
Q_DECLARE_METATYPE(pfslam::RunFramePtr)
Q_DECLARE_METATYPE(pfslam::StepBatchPtr)
Q_DECLARE_METATYPE(pfslam::DatasetPtr)
Q_DECLARE_METATYPE(pfslam::RunSettings)
Q_DECLARE_METATYPE(pfslam::OpenedDataset)
Q_DECLARE_METATYPE(pfslam::FinishedRunPtr)

namespace pfslam {
inline void registerWorkbenchMetaTypes() {
  qRegisterMetaType<pfslam::SnapshotPtr>();
  qRegisterMetaType<pfslam::RunFramePtr>();
  qRegisterMetaType<pfslam::StepBatchPtr>();
  qRegisterMetaType<pfslam::DatasetPtr>();
  qRegisterMetaType<pfslam::RunSettings>();
  qRegisterMetaType<pfslam::OpenedDataset>();
  qRegisterMetaType<pfslam::FinishedRunPtr>();
}
}  // namespace pfslam
