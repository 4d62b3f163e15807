#pragma once
// Whole-file reads, and writes that replace a file only once the new one is complete.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace fc {

// Throws InputError when the file cannot be opened or read.
std::string read_file(const std::filesystem::path& path);

// Writes through `fill` into a temporary file beside `path`, then renames it over `path`, so a
// failure (full disk, exception in fill) leaves any previous file untouched. Throws
// std::runtime_error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill);

// The temporary write_file_atomic writes beside its file: ".tmp-HOST-PID".
std::string temporary_suffix();
// Removes the temporaries in `dir` that writers on this machine left when they died (killed
// mid-write); returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace fc
