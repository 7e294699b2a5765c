#pragma once
// The list of recently opened datasets, newest first, kept in QSettings under
// "datasets/recent" (at most kMaxEntries paths; "demo" stands for the built-in world).
#include <QStringList>

namespace pfslam {

class RecentDatasets {
 public:
  static constexpr int kMaxEntries = 8;

  static QStringList load();
  // Moves `path` to the front (adding it when new) and saves; returns the new list.
  static QStringList add(const QString& path);
  static void clear();
};

}  // namespace pfslam
