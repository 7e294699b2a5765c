#pragma once
// Helpers shared by the io test suites: writing small files, asserting on DataError.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "common/error.h"

namespace pfslam::test {

inline void writeText(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs fn, expects a DataError, returns its message ("" when none was thrown).
inline std::string dataErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const DataError& e) {
    return e.what();
  }
  return {};
}

}  // namespace pfslam::test

// Asserts that `expr` throws a DataError whose message contains every given fragment.
#define PFSLAM_EXPECT_DATA_ERROR(expr, ...)                                            \
  do {                                                                                 \
    const std::string pfslamMsg_ = ::pfslam::test::dataErrorOf([&] { (void)(expr); }); \
    QVERIFY2(!pfslamMsg_.empty(), "expected a DataError from " #expr);                 \
    for (const char* pfslamFrag_ : {__VA_ARGS__}) {                                    \
      QVERIFY2(pfslamMsg_.find(pfslamFrag_) != std::string::npos,                      \
               qPrintable(QString("message '%1' lacks '%2'")                           \
                              .arg(QString::fromStdString(pfslamMsg_), pfslamFrag_))); \
    }                                                                                  \
  } while (false)
