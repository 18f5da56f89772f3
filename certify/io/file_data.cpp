// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading a 20 MB .msh on this kind of (virtual) machine was dominated by touching fresh
// memory (issue 14, fresh_memory.h): the buffer comes from map_fresh (huge pages, populated
// in one call), then read(2) calls fill it, in parallel parts when asked. Not a mapping of the
// file itself: a file cut by another process while mapped would end this one with SIGBUS.
#include "certify/io/file_data.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cerrno>
#include <exception>
#include <new>
#include <vector>

#include "certify/io/fresh_memory.h"
#include "certify/io/input_error.h"
#include "certify/io/part_team.h"

namespace bzg {

namespace {
constexpr std::size_t kMinParallelBytes = std::size_t{1} << 20;  // below 1 MiB, one read

// Read in parts on threads: large enough, and threads to read with.
bool in_parts(std::size_t file_size, unsigned threads) {
  return file_size >= kMinParallelBytes && threads > 1;
}

// Reads [begin, end) of the file into data + begin: the bytes read (fewer when the file
// ended first, -1 on a read error).
long long read_range(int fd, char* data, std::size_t begin, std::size_t end) {
  std::size_t at = begin;
  while (at < end) {
    const ssize_t got = ::pread(fd, data + at, end - at, static_cast<off_t>(at));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return -1;
    if (got == 0) break;
    at += static_cast<std::size_t>(got);
  }
  return static_cast<long long>(at - begin);
}
}  // namespace

std::uint32_t count_newlines(const char* data, std::size_t n) {
  // A loop the compiler vectorizes (GCC with -fvect-cost-model=dynamic, CMakeLists.txt).
  std::uint32_t newlines = 0;
  for (std::size_t i = 0; i < n; ++i) newlines += data[i] == '\n' ? 1 : 0;
  return newlines;
}

FileData::FileData(const std::string& path, PartTeam& team) {
  require_regular_file(path);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0) {
    if (fd >= 0) ::close(fd);
    throw InputError(path, 0, "cannot open: Permission denied or unreadable");
  }
  const auto file_size = static_cast<std::size_t>(st.st_size);
  if (in_parts(file_size, team.size())) team.start();  // starting while the buffer is mapped
  capacity_ = file_size + 1;
  try {
    data_ = static_cast<char*>(map_fresh(capacity_));
  } catch (...) {
    ::close(fd);
    throw;
  }
  try {
    read_all(fd, file_size, team);
  } catch (...) {  // std::bad_alloc included: neither the mapping nor the file is left open
    ::close(fd);
    unmap_fresh(data_, capacity_);
    throw;
  }
  ::close(fd);
  const bool unreadable = size_ == kUnreadable;
  if (unreadable || view().find_first_not_of(" \t\r\n") == std::string_view::npos) {
    unmap_fresh(data_, capacity_);
    throw InputError(path, 0, unreadable ? "cannot read the file" : "empty file");
  }
}

void FileData::read_all(int fd, std::size_t file_size, PartTeam& team) {
  // Parts of one chunk each, claimed by the team's threads in turn, its newlines counted as
  // soon as it is read (while in the cache); newlines counted only for parallel parsing.
  const bool parallel = in_parts(file_size, team.size());
  const std::size_t chunks = (file_size + kLineChunk - 1) / kLineChunk;
  const std::size_t parts = parallel ? chunks : 1;
  if (parallel) newlines_.assign(chunks, 0);
  const auto bound = [&](std::size_t k) { return std::min(file_size, k * chunks / parts * kLineChunk); };
  std::vector<long long> got(parts, 0);
  const auto part = [&](std::size_t k) {
    got[k] = read_range(fd, data_, bound(k), bound(k + 1));
    if (parallel && got[k] > 0)
      newlines_[k] = count_newlines(data_ + bound(k), static_cast<std::size_t>(got[k]));
  };
  team.run(parts, part);
  // The bytes read without a gap: up to the first part that came back short.
  for (std::size_t k = 0; k < parts; ++k) {
    if (got[k] < 0) {
      size_ = kUnreadable;
      return;
    }
    size_ = bound(k) + static_cast<std::size_t>(got[k]);
    if (size_ < bound(k + 1)) break;
  }
  if (size_ < file_size) newlines_.clear();  // cut while read: no counts for the parts lost
}

FileData::~FileData() { unmap_fresh(data_, capacity_); }

}  // namespace bzg
