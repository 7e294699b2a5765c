#pragma once
// Test helper: runs the built `pfslam` CLI ($PFSLAM_BINARY_DIR/app/pfslam) as a child
// process and returns its exit code, stderr and stdout.
#include <QProcess>
#include <QString>
#include <QStringList>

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

}  // namespace pfslam::test
