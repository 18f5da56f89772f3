// SPDX-License-Identifier: AGPL-3.0-or-later
// A whole input file in memory, for the native .msh reader (msh_file.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace bzg {

// Newlines are counted per this many bytes of a file read in parallel (newlines_per_chunk).
constexpr std::size_t kLineChunk = std::size_t{1} << 16;

class PartTeam;

// The newlines among n bytes (vectorized: CMakeLists.txt compiles it for that).
std::uint32_t count_newlines(const char* data, std::size_t n);

class FileData {
 public:
  // Reads the regular file at path, in parts read at once (pread(2)) on the team's threads
  // when it is large and the team has several. Throws InputError when it is missing, a
  // directory, unreadable or empty (nothing but whitespace). A file cut by another process
  // while it is read is read as the shorter file it became.
  FileData(const std::string& path, PartTeam& team);
  ~FileData();
  FileData(const FileData&) = delete;
  FileData& operator=(const FileData&) = delete;

  std::string_view view() const { return {data_, size_}; }
  // The newlines in each kLineChunk bytes of the view, counted as they were read (while in
  // the cache): what finds a block's lines without a serial pass over it (msh_lines.h).
  // Empty unless the file was read on several threads, whole.
  const std::vector<std::uint32_t>& newlines_per_chunk() const { return newlines_; }

 private:
  static constexpr std::size_t kUnreadable = ~std::size_t{0};  // size_ after a read error
  void read_all(int fd, std::size_t file_size, PartTeam& team);

  char* data_ = nullptr;
  std::size_t capacity_ = 0;  // bytes mapped
  std::size_t size_ = 0;      // bytes read
  std::vector<std::uint32_t> newlines_;
};

}  // namespace bzg
