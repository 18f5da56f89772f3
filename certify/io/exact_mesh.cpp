// SPDX-License-Identifier: AGPL-3.0-or-later
#include "certify/io/exact_mesh.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "certify/io/input_error.h"
#include "certify/io/token_stream.h"

namespace bzg {

namespace {

constexpr long long kMaxCount = 100'000'000;
constexpr int kMaxDegree = 24;
const char* const kKinds[] = {"face", "inner-edge", "boundary-edge", "straight"};

std::string strip_comments(std::string_view text) {
  std::string out;
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) out += (line.rfind('#', 0) == 0 ? std::string() : line) + '\n';
  return out;
}

void expect_word(TokenStream& ts, const std::string& word) {
  const std::size_t line = ts.line();
  const Token t = ts.take();
  if (t.text != word) ts.fail(line, "expected '" + word + "', found '" + std::string(t.text) + "'");
}

std::size_t points_per_element(int n) { return static_cast<std::size_t>((n + 1) * (n + 2) * (n + 3) / 6); }

}  // namespace

ExactMesh parse_exact_mesh(std::string_view text, const std::string& path) {
  const std::string stripped = strip_comments(text);
  TokenStream ts(stripped, path);
  ExactMesh m;
  m.path = path;
  expect_word(ts, "bzg-exact-mesh");
  if (ts.take_count("format version", 1) != 1) ts.fail(1, "unsupported format version");
  expect_word(ts, "degree");
  const std::size_t degree_line = ts.line();
  m.degree = static_cast<int>(ts.take_count("degree", kMaxDegree));
  if (m.degree < 1) ts.fail(degree_line, "degree must be at least 1");
  expect_word(ts, "elements");
  const auto count = static_cast<std::size_t>(ts.take_count("element count", kMaxCount));
  for (std::size_t e = 0; e < count; ++e) {
    expect_word(ts, "element");
    ExactElement el;
    el.tag = static_cast<std::size_t>(ts.take_count("element tag", kMaxCount));
    const std::size_t kind_line = ts.line();
    el.kind = std::string(ts.take().text);
    bool known = false;
    for (const char* k : kKinds) known = known || el.kind == k;
    if (!known) ts.fail(kind_line, "unknown element kind '" + el.kind + "' (face, inner-edge, boundary-edge, straight)");
    for (std::size_t p = 0; p < points_per_element(m.degree); ++p) {
      RawPoint q;
      for (auto& x : q) x = ts.take_number("control point " + std::to_string(p + 1) + " of element " + std::to_string(el.tag));
      el.points.push_back(q);
    }
    m.elements.push_back(std::move(el));
  }
  if (ts.at_end()) return m;
  expect_word(ts, "facets");
  const auto facets = static_cast<std::size_t>(ts.take_count("facet count", kMaxCount));
  for (std::size_t f = 0; f < facets; ++f) {
    expect_word(ts, "facet");
    PatchFacet pf;
    pf.element = static_cast<std::size_t>(ts.take_count("facet element tag", kMaxCount));
    pf.facet = static_cast<int>(ts.take_count("local facet (0-3)", 3));
    pf.patch = static_cast<std::size_t>(ts.take_count("patch index", kMaxCount));
    for (auto& c : pf.corners)
      for (auto& x : c) x = ts.take_number("facet parameter");
    m.facets.push_back(pf);
  }
  if (!ts.at_end()) ts.fail(ts.line(), "unexpected '" + std::string(ts.peek().text) + "' after the facets");
  return m;
}

ExactMesh read_exact_mesh(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open: No such file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_exact_mesh(buffer.str(), path);
}

void write_exact_mesh(const std::string& path, const ExactMesh& m) {
  std::ofstream out(path);
  out << "bzg-exact-mesh 1\ndegree " << m.degree << "\nelements " << m.elements.size() << '\n';
  for (const ExactElement& e : m.elements) {
    out << "element " << e.tag << ' ' << e.kind << '\n';
    for (const RawPoint& p : e.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  out << "facets " << m.facets.size() << '\n';
  for (const PatchFacet& f : m.facets) {
    out << "facet " << f.element << ' ' << f.facet << ' ' << f.patch;
    for (const auto& c : f.corners) out << ' ' << c[0] << ' ' << c[1];
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace bzg
