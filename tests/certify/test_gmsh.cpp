// SPDX-License-Identifier: AGPL-3.0-or-later
// The certifier on meshes made by Gmsh: reading (orders 1-6, .msh 2.2 and 4.1, ASCII and
// binary), the exact Lagrange-to-Bernstein conversion, and agreement with Gmsh's own Jacobian
// bound (AnalyseMeshQuality) where that bound is clearly positive or clearly negative.
#include <doctest/doctest.h>

#include <gmsh.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "certify/bernstein/evaluate.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/mesh_checks.h"
#include "certify/checks/mesh_regularity.h"
#include "certify/checks/mesh_view.h"
#include "certify/checks/msh_certificate.h"
#include "certify/io/input_error.h"
#include "certify/io/msh_element_types.h"
#include "certify/io/msh_gmsh.h"
#include "tests/certify/gmsh_meshes.h"

using namespace bzg;
using namespace bzg::certify;
using test::MeshSpec;
using test::Shape;

namespace {

// Gmsh's minJ/maxJ is a double-precision estimate; only values this far from zero count as
// "clearly" positive or negative in the comparison. A test-side margin, not a certifier one.
constexpr double kGmshClearMargin = 0.01;

std::map<std::size_t, Verdict> verdicts(const MshFile& mesh) {
  MeshRegularityOptions options;
  options.threads = 2;
  const MeshRegularity r = certify_mesh_regularity(mesh, options);
  std::map<std::size_t, Verdict> out;
  for (const MshTetrahedra& block : mesh.tetrahedra)
    for (std::size_t tag : block.tags) out[tag] = Verdict::Regular;
  for (const ElementFailure& f : r.failures) out[f.tag] = f.result.verdict;
  return out;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bzg_test_" + name)).string();
}

}  // namespace

TEST_CASE("Gmsh tetrahedra of orders 1-6 convert exactly to Bezier nets") {
  GmshSession session;
  const int expected_type[] = {0, 4, 11, 29, 30, 31, 71};
  for (int order = 1; order <= 6; ++order) {
    CAPTURE(order);
    test::make_mesh(MeshSpec{Shape::Sphere, order, false, 0.7, false});
    const MshFile mesh = current_gmsh_model("sphere");
    REQUIRE(mesh.tetrahedra.size() == 1);
    const MshTetrahedra& block = mesh.tetrahedra.front();
    CHECK(block.type.gmsh_type == expected_type[order]);
    const LagrangeToBernstein conversion(order, block.type.local_coords);
    const auto n = static_cast<std::size_t>(block.type.num_nodes);
    for (std::size_t e = 0; e < std::min<std::size_t>(block.tags.size(), 8); ++e) {
      std::vector<RawPoint> nodes;
      for (std::size_t k = 0; k < n; ++k) nodes.push_back(mesh.point(block.nodes[e * n + k]));
      const ElementNet net = conversion.convert(nodes);
      for (std::size_t k = 0; k < n; ++k) {
        const Index4& a = conversion.lattice(k);
        const Barycentric b{mpq_class(a[0], order), mpq_class(a[1], order), mpq_class(a[2], order),
                            mpq_class(a[3], order)};
        Barycentric c = b;
        for (auto& x : c) x.canonicalize();
        CHECK(evaluate_tet(net.points, order, c) == nodes[k]);
      }
    }
  }
}

TEST_CASE("the four .msh variants read the same mesh") {
  GmshSession session;
  test::make_mesh(MeshSpec{Shape::Torus, 2, false, 0.4, false});
  const MshFile memory = current_gmsh_model("torus");
  const auto expected = verdicts(memory);
  for (const auto& [version, binary] : {std::pair{4.1, false}, std::pair{4.1, true},
                                        std::pair{2.2, false}, std::pair{2.2, true}}) {
    CAPTURE(version);
    CAPTURE(binary);
    const std::string path = temp_path("variant.msh");
    test::write_msh(path, version, binary);
    const MshFile read = read_msh(path);
    std::filesystem::remove(path);
    REQUIRE(read.tetrahedra.size() == 1);
    CHECK(read.tetrahedra.front().tags == memory.tetrahedra.front().tags);
    CHECK(read.coordinates.size() == memory.coordinates.size());
    CHECK(read.surface_triangles > 0);
    CHECK(verdicts(read) == expected);
  }
}

TEST_CASE("incomplete (serendipity) tetrahedra are rejected by name") {
  GmshSession session;
  test::make_mesh(MeshSpec{Shape::FilletedBox, 3, false, 0.5, true});
  const MshFile mesh = current_gmsh_model("box");
  try {
    certify_mesh_regularity(mesh, {});
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("Tetrahedron 16") != std::string::npos);
    CHECK(std::string(e.what()).find("serendipity") != std::string::npos);
  }
}

TEST_CASE("an unoptimized order-3 torus has invalid elements; the optimized one certifies") {
  GmshSession session;
  test::make_mesh(MeshSpec{Shape::Torus, 3, false, 0.3, false});
  MeshRegularityOptions options;
  options.threads = 2;
  const MeshRegularity raw = certify_mesh_regularity(current_gmsh_model("torus"), options);
  CHECK(raw.irregular > 0);
  MeshRegularityOptions exact_only = options;
  exact_only.element.use_filter = false;
  const MeshRegularity exact = certify_mesh_regularity(current_gmsh_model("torus"), exact_only);
  CHECK(exact.by_filter == 0);
  CHECK(exact.irregular == raw.irregular);
  REQUIRE(exact.failures.size() == raw.failures.size());
  for (std::size_t i = 0; i < exact.failures.size(); ++i) CHECK(exact.failures[i].tag == raw.failures[i].tag);
  for (const ElementFailure& f : raw.failures)
    if (f.result.verdict == Verdict::Irregular) CHECK(f.result.witness->det_j <= 0);
  test::make_mesh(MeshSpec{Shape::Torus, 3, true, 0.3, false});
  const MeshRegularity optimized = certify_mesh_regularity(current_gmsh_model("torus"), options);
  CHECK(optimized.irregular == 0);
  CHECK(optimized.inconclusive == 0);
  CHECK(optimized.regular == optimized.elements);
  MESSAGE("torus order 3: " << raw.irregular << " of " << raw.elements
                            << " irregular unoptimized, 0 of " << optimized.elements << " optimized");
}

// For each order 2-4, without and with optimization: where Gmsh's minJ/maxJ is clearly
// positive our verdict must be Regular, where clearly negative Irregular.
static void compare_with_gmsh(Shape shape) {
  GmshSession session;
  const std::string name = test::shape_name(shape);
  for (int order : {2, 3, 4}) {
    for (bool optimize : {false, true}) {
      CAPTURE(name);
      CAPTURE(order);
      CAPTURE(optimize);
      test::make_mesh(MeshSpec{shape, order, optimize, 0.4, false});
      const auto ratio = test::gmsh_jacobian_ratio();
      const auto ours = verdicts(current_gmsh_model("m"));
      std::size_t clear = 0, invalid = 0, unclear = 0;
      std::ostringstream disagreements;
      for (const auto& [tag, verdict] : ours) {
        const double r = ratio.at(tag);
        invalid += verdict != Verdict::Regular;
        if (r > -kGmshClearMargin && r < kGmshClearMargin) {
          ++unclear;
          continue;
        }
        ++clear;
        const Verdict gmsh = r > 0 ? Verdict::Regular : Verdict::Irregular;
        if (gmsh != verdict) disagreements << " " << tag << "(gmsh " << r << ", ours " << to_string(verdict) << ")";
      }
      MESSAGE(name << " order " << order << std::string(optimize ? " optimized" : "") << ": "
                   << ours.size() << " elements, " << invalid << " not regular, " << clear
                   << " clear in Gmsh, " << unclear << " unclear");
      CHECK_MESSAGE(disagreements.str().empty(), "disagreements:" << disagreements.str());
    }
  }
}

TEST_CASE("verdicts agree with Gmsh's Jacobian bound: sphere") { compare_with_gmsh(Shape::Sphere); }
TEST_CASE("verdicts agree with Gmsh's Jacobian bound: torus") { compare_with_gmsh(Shape::Torus); }
TEST_CASE("verdicts agree with Gmsh's Jacobian bound: spherical shell") {
  compare_with_gmsh(Shape::SphericalShell);
}
TEST_CASE("verdicts agree with Gmsh's Jacobian bound: filleted box") {
  compare_with_gmsh(Shape::FilletedBox);
}

namespace {

std::multiset<int> signs(const BoundaryCheck& b) { return {b.component_signs.begin(), b.component_signs.end()}; }

// The mesh checks on the .msh's nodes (MshView: node ids, filters from the nodes' doubles)
// against the same checks on the exact nets (NetsView: ids of exact control points, filters
// from rounded exact values), the facet check against the exact control-point version, and the
// straightness test on the nodes against the exact test on the converted nets.
void compare_views(const std::string& what) {
  CAPTURE(what);
  const MshFile mesh = current_gmsh_model("m");
  std::vector<std::size_t> tags;
  const auto nets = exact_nets(mesh, tags);
  std::vector<bool> straight;
  for (const auto& e : nets) straight.push_back(is_straight(e));
  const MshView view(mesh);
  for (std::size_t e = 0; e < nets.size(); ++e) REQUIRE(view.pairwise(e) == straight[e]);
  const MeshCheckResult fast = check_mesh(view, true, 2);
  const MeshCheckResult exact = check_mesh(nets, tags, straight, true, 2);
  const FacetCheck reference = check_facets(nets, tags);
  for (const FacetCheck* f : {&fast.facets, &exact.facets}) {
    CHECK(f->interior == reference.interior);
    CHECK(f->boundary.size() == reference.boundary.size());
    CHECK(f->failures.size() == reference.failures.size());
  }
  CHECK(fast.overlaps.size() == exact.overlaps.size());
  CHECK(fast.boundary.closed == exact.boundary.closed);
  CHECK(fast.boundary.components == exact.boundary.components);
  CHECK(fast.boundary.planar == exact.boundary.planar);
  CHECK(fast.boundary.crossing.empty() == exact.boundary.crossing.empty());
  CHECK(fast.boundary.undecided.size() == exact.boundary.undecided.size());
  CHECK(signs(fast.boundary) == signs(exact.boundary));
  CHECK(fast.injectivity.substr(0, 20) == exact.injectivity.substr(0, 20));
  MESSAGE(what << ": " << nets.size() << " elements, " << fast.boundary.pairs_tested << " facet pairs, "
               << fast.boundary.pairs_by_filter << " by the filter, " << fast.boundary.exact_facets
               << " facets converted exactly; " << fast.injectivity);
}

}  // namespace

TEST_CASE("filtered mesh checks on the nodes agree with the checks on exact nets") {
  GmshSession session;
  for (int order : {1, 2, 3}) {
    test::make_mesh(MeshSpec{Shape::Sphere, order, false, 0.5, false});
    compare_views("sphere order " + std::to_string(order));
  }
  test::make_mesh(MeshSpec{Shape::SphericalShell, 3, false, 0.5, false});
  compare_views("shell order 3");
  test::make_mesh(MeshSpec{Shape::Sphere, 2, true, 1.0, false});
  test::add_shifted_copy(1.6, 0, 0);
  compare_views("overlapping sphere copies, order 2");
}

namespace {

// certify_msh on 1, 2 and 3 threads against its parts run apart on one thread: the
// regularity check of each element's exact net (certify_nets: no Lagrange filter, no
// pieces), then the mesh checks on a view of the same mesh.
void compare_with_parts(const std::string& what) {
  CAPTURE(what);
  const MshFile mesh = current_gmsh_model("m");
  std::vector<std::size_t> tags;
  const auto nets = exact_nets(mesh, tags);
  const MeshRegularity apart = certify_nets(nets, tags, {});
  const MeshCheckResult checks = check_mesh(MshView(mesh), apart.regular == apart.elements);
  for (unsigned threads : {1u, 2u, 3u}) {
    CAPTURE(threads);
    MeshRegularityOptions options;
    options.threads = threads;
    const MshCertificate c = certify_msh(mesh, options);
    const MeshRegularity& r = c.regularity;
    CHECK(r.elements == apart.elements);
    CHECK(r.regular == apart.regular);
    CHECK(r.irregular == apart.irregular);
    CHECK(r.inconclusive == apart.inconclusive);
    REQUIRE(r.failures.size() == apart.failures.size());
    for (std::size_t i = 0; i < r.failures.size(); ++i) {
      CHECK(r.failures[i].tag == apart.failures[i].tag);
      CHECK(r.failures[i].result.verdict == apart.failures[i].result.verdict);
      CHECK(r.failures[i].result.kind == apart.failures[i].result.kind);
    }
    CHECK(c.checks.facets.boundary.size() == checks.facets.boundary.size());
    CHECK(c.checks.facets.failures.size() == checks.facets.failures.size());
    CHECK(c.checks.overlaps.size() == checks.overlaps.size());
    // certify_msh tests straight pairs only where the certificate fails (PairwiseTest::
    // when_needed); check_mesh always does, and finds no overlap where the certificate holds.
    CHECK(c.checks.overlaps_by_certificate == (checks.injectivity == "certified"));
    CHECK(c.checks.overlap_stats.pairs ==
          (c.checks.overlaps_by_certificate ? 0 : checks.overlap_stats.pairs));
    CHECK(c.checks.pairwise_elements == checks.pairwise_elements);
    CHECK(c.checks.boundary.crossing == checks.boundary.crossing);
    CHECK(c.checks.injectivity == checks.injectivity);
  }
  MESSAGE(what << ": " << apart.irregular << " of " << apart.elements << " irregular; "
               << checks.injectivity);
}

}  // namespace

TEST_CASE("MeshRegularityRun: no result until every element is checked; the same result twice") {
  GmshSession session;
  test::make_mesh(MeshSpec{Shape::Torus, 3, false, 0.3, false});
  const MshFile mesh = current_gmsh_model("m");
  MeshRegularityRun run(mesh, {});
  CHECK_THROWS_AS(run.result(), std::logic_error);
  REQUIRE(run.piece());
  CHECK_THROWS_AS(run.result(), std::logic_error);  // one piece is not the mesh
  while (run.piece()) {
  }
  const MeshRegularity first = run.result(), second = run.result();
  const MeshRegularity whole = certify_mesh_regularity(mesh, {});
  REQUIRE(first.irregular > 0);
  for (const MeshRegularity* r : {&first, &second}) {
    CHECK(r->regular == whole.regular);
    CHECK(r->irregular == whole.irregular);
    REQUIRE(r->failures.size() == whole.failures.size());
    for (std::size_t i = 0; i < r->failures.size(); ++i) {
      CHECK(r->failures[i].tag == whole.failures[i].tag);
      REQUIRE(r->failures[i].result.witness.has_value() == whole.failures[i].result.witness.has_value());
      if (whole.failures[i].result.witness)
        CHECK(r->failures[i].result.witness->det_j == whole.failures[i].result.witness->det_j);
    }
  }
}

TEST_CASE("certify_msh on one to three threads gives the certificate of its parts run apart") {
  GmshSession session;
  test::make_mesh(MeshSpec{Shape::Torus, 3, false, 0.3, false});
  REQUIRE(certify_mesh_regularity(current_gmsh_model("m"), {}).irregular > 0);
  compare_with_parts("unoptimized torus, order 3");
  test::make_mesh(MeshSpec{Shape::Sphere, 2, true, 1.0, false});
  compare_with_parts("sphere, order 2");
  test::add_shifted_copy(1.6, 0, 0);
  compare_with_parts("overlapping sphere copies, order 2");
  test::make_mesh(MeshSpec{Shape::Sphere, 1, false, 0.5, false});
  compare_with_parts("sphere, order 1 (every element straight)");
  test::add_shifted_copy(1.6, 0, 0);
  compare_with_parts("overlapping sphere copies, order 1");
}

namespace {

// A mesh as data independent of node numbering: per element type, element tag -> the
// coordinates of its nodes in order; the other 3-D element counts; the triangle count.
struct MeshContent {
  std::map<int, std::map<std::size_t, std::vector<std::array<double, 3>>>> elements;
  std::map<int, std::vector<std::array<long, 3>>> lattices;  // complete type -> nodes * order
  std::set<std::pair<std::string, std::size_t>> others;
  std::size_t nodes = 0, triangles = 0;
  bool operator==(const MeshContent& o) const {
    return elements == o.elements && lattices == o.lattices && others == o.others &&
           nodes == o.nodes && triangles == o.triangles;
  }
};

MeshContent content(const MshFile& m) {
  MeshContent out;
  out.nodes = m.coordinates.size();
  out.triangles = m.surface_triangles;
  out.others = {m.other_volume_elements.begin(), m.other_volume_elements.end()};
  for (const MshTetrahedra& b : m.tetrahedra) {
    const auto n = static_cast<std::size_t>(b.type.num_nodes);
    for (std::size_t e = 0; e < b.tags.size(); ++e)
      for (std::size_t k = 0; k < n; ++k)
        out.elements[b.type.gmsh_type][b.tags[e]].push_back(m.coordinates[b.nodes[e * n + k]]);
    // Reference nodes of complete tetrahedra (the native reader gives none for serendipity
    // ones, which the certifier refuses by name).
    const int o = b.type.order;
    if (b.type.num_nodes != (o + 1) * (o + 2) * (o + 3) / 6) continue;
    auto& lattice = out.lattices[b.type.gmsh_type];
    for (std::size_t k = 0; k < b.type.local_coords.size() / 3; ++k)
      lattice.push_back({std::lround(b.type.local_coords[3 * k] * b.type.order),
                         std::lround(b.type.local_coords[3 * k + 1] * b.type.order),
                         std::lround(b.type.local_coords[3 * k + 2] * b.type.order)});
  }
  return out;
}

}  // namespace

TEST_CASE("the native element-type table and tetrahedron node order are Gmsh's") {
  GmshSession session;
  int types = 0;
  for (int type = 1; type <= 200; ++type) {
    CAPTURE(type);
    std::string name;
    int dim = 0, order = 0, num_nodes = 0, primary = 0;
    std::vector<double> local;
    bool known = true;
    try {
      gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, primary);
    } catch (...) {
      known = false;
    }
    const GmshElementType* ours = gmsh_element_type(type);
    REQUIRE((ours != nullptr) == known);
    if (!known) continue;
    ++types;
    CHECK(ours->name == name);
    CHECK(ours->dim == dim);
    CHECK(ours->order == order);
    CHECK(ours->num_nodes == num_nodes);
  }
  CHECK(types > 100);
  for (int order = 1; order <= 10; ++order) {
    CAPTURE(order);
    std::string name;
    int dim = 0, got = 0, num_nodes = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(gmsh::model::mesh::getElementType("Tetrahedron", order),
                                            name, dim, got, num_nodes, local, primary);
    const auto lattice = gmsh_tetrahedron_lattice(order);
    REQUIRE(lattice.size() == static_cast<std::size_t>(num_nodes));
    for (std::size_t k = 0; k < lattice.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c) CHECK(std::lround(local[3 * k + c] * order) == lattice[k][c]);
  }
}

TEST_CASE("the native .msh reader reads what the Gmsh SDK reads, orders 1-7, all four variants") {
  GmshSession session;
  const auto compare = [](const std::string& what) {
    for (const auto& [version, binary] : {std::pair{4.1, false}, std::pair{4.1, true},
                                          std::pair{2.2, false}, std::pair{2.2, true}}) {
      CAPTURE(what);
      CAPTURE(version);
      CAPTURE(binary);
      const std::string path = temp_path("native.msh");
      test::write_msh(path, version, binary);
      const MeshContent native = content(read_msh(path));
      const MeshContent gmsh = content(read_msh_with_gmsh(path));
      std::filesystem::remove(path);
      CHECK(!native.elements.empty());
      CHECK(native.triangles > 0);
      CHECK(native == gmsh);
    }
  };
  for (int order = 1; order <= 7; ++order) {
    test::make_mesh(MeshSpec{Shape::Sphere, order, false, 0.9, false});
    compare("sphere order " + std::to_string(order));
  }
  test::make_mesh(MeshSpec{Shape::FilletedBox, 3, false, 0.5, true});
  compare("serendipity box");
  test::make_mesh(MeshSpec{Shape::Sphere, 2, true, 1.0, false});
  test::add_shifted_copy(1.6, 0, 0);
  compare("two volumes");
}

TEST_CASE("an empty block of tetrahedra adds none, in both readers (from review)") {
  GmshSession session;
  // One linear tetrahedron, then a block of order-2 tetrahedra that declares none (Gmsh's
  // model lists no type for it; the native reader used to list it, with no elements).
  const std::string path = temp_path("empty_block.msh");
  std::ofstream(path) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                      << "$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                      << "$EndNodes\n$Elements\n2 1 1 1\n3 1 4 1\n1 1 2 3 4\n3 1 11 0\n"
                      << "$EndElements\n";
  const auto check = [](const MshFile& m) {
    REQUIRE(m.tetrahedra.size() == 1);
    CHECK(m.tetrahedra[0].type.gmsh_type == 4);
    REQUIRE(m.tetrahedra[0].tags.size() == 1);
    CHECK(m.tetrahedra[0].tags[0] == 1);
  };
  check(read_msh(path));
  check(read_msh_with_gmsh(path));
  std::filesystem::remove(path);
}

namespace {

// How many 3-D elements Gmsh 4.8 reads from the file (its model replaced by the file's). Its
// MSH 2 reader throws "Model is empty" at post-processing data before $Elements, and every
// file opened after that in the process reads as empty: none read, and Gmsh started afresh.
std::size_t elements_read_by_gmsh(const std::string& path) {
  gmsh::clear();
  bool threw = false;
  try {
    gmsh::open(path);
  } catch (const std::string&) {
    threw = true;
  } catch (const std::exception&) {
    threw = true;
  }
  if (threw) {
    gmsh::finalize();
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    return 0;
  }
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, 3);
  std::size_t n = 0;
  for (const auto& t : tags) n += t.size();
  return n;
}

// Gmsh's current model as a .msh file of each version, ASCII (before any gmsh::open replaces
// the model).
std::map<double, std::string> written_ascii(const std::string& path) {
  std::map<double, std::string> out;
  for (double version : {4.1, 2.2}) {
    test::write_msh(path, version, false);
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    out[version] = text.str();
  }
  return out;
}

}  // namespace

TEST_CASE("blanks after section markers: the native reader reads what Gmsh reads, or refuses") {
  GmshSession session;
  // Gmsh 4.8's MSH 4 reader ends a section only at "$End" and its opening line's exact text:
  // a blank after one of the two makes it read no later section (no elements here), and the
  // native reader refuses the file (test_msh_reader.cpp). The same blank after both: the mesh.
  // Its MSH 2 reader ends a section at the next "$" line: a blank anywhere changes nothing.
  test::make_mesh(MeshSpec{Shape::Sphere, 2, false, 0.9, false});
  const std::string path = temp_path("blanks.msh");
  const auto blank_after = [&](const std::string& file, const std::string& marker) {
    std::string out = file;
    const std::size_t at = out.find("\n" + marker + "\n");
    REQUIRE(at != std::string::npos);
    return out.insert(at + 1 + marker.size(), " ");
  };
  for (const auto& [version, original] : written_ascii(path)) {
    CAPTURE(version);
    std::ofstream(path, std::ios::trunc) << original;
    const MeshContent whole = content(read_msh(path));
    REQUIRE(whole.elements.size() == 1);
    const std::string both = blank_after(blank_after(original, "$Nodes"), "$EndNodes");
    for (const std::string& file :
         {blank_after(original, "$Nodes"), blank_after(original, "$EndNodes"), both}) {
      std::ofstream(path, std::ios::trunc) << file;
      const bool gmsh_reads_all =
          elements_read_by_gmsh(path) == whole.elements.begin()->second.size();
      CHECK(gmsh_reads_all == (version == 2.2 || file == both));
      if (gmsh_reads_all) {
        CHECK(content(read_msh(path)) == whole);
        CHECK(content(read_msh_with_gmsh(path)) == whole);
      } else {
        CHECK_THROWS_AS(read_msh(path), InputError);
      }
    }
  }
  std::filesystem::remove(path);
}

TEST_CASE(
    "post-processing data before $Elements: Gmsh reads no elements, the native reader refuses") {
  GmshSession session;
  // At a $NodeData, $ElementData or $ElementNodeData section (by prefix) Gmsh 4.8's readers stop
  // reading the mesh: before $Elements it has none. After $Elements nothing changes.
  test::make_mesh(MeshSpec{Shape::Sphere, 2, false, 0.9, false});
  const std::string path = temp_path("post_processing.msh");
  const std::string data = "1\n\"x\"\n1\n0.0\n3\n0\n1\n1\n1 0.5\n";
  for (const auto& [version, original] : written_ascii(path)) {
    std::ofstream(path, std::ios::trunc) << original;
    const MeshContent whole = content(read_msh(path));
    REQUIRE(whole.elements.size() == 1);
    const std::size_t n = whole.elements.begin()->second.size();
    for (const std::string name : {"NodeData", "ElementData", "ElementNodeData", "NodeDataX"})
      for (const std::string before : {"$Nodes\n", "$Elements\n", ""}) {
        CAPTURE(version);
        CAPTURE(name);
        CAPTURE(before);
        std::string file = original;
        const std::size_t at = before.empty() ? file.size() : file.find(before);
        REQUIRE(at != std::string::npos);
        file.insert(at, "$" + name + "\n" + data + "$End" + name + "\n");
        std::ofstream(path, std::ios::trunc) << file;
        const bool after_elements = before.empty();
        CHECK(elements_read_by_gmsh(path) == (after_elements ? n : 0));
        if (after_elements) {
          CHECK(content(read_msh(path)) == whole);
        } else {
          CHECK_THROWS_WITH_AS(
              read_msh(path),
              doctest::Contains("before $Elements: Gmsh stops reading the mesh there"), InputError);
        }
      }
  }
  std::filesystem::remove(path);
}

TEST_CASE(
    "element blocks in unknown entities or of another dimension: Gmsh refuses, and so does the "
    "native reader") {
  GmshSession session;
  const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const std::string surface_and_volume =
      "$Entities\n0 0 1 1\n1 0 0 0 1 1 1 0 0\n1 0 0 0 1 1 1 0 0\n$EndEntities\n";
  const auto nodes_in = [](const std::string& entity) {
    return "$Nodes\n1 4 1 4\n" + entity +
           " 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n";
  };
  const auto elements = [](const std::string& blocks, int count, int n) {
    return "$Elements\n" + std::to_string(count) + " " + std::to_string(n) + " 1 " +
           std::to_string(n) + "\n" + blocks + "$EndElements\n";
  };
  const std::string tet = "1 1 2 3 4\n";
  struct Case {
    std::string what, file;
    bool read;  // by Gmsh 4.8, as checked below
  };
  const std::vector<Case> cases = {
      {"entity of a node block, no $Entities",
       head + nodes_in("3 1") + elements("3 1 4 1\n" + tet, 1, 1), true},
      {"entity of $Entities, nodes elsewhere",
       head + surface_and_volume + nodes_in("3 9") + elements("3 1 4 1\n" + tet, 1, 1), true},
      {"entity of neither", head + nodes_in("3 1") + elements("3 2 4 1\n" + tet, 1, 1), false},
      {"entity of neither, with $Entities",
       head + surface_and_volume + nodes_in("3 1") + elements("3 7 4 1\n" + tet, 1, 1), false},
      {"tetrahedra in a surface",
       head + surface_and_volume + nodes_in("3 1") + elements("2 1 4 1\n" + tet, 1, 1), false},
      {"triangles in a volume",
       head + nodes_in("3 1") + elements("3 1 4 1\n" + tet + "3 1 2 1\n2 1 2 3\n", 2, 2), false}};
  const std::string path = temp_path("entities.msh");
  for (const Case& c : cases) {
    CAPTURE(c.what);
    std::ofstream(path, std::ios::trunc) << c.file;
    CHECK(elements_read_by_gmsh(path) == (c.read ? 1u : 0u));
    if (c.read) {
      CHECK(read_msh(path).tetrahedra.size() == 1);
    } else {
      CHECK_THROWS_WITH_AS(read_msh(path), doctest::Contains("Gmsh 4.8 refuses the file"),
                           InputError);
    }
  }
  std::filesystem::remove(path);
}

TEST_CASE("MSH 2.2 keeps one element per tag in Gmsh: a repeated tag is refused natively") {
  GmshSession session;
  const std::string path = temp_path("repeated_tag.msh");
  const std::string head =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n"
      "3 0 1 0\n4 0 0 1\n5 0 0 -1\n$EndNodes\n$Elements\n";
  // Two tetrahedra of tag 1; a tetrahedron and a triangle of tag 1 and a tetrahedron of tag 2.
  for (const auto& [elements, gmsh_reads] :
       {std::pair{std::string("2\n1 4 2 0 1 1 2 3 4\n1 4 2 0 1 1 3 2 5\n"), 1u},
        std::pair{std::string("3\n1 4 2 0 1 1 2 3 4\n1 2 2 0 2 1 2 3\n2 4 2 0 1 1 3 2 5\n"), 1u},
        std::pair{std::string("2\n1 4 2 0 1 1 2 3 4\n2 4 2 0 1 1 3 2 5\n"), 2u}}) {
    CAPTURE(elements);
    std::ofstream(path, std::ios::trunc) << head << elements << "$EndElements\n";
    CHECK(elements_read_by_gmsh(path) == gmsh_reads);
    if (gmsh_reads == 2) {
      CHECK(read_msh(path).tetrahedra.at(0).tags.size() == 2);
    } else {
      CHECK_THROWS_WITH_AS(read_msh(path), doctest::Contains("occurs twice"), InputError);
    }
  }
  std::filesystem::remove(path);
}

TEST_CASE("a partitioned mesh reads as Gmsh reads it; a block in an unknown entity is refused") {
  GmshSession session;
  // $PartitionedEntities declares the partitions' entities, which the element blocks name
  // (from review: the entity check was skipped for such files, where Gmsh applies it).
  test::make_mesh(MeshSpec{Shape::Sphere, 1, false, 0.9, false});
  gmsh::model::mesh::partition(2);
  const std::string path = temp_path("partitioned.msh");
  test::write_msh(path, 4.1, false);
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  const std::string written = text.str();
  REQUIRE(written.find("$PartitionedEntities") != std::string::npos);
  const MeshContent native = content(read_msh(path));
  CHECK(native == content(read_msh_with_gmsh(path)));
  REQUIRE(native.elements.size() == 1);
  CHECK(elements_read_by_gmsh(path) == native.elements.begin()->second.size());
  // The first element block's entity tag made 999.
  const std::size_t elements = written.find("$Elements\n");
  const std::size_t block = written.find('\n', written.find('\n', elements) + 1) + 1;
  const std::size_t tag = written.find(' ', block) + 1;
  std::string broken = written;
  broken.replace(tag, written.find(' ', tag) - tag, "999");
  std::ofstream(path, std::ios::trunc) << broken;
  CHECK(elements_read_by_gmsh(path) == 0);
  CHECK_THROWS_WITH_AS(read_msh(path),
                       doctest::Contains("which neither $Entities nor a node block"), InputError);
  std::filesystem::remove(path);
}
