#pragma once
// Reads a whole file into memory, stream-decompressing gzip (zlib) or bzip2 (libbz2)
// content detected by its magic bytes (not by the extension).
#include <filesystem>
#include <string>

namespace pfslam {

enum class Compression { None, Gzip, Bzip2 };

// Compression detected from the first bytes of `path` (None when unreadable).
Compression detectCompression(const std::filesystem::path& path);

// The decompressed content. Throws DataError naming the file when it is missing,
// unreadable, or a corrupt/truncated compressed stream.
std::string readDecompressed(const std::filesystem::path& path);

// The first `maxBytes` decompressed bytes (for content sniffing); empty when unreadable.
// Never throws.
std::string peekDecompressed(const std::filesystem::path& path, std::size_t maxBytes);

}  // namespace pfslam
