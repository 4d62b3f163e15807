#pragma once
// Base64 as VTK's XML formats use it.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fc {

std::string base64_encode(const void* data, std::size_t size);

// Decodes `text`, skipping whitespace. Padding ends a group, and decoding continues after it:
// VTK sometimes encodes the size header and the data as two separate base64 streams, and this
// returns their bytes concatenated. Returns false on a character outside the alphabet.
bool base64_decode(std::string_view text, std::vector<std::uint8_t>& out);

}  // namespace fc
