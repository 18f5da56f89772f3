// SPDX-License-Identifier: AGPL-3.0-or-later
// InputError: an unreadable input file, with the file and line it concerns. what() is one
// line, "FILE:LINE: message", as compilers print it, so users can jump to the spot; line 0
// means the whole file ("FILE: message").
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace bzg {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, std::size_t line, const std::string& message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           message),
        file_(file),
        line_(line) {}
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  std::size_t line_;
};

// Throws InputError unless path names a regular file: "is a directory", "not a regular file"
// or "cannot open: No such file".
inline void require_regular_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return;
  throw InputError(path, 0,
                   std::filesystem::is_directory(path, ec) ? "is a directory"
                   : std::filesystem::exists(path, ec)     ? "not a regular file"
                                                           : "cannot open: No such file");
}

}  // namespace bzg
