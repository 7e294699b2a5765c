#include "support/test_data.h"

#include "common/data_locator.h"

namespace pfslam::test {

std::optional<std::filesystem::path> locateData(const std::string& relative, QString& message) {
  auto found = findDataFile(relative);
  if (!found) {
    message = QString("dataset file '%1' not found under '%2' (set PFSLAM_DATA)")
                  .arg(QString::fromStdString(relative),
                       QString::fromStdString(dataRoot().string()));
  }
  return found;
}

}  // namespace pfslam::test
