#include "export/report_writer.h"

#include "common/atomic_file.h"

namespace pfslam {

void writeJsonReport(const std::filesystem::path& file, const nlohmann::json& report) {
  writeFileAtomically(file, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
}

}  // namespace pfslam
