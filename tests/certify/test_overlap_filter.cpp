// SPDX-License-Identifier: AGPL-3.0-or-later
// The floating-point filter in front of the separating-axis test (overlaps.h,
// proofs_notes/disjointness_test.md): on every axis it says "separates" or "does not
// separate" only where the exact test says the same, the filtered pair test agrees with the
// exact one, and a pair the filter cannot decide is decided by exact arithmetic.
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <map>
#include <random>

#include "certify/checks/overlaps.h"
#include "generators/certify_generators.h"

using namespace bzg::certify;
using bzg::RawPoint;
using gen::rational;

namespace {

std::ostream& operator<<(std::ostream& os, const Tet& t) {
  os << "Tet(";
  for (const RawPoint& p : t) os << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return os << " )";
}

// A coordinate n / den in [-2, 2]: den = 8, 7 * 32 or a big odd one (2^90 + odd, n perturbed).
rc::Gen<mpq_class> coordinate(const mpz_class& den) {
  return rc::gen::exec([den] {
    const long num = *rc::gen::inRange(-64, 65);
    mpz_class n = den * num / 32;
    if (den > 1000) n += *rc::gen::inRange(-1000, 1001);
    mpq_class q(n, den);
    q.canonicalize();
    return q;
  });
}

rc::Gen<RawPoint> point(const mpz_class& den) {
  return rc::gen::exec([den] {
    return RawPoint{*coordinate(den), *coordinate(den), *coordinate(den)};
  });
}

RawPoint affine(const Tet& t, const std::array<mpq_class, 4>& w) {
  RawPoint p{0, 0, 0};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t k = 0; k < 3; ++k) p[k] += w[i] * t[i][k];
  return p;
}

enum class Kind { apart, shared_face, shared_edge, shared_vertex, touching, overlapping };

struct Pair {
  Kind kind;
  Tet a, b;
};

std::ostream& operator<<(std::ostream& os, const Pair& p) {
  return os << p.a << " / " << p.b;
}

const char* name(Kind k) {
  switch (k) {
    case Kind::apart:
      return "apart";
    case Kind::shared_face:
      return "shared face";
    case Kind::shared_edge:
      return "shared edge";
    case Kind::shared_vertex:
      return "shared vertex";
    case Kind::touching:
      return "touching (a corner of b on a's facet plane)";
    case Kind::overlapping:
      return "overlapping";
  }
  return "";
}

// Pairs of each kind, corners in random order; b's new corners are random points or affine
// combinations of a's corners (reflections through a facet, points on a facet plane).
rc::Gen<Pair> pair_gen() {
  return rc::gen::exec([] {
    const mpz_class den = *rc::gen::element(
        mpz_class(8), mpz_class(7 * 32), (mpz_class(1) << 90) + 2 * *rc::gen::inRange(0, 1000) + 1);
    const Kind kind = *rc::gen::element(Kind::apart, Kind::shared_face, Kind::shared_edge,
                                        Kind::shared_vertex, Kind::touching, Kind::overlapping);
    Pair p{kind, {}, {}};
    for (RawPoint& c : p.a) c = *point(den);
    const auto w = [] {
      return std::array<mpq_class, 4>{
          rational(*rc::gen::inRange(-3, 4), 4), rational(*rc::gen::inRange(-3, 4), 4),
          rational(*rc::gen::inRange(-3, 4), 4), rational(*rc::gen::inRange(-3, 4), 4)};
    };
    const auto combination = [&](std::array<mpq_class, 4> c) {
      mpq_class s = c[0] + c[1] + c[2];
      c[3] = 1 - s;  // an affine combination
      return affine(p.a, c);
    };
    switch (kind) {
      case Kind::apart:
        for (RawPoint& c : p.b) {
          c = *point(den);
          c[0] += 5;
        }
        break;
      case Kind::shared_face:
        p.b = {p.a[0], p.a[1], p.a[2], combination(w())};
        break;
      case Kind::shared_edge:
        p.b = {p.a[0], p.a[1], combination(w()), combination(w())};
        break;
      case Kind::shared_vertex:
        p.b = {p.a[0], combination(w()), combination(w()), combination(w())};
        break;
      case Kind::touching: {
        auto c = w();
        c[3] = 0;
        c[2] = 1 - c[0] - c[1];  // on the plane of a's facet 0 1 2
        p.b = {affine(p.a, c), combination(w()), combination(w()), combination(w())};
        break;
      }
      case Kind::overlapping:
        p.b = p.a;
        p.b[3] = combination({rational(1, 4), rational(1, 4), rational(1, 4), 0});
        break;
    }
    std::shuffle(p.a.begin(), p.a.end(), std::mt19937(*rc::gen::arbitrary<unsigned>()));
    std::shuffle(p.b.begin(), p.b.end(), std::mt19937(*rc::gen::arbitrary<unsigned>()));
    if (*rc::gen::arbitrary<bool>()) std::swap(p.a, p.b);
    return p;
  });
}

}  // namespace

TEST_CASE("the overlap filter decides an axis only as the exact test does") {
  std::map<std::string, int> verdicts;
  CHECK(rc::check("filter_axis agrees with separated_on_axis; the pair tests agree", [&] {
    const Pair p = *pair_gen();
    const auto [fa, fb] = filter_tets(p.a, p.b);
    RC_CLASSIFY(!fa.usable || !fb.usable, "a coordinate outside the filter's range");
    bool decided = true;
    for (int k = 0; k < kAxes; ++k) {
      const AxisVerdict v = filter_axis(fa, fb, k);
      const bool exact = separated_on_axis(p.a, p.b, k);
      if (v == AxisVerdict::separates) RC_ASSERT(exact);
      if (v == AxisVerdict::does_not_separate) RC_ASSERT(!exact);
      decided = decided && v != AxisVerdict::undecided;
      ++verdicts[v == AxisVerdict::separates           ? "axis separates"
                 : v == AxisVerdict::does_not_separate ? "axis does not separate"
                                                       : "axis undecided"];
    }
    OverlapStats stats;
    const bool exact = interiors_disjoint(p.a, p.b);
    RC_ASSERT(interiors_disjoint(p.a, p.b, fa, fb, &stats) == exact);
    RC_CLASSIFY(true, name(p.kind));
    RC_CLASSIFY(exact, "disjoint");
    RC_CLASSIFY(!exact, "interiors meet");
    RC_CLASSIFY(stats.filter_decided == 1, "pair decided by the filter");
    RC_CLASSIFY(stats.exact_axes > 0, "exact test ran");
  }));
  for (const auto& [what, count] : verdicts) MESSAGE(what << ": " << count);
  CHECK(verdicts["axis separates"] > 0);
  CHECK(verdicts["axis does not separate"] > 0);
  CHECK(verdicts["axis undecided"] > 0);
}

TEST_CASE("a pair the filter cannot decide is decided exactly") {
  // A rational rotation (Pythagorean 3-4-5 about x, then about z): every coordinate becomes a
  // rounded input and every axis and difference has all components nonzero, so the filter's
  // error bound is of the order of the points' size, not of the tiny lift below.
  const auto rotate = [](const RawPoint& p) {
    const mpq_class c = rational(3, 5), s = rational(4, 5);
    const RawPoint q{p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]};
    return RawPoint{c * q[0] - s * q[1], s * q[0] + c * q[1], q[2]};
  };
  Tet a{RawPoint{0, 0, 0}, RawPoint{1, 0, 0}, RawPoint{0, 1, 0}, RawPoint{0, 0, 1}};
  // b's first corner touches a's facet z = 0 inside it; b lies below. The only separating
  // plane is z = 0, and on it that corner's projection is 0 without being one of a's corners.
  const mpq_class q = rational(1, 4);
  Tet b{RawPoint{q, q, 0}, RawPoint{1, 1, -1}, RawPoint{-1, 1, -1}, RawPoint{1, -1, -1}};
  for (RawPoint& p : a) p = rotate(p);
  const mpq_class tiny(mpz_class(1), mpz_class(1) << 58);  // in the filter's range
  for (const mpq_class& lift : {mpq_class(0), tiny}) {
    Tet bl = b;
    bl[0][2] = lift;  // then 2^-58 into a: the interiors meet
    for (RawPoint& p : bl) p = rotate(p);
    CAPTURE(lift);
    const auto [fa, fb] = filter_tets(a, bl);
    REQUIRE(fa.usable);
    REQUIRE(fb.usable);
    int undecided = 0;
    for (int k = 0; k < kAxes; ++k) {
      const AxisVerdict v = filter_axis(fa, fb, k);
      CHECK(v != AxisVerdict::separates);
      undecided += v == AxisVerdict::undecided ? 1 : 0;
    }
    CHECK(undecided > 0);
    OverlapStats stats;
    const bool disjoint = interiors_disjoint(a, bl, fa, fb, &stats);
    CHECK(disjoint == (lift == 0));  // derived by hand above, not by the program
    CHECK(disjoint == interiors_disjoint(a, bl));
    CHECK(stats.filter_decided == 0);
    CHECK(stats.exact_axes > 0);
  }
}
