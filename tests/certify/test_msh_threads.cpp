// SPDX-License-Identifier: AGPL-3.0-or-later
// Reading a .msh on several threads (msh_lines.h, file_data.h, part_team.h): large MSH 4.1
// ASCII sections are parsed line by line in units, with the token reader as the fallback.
// What is read, and every error message, must not depend on the number of threads, whatever
// the layout of the file: the property mutates a large file (records split over lines,
// joined on one line, blank lines, \r, tabs, bad values, missing nodes, lost lines) and
// compares 1, 2 and 3 threads. The values pinned are the generator's own doubles, printed
// with 17 digits, so reading them back exactly is an independent check.
#include <doctest/doctest.h>
#include <rapidcheck.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "certify/checks/mesh_view.h"
#include "certify/io/file_data.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_file.h"
#include "certify/io/msh_lines.h"
#include "certify/io/part_team.h"
#include "tests/support/temp_file.h"

namespace {

constexpr int kGrid = 21;            // kGrid^3 nodes: two node blocks of more than 4096 each
constexpr int kSurfaceNodes = 4500;  // the first block: a surface entity, parametric (u, v)
constexpr int kTriangles = 4500;     // an element block of surface triangles (not kept)
constexpr int kTet4 = 4, kTriangle3 = 2;

int node_count() { return kGrid * kGrid * kGrid; }

// Node i (0-based) of a jittered grid: coordinates that need all 53 bits.
std::array<double, 3> node_xyz(int i) {
  const int x = i % kGrid, y = (i / kGrid) % kGrid, z = i / (kGrid * kGrid);
  return {x + 0.1 / (1 + y), y + 1.0 / 3.0 + 1e-3 * z, z - 1.0 / 7.0 + 1e-9 * x};
}

int node_index(int x, int y, int z) { return x + kGrid * (y + kGrid * z); }

// Six tetrahedra per grid cube (the Kuhn split), as 1-based node tags.
std::vector<std::array<int, 4>> grid_tetrahedra() {
  std::vector<std::array<int, 4>> out;
  const int paths[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int z = 0; z + 1 < kGrid; ++z)
    for (int y = 0; y + 1 < kGrid; ++y)
      for (int x = 0; x + 1 < kGrid; ++x)
        for (const auto& path : paths) {
          std::array<int, 3> p{x, y, z};
          std::array<int, 4> tet{};
          tet[0] = node_index(p[0], p[1], p[2]) + 1;
          for (int k = 0; k < 3; ++k) {
            ++p[static_cast<std::size_t>(path[k])];
            tet[static_cast<std::size_t>(k + 1)] = node_index(p[0], p[1], p[2]) + 1;
          }
          out.push_back(tet);
        }
  return out;
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// The large file, laid out as Gmsh writes it: one record per line.
std::string large_v41() {
  const int n = node_count();
  const auto tets = grid_tetrahedra();
  const int elements = kTriangles + static_cast<int>(tets.size());
  std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n";
  s += "2 " + std::to_string(n) + " 1 " + std::to_string(n) + "\n";
  const auto block = [&](int dim, int first, int last, bool parametric) {
    s += std::to_string(dim) + " 1 " + (parametric ? "1 " : "0 ") + std::to_string(last - first) + "\n";
    for (int i = first; i < last; ++i) s += std::to_string(i + 1) + "\n";
    for (int i = first; i < last; ++i) {
      const auto p = node_xyz(i);
      s += number(p[0]) + " " + number(p[1]) + " " + number(p[2]);
      if (parametric) s += " 0.25 " + number(i / 3.0);
      s += "\n";
    }
  };
  block(2, 0, kSurfaceNodes, true);
  block(3, kSurfaceNodes, n, false);
  s += "$EndNodes\n$Elements\n2 " + std::to_string(elements) + " 1 " + std::to_string(elements) + "\n";
  s += "2 1 " + std::to_string(kTriangle3) + " " + std::to_string(kTriangles) + "\n";
  for (int t = 0; t < kTriangles; ++t)
    s += std::to_string(t + 1) + " " + std::to_string(t + 1) + " " + std::to_string(t + 2) + " " +
         std::to_string(t + 3) + "\n";
  s += "3 1 " + std::to_string(kTet4) + " " + std::to_string(tets.size()) + "\n";
  for (std::size_t t = 0; t < tets.size(); ++t) {
    s += std::to_string(kTriangles + 1 + static_cast<int>(t));
    for (int v : tets[t]) s += " " + std::to_string(v);
    s += "\n";
  }
  return s + "$EndElements\n";
}

std::string write_temp(const std::string& bytes) {
  static const bzg::test::TempFile file{std::filesystem::temp_directory_path() /
                                        ("bzg_msh_threads_" + std::to_string(::getpid()) + ".msh")};
  std::ofstream(file.path, std::ios::binary | std::ios::trunc) << bytes;
  return file.path.string();
}

// What a read gives: the error message, or everything read, as comparable text.
std::string outcome(const std::string& path, unsigned threads, bzg::MshFile* kept = nullptr) {
  try {
    bzg::MshFile m = bzg::read_msh(path, threads);
    std::string out = "nodes " + std::to_string(m.coordinates.size()) + " triangles " +
                      std::to_string(m.surface_triangles) + "\n";
    for (const auto& p : m.coordinates)
      out.append(reinterpret_cast<const char*>(p.data()), sizeof p);
    for (const auto& b : m.tetrahedra) {
      out += "\nblock " + std::to_string(b.type.gmsh_type) + "\n";
      for (std::size_t t : b.tags) out += std::to_string(t) + " ";
      for (std::size_t v : b.nodes) out += std::to_string(v) + " ";
    }
    if (kept) *kept = std::move(m);
    return out;
  } catch (const bzg::InputError& e) {
    return std::string("error: ") + e.what();
  }
}

// The generator's values, read back exactly.
void check_the_large_mesh(const bzg::MshFile& m) {
  REQUIRE(m.coordinates.size() == static_cast<std::size_t>(node_count()));
  for (int i = 0; i < node_count(); ++i) CHECK(m.coordinates[static_cast<std::size_t>(i)] == node_xyz(i));
  CHECK(m.surface_triangles == static_cast<std::size_t>(kTriangles));
  const auto tets = grid_tetrahedra();
  REQUIRE(m.tetrahedra.size() == 1);
  const bzg::MshTetrahedra& b = m.tetrahedra[0];
  REQUIRE(b.tags.size() == tets.size());
  REQUIRE(b.nodes.size() == 4 * tets.size());
  bool same = true;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    same = same && b.tags[t] == kTriangles + 1 + t;
    for (std::size_t k = 0; k < 4; ++k)
      same = same && b.nodes[4 * t + k] == static_cast<std::size_t>(tets[t][k] - 1);
  }
  CHECK(same);
}

// The file read on 1, 2 and 3 threads: the large mesh's values on one thread, the same
// outcome on all three.
struct ReadAlike {
  std::string outcome;
  std::array<bzg::MshFile, 3> meshes;  // on 1, 2 and 3 threads
};

ReadAlike read_alike(const std::string& path) {
  ReadAlike r;
  r.outcome = outcome(path, 1, &r.meshes[0]);
  check_the_large_mesh(r.meshes[0]);
  CHECK(outcome(path, 2, &r.meshes[1]) == r.outcome);
  CHECK(outcome(path, 3, &r.meshes[2]) == r.outcome);
  return r;
}

// `bytes` with its first `from` replaced by `to` (which must be there).
void replace_once(std::string& bytes, const std::string& from, const std::string& to) {
  const std::size_t at = bytes.find(from);
  REQUIRE(at != std::string::npos);
  bytes.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a large 4.1 ASCII .msh reads the same on 1, 2 and 3 threads, block by block in parallel") {
  const std::string bytes = large_v41();
  REQUIRE(bytes.size() > (std::size_t{1} << 20));  // large enough to be read in parts
  const std::string path = write_temp(bytes);
  const ReadAlike read = read_alike(path);
  // The parallel path ran on every large block (two of nodes, two of elements).
  CHECK(read.meshes[0].blocks_read_by_lines == 0);
  CHECK(read.meshes[1].blocks_read_by_lines == 4);
  CHECK(read.meshes[2].blocks_read_by_lines == 4);
  // CRLF line ends (as written on Windows): still line by line, the same values.
  std::string crlf;
  for (char ch : bytes) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  const std::string crlf_path = write_temp(crlf);
  bzg::MshFile from_crlf;
  CHECK(outcome(crlf_path, 2, &from_crlf) == read.outcome);
  CHECK(from_crlf.blocks_read_by_lines == 4);
  std::filesystem::remove(path);
  std::filesystem::remove(crlf_path);
}

TEST_CASE("small and empty blocks, the last ones too, read the same on 1, 2 and 3 threads") {
  // The large file with an empty node block at the end, and element blocks of one point
  // element first and of none at the end: the cursor must stop after the last block's header
  // when that block is empty, as the token reader's does. An empty block of order-2
  // tetrahedra adds no tetrahedra (check_the_large_mesh: one block, of order 1).
  std::string bytes = large_v41();
  const std::string n = std::to_string(node_count());
  const std::string e = std::to_string(kTriangles + static_cast<int>(grid_tetrahedra().size()));
  const std::string e1 = std::to_string(std::stoi(e) + 1);
  replace_once(bytes, "$Nodes\n2 " + n + " 1 " + n + "\n", "$Nodes\n3 " + n + " 1 " + n + "\n");
  replace_once(bytes, "$EndNodes\n", "0 7 0 0\n$EndNodes\n");
  replace_once(bytes, "$Elements\n2 " + e + " 1 " + e + "\n",
               "$Elements\n5 " + e1 + " 1 " + e1 + "\n0 7 15 1\n" + e1 + " 1\n");
  replace_once(bytes, "$EndElements\n", "3 1 11 0\n0 7 15 0\n$EndElements\n");
  const std::string path = write_temp(bytes);
  const ReadAlike read = read_alike(path);
  CHECK(read.meshes[1].blocks_read_by_lines == 8);  // three node blocks, five element blocks
  CHECK(read.meshes[2].blocks_read_by_lines == 8);
  std::filesystem::remove(path);
}

TEST_CASE("a section of many small blocks is left to the token reader, and reads the same") {
  // 3,000 empty node blocks after the large ones: the plan would keep more per block than the
  // blocks bring (msh_line_blocks.cpp), so $Nodes is read by the token reader on any number
  // of threads, and $Elements, two large blocks, still line by line.
  std::string bytes = large_v41();
  const std::string n = std::to_string(node_count());
  constexpr int kEmpty = 3000;
  replace_once(bytes, "$Nodes\n2 " + n + " 1 " + n + "\n",
               "$Nodes\n" + std::to_string(2 + kEmpty) + " " + n + " 1 " + n + "\n");
  std::string empty;
  for (int b = 0; b < kEmpty; ++b) empty += "0 9 0 0\n";
  replace_once(bytes, "$EndNodes\n", empty + "$EndNodes\n");
  const std::string path = write_temp(bytes);
  const ReadAlike read = read_alike(path);
  CHECK(read.meshes[1].blocks_read_by_lines == 2);  // the element blocks only
  CHECK(read.meshes[2].blocks_read_by_lines == 2);
  std::filesystem::remove(path);
}

TEST_CASE("element blocks Gmsh refuses are refused alike on 1, 2 and 3 threads") {
  // The tetrahedra's block in a volume no node block names (there is no $Entities), then in a
  // surface: the line-by-line reader leaves such a block to the token reader, which names it.
  const std::string tets = std::to_string(grid_tetrahedra().size());
  for (const std::string& header : {"3 2 4 " + tets + "\n", "2 1 4 " + tets + "\n"}) {
    CAPTURE(header);
    std::string bytes = large_v41();
    replace_once(bytes, "3 1 4 " + tets + "\n", header);
    const std::string path = write_temp(bytes);
    const std::string one = outcome(path, 1);
    CHECK(one.find("Gmsh 4.8 refuses the file") != std::string::npos);
    CHECK(outcome(path, 2) == one);
    CHECK(outcome(path, 3) == one);
    std::filesystem::remove(path);
  }
}

TEST_CASE("after_lines and cut_into_units find lines across chunks as a naive scan does") {
  // Lines of lengths 0..199 over several 64 KiB chunks, one line three chunks long, and a
  // last line without its newline.
  std::string data;
  for (int i = 0; data.size() < 5 * bzg::kLineChunk; ++i) {
    data += std::string(static_cast<std::size_t>((i * 37) % 200), 'x') + "\n";
    if (i == 900) data += std::string(3 * bzg::kLineChunk + 5000, 'y') + "\n";
  }
  data += "tail";
  std::vector<std::uint32_t> counts((data.size() + bzg::kLineChunk - 1) / bzg::kLineChunk, 0);
  for (std::size_t i = 0; i < data.size(); ++i) counts[i / bzg::kLineChunk] += data[i] == '\n';
  std::vector<std::size_t> starts{0};  // every line's start, the naive way
  for (std::size_t i = 0; i < data.size(); ++i)
    if (data[i] == '\n') starts.push_back(i + 1);
  const std::size_t lines = starts.size();  // the last, "tail", has no newline
  starts.push_back(data.size());            // just past it
  bzg::PartTeam team(2);
  const bzg::LineIndex index{data, &counts, &team};
  for (std::size_t first : {std::size_t{0}, std::size_t{1}, std::size_t{777}, lines - 5}) {
    for (std::size_t n :
         {std::size_t{0}, std::size_t{1}, std::size_t{4}, (lines - first) / 2, lines - first}) {
      const auto after = bzg::after_lines(index, starts[first], n);
      REQUIRE(after);
      CHECK(*after == starts[first + n]);
    }
    CHECK_FALSE(bzg::after_lines(index, starts[first], lines - first + 1));  // one line too many
  }
  // Units: contiguous, each from a line start, numbered as the naive scan numbers the lines,
  // and cut at the first line start from each chunk boundary inside the range.
  const std::vector<std::pair<std::size_t, std::size_t>> line_ranges{
      {0, 3}, {3, 3}, {3, 1000}, {1000, lines}};
  std::vector<bzg::LineRange> ranges;
  for (const auto& [a, b] : line_ranges) ranges.push_back({starts[a], starts[b]});
  const auto units = bzg::cut_into_units(index, ranges);
  std::size_t u = 0;
  int long_line_cuts = 0;
  for (std::size_t r = 0; r < ranges.size(); ++r) {
    const auto [a, b] = line_ranges[r];
    if (a == b) continue;  // an empty range has no unit
    std::size_t at = ranges[r].begin;
    std::vector<std::size_t> expected_cuts;  // line starts where units begin, the naive way
    for (std::size_t c = ranges[r].begin / bzg::kLineChunk + 1; c * bzg::kLineChunk < ranges[r].end;
         ++c) {
      const std::size_t line = static_cast<std::size_t>(
          std::lower_bound(starts.begin(), starts.end(), c * bzg::kLineChunk) - starts.begin());
      if (line < b && (expected_cuts.empty() || starts[line] > expected_cuts.back()))
        expected_cuts.push_back(starts[line]);
      else if (line < b)
        ++long_line_cuts;  // the boundary fell inside the long line: no new unit
    }
    std::size_t cut = 0;
    for (; u < units.size() && units[u].range == r; ++u, ++cut) {
      CHECK(units[u].begin == at);
      const std::size_t line = static_cast<std::size_t>(
          std::lower_bound(starts.begin(), starts.end(), units[u].begin) - starts.begin());
      CHECK(starts[line] == units[u].begin);
      CHECK(units[u].first_line == line - a);
      if (cut > 0) CHECK(units[u].begin == expected_cuts[cut - 1]);
      at = units[u].end;
    }
    CHECK(cut == expected_cuts.size() + 1);
    CHECK(at == ranges[r].end);
  }
  CHECK(u == units.size());
  CHECK(long_line_cuts >= 2);  // chunk boundaries inside the long line
}

TEST_CASE("a PartTeam runs every part once, on several threads, and carries a part's exception") {
  for (unsigned threads : {1u, 2u, 3u}) {
    bzg::PartTeam team(threads);
    CHECK(team.size() == threads);
    for (std::size_t parts : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{2000}}) {
      std::vector<std::atomic<int>> runs(parts);
      team.run(parts, [&](std::size_t k) { runs[k].fetch_add(1); });
      bool once = true;
      for (const auto& r : runs) once = once && r.load() == 1;
      CHECK(once);
    }
    std::atomic<int> ran{0};
    CHECK_THROWS_WITH_AS(team.run(100,
                                  [&](std::size_t k) {
                                    ran.fetch_add(1);
                                    if (k == 37) throw std::runtime_error("part 37");
                                  }),
                         "part 37", std::runtime_error);
    CHECK(ran.load() == 100);  // the other parts still ran: the caller's data is complete
  }
  // Parts that take a while are shared: another thread than the caller's takes some.
  bzg::PartTeam team(2);
  const auto caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0};
  team.run(50, [&](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
  });
  CHECK(elsewhere.load() > 0);
  // Stopped, the team's threads end; a later step runs on the caller alone, every part once.
  team.stop();
  std::vector<int> after(50, 0);
  std::atomic<int> not_caller{0};
  team.run(after.size(), [&](std::size_t k) {
    ++after[k];
    if (std::this_thread::get_id() != caller) not_caller.fetch_add(1);
  });
  CHECK(std::count(after.begin(), after.end(), 1) == 50);
  CHECK(not_caller.load() == 0);
}

TEST_CASE("every layout and every error reads the same on 1, 2 and 3 threads") {
  const std::string base = large_v41();
  // Mutations at a random byte of the node and element data (from the $Nodes header to the
  // last element line, so that a space and a newline follow).
  const std::size_t data_start = base.find("$Nodes\n") + 7;
  const std::size_t data_end = base.rfind('\n', base.rfind("$EndElements") - 2);
  CHECK(rc::check("outcome(1 thread) == outcome(2) == outcome(3) on a mutated large file", [&] {
    std::string s = base;
    // Full size: positions and kinds uniform from the first case on.
    const auto at = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange<std::size_t>(data_start, data_end));
    const int kind = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 10));
    static const char* const kNames[] = {"record split over two lines", "two records on a line",
                                         "blank line",  "\\r before a newline", "tab for a space",
                                         "bad digit",   "missing node",        "lost line",
                                         "inf",         "out of range"};
    const std::size_t space = s.find(' ', at), newline = s.find('\n', at);
    switch (kind) {
      case 0: s[space] = '\n'; break;
      case 1: s[newline] = ' '; break;
      case 2: s.insert(newline, "\n"); break;
      case 3: s.insert(newline, "\r"); break;
      case 4: s[space] = '\t'; break;
      case 5: s[space + 1] = 'x'; break;
      case 6: s.insert(space + 1, "9"); break;  // a tag or index that is not in the file
      case 7: s.erase(newline, s.find('\n', newline + 1) - newline); break;
      default:  // the next value replaced
        s.replace(space + 1, s.find_first_of(" \n", space + 1) - space - 1, kind == 8 ? "inf" : "1e999");
    }
    const std::string path = write_temp(s);
    const std::string a = outcome(path, 1), b = outcome(path, 2), c = outcome(path, 3);
    std::filesystem::remove(path);
    RC_TAG(kNames[kind], a.rfind("error: ", 0) == 0 ? "refused" : "read");
    RC_ASSERT(a == b);
    RC_ASSERT(a == c);
  }));
}

TEST_CASE("MshView's node ids on 1, 2 and 3 threads: equal points, equal ids, in order of first use") {
  CHECK(rc::check("ids(e) are the first-appearance numbers of e's points on any thread count", [] {
    // Nodes drawn from fewer points (so most repeat), zeros signed at random (-0.0 and 0.0
    // are the same point), in meshes large enough for every thread to claim several chunks,
    // with points first used late (so that threads race to insert them).
    const auto seed = *rc::gen::arbitrary<std::uint32_t>();
    const int points = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(1, 8000));
    const int nodes = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(4, 40000));
    std::mt19937 random(seed);
    // Point p: (p / 7, 0 or 1/3, 0), distinct for distinct p.
    const auto value = [&](int p, int c) {
      const double x = c == 0 ? p / 7.0 : c == 1 && p % 2 == 0 ? 1 / 3.0 : 0.0;
      return x == 0 && (random() & 1) ? -0.0 : x;
    };
    bzg::MshFile m;
    std::vector<int> point_of(static_cast<std::size_t>(nodes));
    for (int& p : point_of) {
      p = static_cast<int>(random() % static_cast<unsigned>(points));
      m.coordinates.push_back({value(p, 0), value(p, 1), value(p, 2)});
    }
    bzg::MshTetrahedra block;
    block.type = bzg::MshElementType{kTet4, "Tetrahedron 4", 1, 4, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}};
    for (int e = 0; 4 * e + 3 < nodes; ++e) {
      block.tags.push_back(static_cast<std::size_t>(e + 1));
      for (int k = 0; k < 4; ++k) block.nodes.push_back(static_cast<std::size_t>(4 * e + k));
    }
    m.tetrahedra.push_back(block);
    // The expected ids: each point numbered by its first node.
    std::map<int, std::uint32_t> id_of_point;
    std::vector<std::uint32_t> expected;
    for (int p : point_of)
      expected.push_back(id_of_point.emplace(p, static_cast<std::uint32_t>(id_of_point.size())).first->second);
    for (unsigned threads : {1u, 2u, 3u}) {
      const bzg::certify::MshView view(m, threads);
      for (std::size_t e = 0; e < view.size(); ++e) {
        std::array<std::uint32_t, 4> got{}, want{};
        for (std::size_t k = 0; k < 4; ++k) {
          got[k] = view.ids(e)[k];
          want[k] = expected[4 * e + k];
        }
        std::sort(got.begin(), got.end());
        std::sort(want.begin(), want.end());
        RC_ASSERT(got == want);
      }
    }
    RC_TAG(points < 100 ? "under 100 points" : "100 points or more", nodes >= 4096 ? "large" : "small");
  }));
}
