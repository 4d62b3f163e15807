#pragma once
// The error every reader throws for bad input: names the file, and the line (text formats) or
// what is wrong, e.g. "field.vtk:12: expected a number, got 'abc'".
#include <filesystem>
#include <stdexcept>
#include <string>

namespace fc {

struct InputError : std::runtime_error {
  InputError(const std::filesystem::path& file, const std::string& message)
      : std::runtime_error(file.string() + ": " + message) {}
  InputError(const std::filesystem::path& file, std::size_t line, const std::string& message)
      : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + message) {}
};

}  // namespace fc
