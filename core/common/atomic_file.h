#pragma once
// Atomic writes of exported files: write to a temporary file in the target folder,
// flush, then rename over the target, so a failed export never leaves a half file
// and never destroys the previous one.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace pfslam {

// Calls `write` with a stream on a temporary file beside `target`; renames it to
// `target` when `write` returns and the stream is good. Throws Error otherwise
// (the temporary file is removed, an existing `target` is untouched).
void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(std::ostream&)>& write);

// Same for binary content already in memory.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

// A temporary sibling path for tools that write files themselves (e.g. cv::imwrite);
// call commitTemporary() to rename it over target.
std::filesystem::path temporarySibling(const std::filesystem::path& target);
void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& target);

}  // namespace pfslam
