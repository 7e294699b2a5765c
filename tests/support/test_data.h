#pragma once
// Test-data locator for Qt Test suites: PFSLAM_DATA / ../shared/data. A missing file
// skips the test, or fails it when PFSLAM_REQUIRE_DATA=1 (CI).
#include <QString>
#include <QtTest>

#include <filesystem>
#include <optional>
#include <string>

#include "common/data_locator.h"

namespace pfslam::test {

// Looks a data file up; on absence returns nullopt and sets `message`.
std::optional<std::filesystem::path> locateData(const std::string& relative, QString& message);

}  // namespace pfslam::test

// Declares `var` (std::filesystem::path) for `relative` under the data root, or skips
// (QSKIP) / fails (QFAIL, when PFSLAM_REQUIRE_DATA=1) the current test function.
#define PFSLAM_DATA_FILE(var, relative)                                              \
  std::filesystem::path var;                                                         \
  do {                                                                               \
    QString pfslamMsg_;                                                              \
    auto pfslamFound_ = ::pfslam::test::locateData(relative, pfslamMsg_);            \
    if (!pfslamFound_) {                                                             \
      if (::pfslam::dataRequired()) QFAIL(qPrintable(pfslamMsg_));                   \
      QSKIP(qPrintable(pfslamMsg_));                                                 \
    }                                                                                \
    var = *pfslamFound_;                                                             \
  } while (false)
