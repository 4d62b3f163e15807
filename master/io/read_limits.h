#pragma once
// Sizes a file declares are checked before anything is allocated: products in checked 64-bit
// arithmetic, and every allocation a reader makes from a declared size held to a cap, so a
// small file cannot make the reader exhaust memory.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>

namespace fc {

// The product, or empty when it does not fit in 64 bits.
std::optional<std::uint64_t> checked_product(std::initializer_list<std::uint64_t> factors);

// What one reader may allocate: half of this machine's physical memory (FLOWCAVE_READ_LIMIT_MB
// sets it in MiB).
std::uint64_t reader_memory_limit();

// Throws InputError naming `file` when `bytes` (for `what`) exceed reader_memory_limit().
void check_allocation(const std::filesystem::path& file, std::uint64_t bytes, const std::string& what);

// "1.2 GB", "340 kB": for messages.
std::string byte_size_text(std::uint64_t bytes);

}  // namespace fc
