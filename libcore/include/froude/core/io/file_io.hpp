#pragma once
// Whole-file reading and atomic writing, with transparent gzip (OpenFOAM writes `points.gz` when
// writeCompression is on, and reads either).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace froude {

namespace fs = std::filesystem;

/// `path` if it exists, else `path.gz` if that exists, else nullopt.
std::optional<fs::path> find_file_or_gz(const fs::path& path);
/// The file's bytes, decompressed if it ends in .gz; `path` may omit a .gz the file has.
/// Throws InputError naming the file when it cannot be read.
std::string read_file(const fs::path& path);
/// Writes `content` to `path` (gzip-compressed if `gzip`, then with ".gz" appended) through a
/// temporary file in the same directory and a rename, so a reader never sees a half-written
/// file. Returns the path written.
fs::path write_file_atomic(const fs::path& path, std::string_view content, bool gzip = false);

/// Moves a finished temporary file into place (the last step of every atomic write; files
/// written by other libraries, such as HDF5, finish through it too).
void commit_atomic(const fs::path& tmp, const fs::path& target);

/// Test hook: called between writing the temporary file and renaming it (simulates a crash).
void set_atomic_write_hook(std::function<void(const fs::path& tmp)> hook);

}  // namespace froude
