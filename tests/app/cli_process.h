#pragma once
// Test helper: runs the built `pfslam` CLI ($PFSLAM_BINARY_DIR/app/pfslam) as a child
// process and returns its exit code, stderr and stdout.
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtTest>
#include <filesystem>

namespace pfslam::test {

inline QString cliPath() {
  return qEnvironmentVariable("PFSLAM_BINARY_DIR") + "/app/pfslam";
}

struct CliResult {
  int exitCode = -1;  // -1: crashed, killed or timed out
  QString errors;     // stderr
  QString output;     // stdout
};

inline CliResult runCli(const QStringList& args, int timeoutMs = 110000) {
  QProcess p;
  p.start(cliPath(), args);
  CliResult r;
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.errors = QString::fromUtf8(p.readAllStandardError());
  r.output = QString::fromUtf8(p.readAllStandardOutput());
  r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  return r;
}

inline QString str(const std::filesystem::path& p) {
  return QString::fromStdString(p.string());
}

}  // namespace pfslam::test

// Exit status 2 and every fragment (const char*) in stderr; with `quiet`, nothing on
// stdout either (bad input prints no result).
#define PFSLAM_EXPECT_EXIT2(result, quiet, ...)                                      \
  do {                                                                               \
    const pfslam::test::CliResult r_ = (result);                                     \
    QVERIFY2(r_.exitCode == 2,                                                       \
             qPrintable(QString("exit %1: %2").arg(r_.exitCode).arg(r_.errors)));    \
    if (quiet) QVERIFY2(r_.output.isEmpty(), qPrintable("stdout: " + r_.output));    \
    for (const char* frag_ : {__VA_ARGS__}) {                                        \
      QVERIFY2(r_.errors.contains(QString::fromUtf8(frag_)),                         \
               qPrintable(QString("stderr '%1' lacks '%2'").arg(r_.errors, frag_))); \
    }                                                                                \
  } while (false)
// Refused before running: exit 2 naming what was wrong.
#define PFSLAM_EXPECT_REFUSED(result, ...) PFSLAM_EXPECT_EXIT2(result, false, __VA_ARGS__)
// Bad input: exit 2 naming it, and no result printed.
#define PFSLAM_EXPECT_BAD_INPUT(result, ...) PFSLAM_EXPECT_EXIT2(result, true, __VA_ARGS__)
