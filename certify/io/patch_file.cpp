// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/patch_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "certify/io/exact_number.h"
#include "certify/io/input_error.h"
#include "certify/io/token_stream.h"

namespace bzg {

namespace {

std::string record_name(int kind, std::size_t line) {
  return "the kind-" + std::to_string(kind) + " patch at line " + std::to_string(line);
}

std::vector<RawPoint> take_points(TokenStream& ts, std::size_t count, const std::string& owner) {
  static const char* const kAxis[] = {"x", "y", "z"};
  std::vector<RawPoint> points;
  for (std::size_t p = 0; p < count; ++p) {
    RawPoint q;
    for (int a = 0; a < 3; ++a)
      q[static_cast<std::size_t>(a)] = ts.take_number(std::string(kAxis[a]) + " of point " +
                                                      std::to_string(p + 1) + " of " +
                                                      std::to_string(count) + " of " + owner);
    points.push_back(std::move(q));
  }
  return points;
}

int take_degree(TokenStream& ts, const std::string& what, int min_value) {
  const std::size_t line = ts.line();
  const auto d = static_cast<int>(ts.take_count(what, kMaxPatchDegree));
  if (d < min_value) ts.fail(line, what + " must be at least " + std::to_string(min_value));
  return d;
}

void check_total_degree(TokenStream& ts, std::size_t line, int total, const std::string& owner) {
  if (total > kMaxPatchDegree)
    ts.fail(line, owner + " has triangle degree " + std::to_string(total) +
                      ", above the supported maximum " + std::to_string(kMaxPatchDegree));
}

RawPatch take_polyhedron(TokenStream& ts, std::size_t line) {
  const std::string owner = record_name(1, line);
  RawPatch r{PatchKind::Polyhedron, 1, 1, {}, {}, {}, line};
  const auto nv = static_cast<std::size_t>(ts.take_count("vertex count of " + owner, kMaxPolyhedronCount));
  const auto nf = static_cast<std::size_t>(ts.take_count("face count of " + owner, kMaxPolyhedronCount));
  r.points = take_points(ts, nv, owner);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::string face = "face " + std::to_string(f + 1) + " of " + std::to_string(nf) + " of " + owner;
    const std::size_t face_line = ts.line();
    const auto corners = static_cast<std::size_t>(ts.take_count("corner count of " + face, 4));
    if (corners != 3 && corners != 4)
      ts.fail(face_line, "corner count of " + face + " must be 3 or 4, found " + std::to_string(corners));
    std::vector<std::size_t> ids;
    for (std::size_t c = 0; c < corners; ++c) {
      const std::size_t id_line = ts.line();
      const auto id = static_cast<std::size_t>(ts.take_count("vertex index of " + face, kMaxPolyhedronCount));
      if (id >= nv)
        ts.fail(id_line, "vertex index " + std::to_string(id) + " of " + face + " is out of range (" +
                             std::to_string(nv) + " vertices, indexed from 0)");
      ids.push_back(id);
    }
    r.faces.push_back(std::move(ids));
  }
  return r;
}

RawPatch take_triangle(TokenStream& ts, std::size_t line) {
  const std::string owner = record_name(3, line);
  const int n = take_degree(ts, "degree of " + owner, 1);
  RawPatch r{PatchKind::Triangle, n, n, {}, {}, {}, line};
  r.points = take_points(ts, static_cast<std::size_t>((n + 1) * (n + 2) / 2), owner);
  return r;
}

RawPatch take_tensor(TokenStream& ts, std::size_t line, PatchKind kind) {
  const std::string owner = record_name(static_cast<int>(kind), line);
  const int m = take_degree(ts, (kind == PatchKind::Tensor ? "u-degree of " : "degree of ") + owner, 1);
  const int n = kind == PatchKind::Tensor ? take_degree(ts, "v-degree of " + owner, 1) : m;
  check_total_degree(ts, line, m + n, owner);
  RawPatch r{kind, m, n, {}, {}, {}, line};
  r.points = take_points(ts, static_cast<std::size_t>((m + 1) * (n + 1)), owner);
  return r;
}

[[noreturn]] void reject_kind(TokenStream& ts, const Token& t, long long kind) {
  const char* what = kind == 8    ? "rational tensor-product patches"
                     : kind == 9  ? "PN triangles"
                     : kind == 10 ? "PN quads"
                                  : nullptr;
  if (what)
    ts.fail(t.line, std::string("patch kind ") + std::to_string(kind) + " (" + what +
                        ") is not supported; supported kinds are 1, 3, 4 and 5");
  ts.fail(t.line, "unknown patch kind " + std::to_string(kind) + "; supported kinds are 1, 3, 4 and 5");
}

void take_group(TokenStream& ts, const Token& t, PatchFile& out) {
  const std::string rest = ts.rest_of_line(t);
  if (rest.empty()) ts.fail(t.line, "a Group line needs an id and a name: Group <id> <name>");
  const auto space = rest.find(' ');
  out.groups.push_back(PatchGroup{rest.substr(0, space),
                                  space == std::string::npos ? std::string() : rest.substr(space + 1),
                                  t.line});
}

}  // namespace

PatchFile parse_bv(std::string_view text, const std::string& path) {
  TokenStream ts(text, path);
  PatchFile out{path, {}, {}};
  while (!ts.at_end()) {
    const Token t = ts.take();
    if (t.text == "Group") {
      take_group(ts, t, out);
      continue;
    }
    const ParsedCount kind = parse_count(t.text, 99);
    if (!kind.ok)
      ts.fail(t.line, "expected a patch kind (1, 3, 4 or 5) or 'Group', found '" + printable_token(t.text) +
                          "'" + (out.records.empty() ? "" : " (too many control points in the previous patch?)"));
    RawPatch r;
    switch (kind.value) {
      case 1: r = take_polyhedron(ts, t.line); break;
      case 3: r = take_triangle(ts, t.line); break;
      case 4: r = take_tensor(ts, t.line, PatchKind::TensorSquare); break;
      case 5: r = take_tensor(ts, t.line, PatchKind::Tensor); break;
      default: reject_kind(ts, t, kind.value);
    }
    if (!out.groups.empty()) r.group = out.groups.size() - 1;
    out.records.push_back(std::move(r));
  }
  if (out.records.empty()) ts.fail(ts.line(), "no patches in the file");
  return out;
}

PatchFile parse_bpt(std::string_view text, const std::string& path) {
  TokenStream ts(text, path);
  PatchFile out{path, {}, {}};
  if (ts.at_end()) ts.fail(ts.line(), "no patches in the file (expected a patch count)");
  const auto count = static_cast<std::size_t>(ts.take_count("patch count", kMaxPolyhedronCount));
  if (count == 0) ts.fail(1, "no patches in the file (patch count 0)");
  for (std::size_t p = 0; p < count; ++p) {
    const std::size_t line = ts.line();
    const std::string owner = "patch " + std::to_string(p + 1) + " of " + std::to_string(count);
    if (ts.at_end()) ts.fail(line, "unexpected end of file: expected " + owner);
    const int m = take_degree(ts, "u-degree of " + owner, 1);
    const int n = take_degree(ts, "v-degree of " + owner, 1);
    check_total_degree(ts, line, m + n, owner);
    RawPatch r{PatchKind::Tensor, m, n, {}, {}, {}, line};
    r.points = take_points(ts, static_cast<std::size_t>((m + 1) * (n + 1)), owner);
    out.records.push_back(std::move(r));
  }
  if (!ts.at_end())
    ts.fail(ts.line(), "unexpected '" + printable_token(ts.peek().text) + "' after the last of " +
                           std::to_string(count) + " patches");
  return out;
}

PatchFile read_patch_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "read error");
  const std::string text = buffer.str();
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool bpt = lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".bpt") == 0;
  return bpt ? parse_bpt(text, path) : parse_bv(text, path);
}

}  // namespace bzg
