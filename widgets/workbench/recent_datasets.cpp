#include "workbench/recent_datasets.h"

#include <QSettings>

namespace pfslam {

namespace {
constexpr const char* kKey = "datasets/recent";
}

QStringList RecentDatasets::load() {
  QStringList list = QSettings().value(kKey).toStringList();
  list.removeAll(QString());
  while (list.size() > kMaxEntries) list.removeLast();
  return list;
}

QStringList RecentDatasets::add(const QString& path) {
  QStringList list = load();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > kMaxEntries) list.removeLast();
  QSettings().setValue(kKey, list);
  return list;
}

void RecentDatasets::clear() {
  QSettings().remove(kKey);
}

}  // namespace pfslam
