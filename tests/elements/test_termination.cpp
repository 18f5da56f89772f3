// SPDX-License-Identifier: AGPL-3.0-or-later
// Lemmas 8 and 11 (Sec. 5.1, 5.3), measured: under repeated 1:4 subdivision of a curved
// triangle, the blue and red cones shrink to rays at a fixed angle from each other, and the
// face elements' base angles and relative heights go to zero. The sequences are printed; the
// assertions are the rates the lemmas' proofs give (cone spread O(h), so sin^2 of it O(h^2):
// a factor 4 per level; base angles and height / diameter O(h)), asserted with slack.
#include <doctest/doctest.h>

#include <iostream>
#include <vector>

#include "reference/core/subdivision.h"
#include "reference/core/triangle_net.h"
#include "reference/elements/face_element.h"
#include "reference/patches/input_patches.h"

using namespace bzg;

namespace {

// sin^2 of the angle between u and v, exact.
Scalar sin2(const Vec3& u, const Vec3& v) {
  const Scalar d = dot(u, v);
  return 1 - d * d / (dot(u, u) * dot(v, v));
}

std::vector<Vec3> vectors(const TriangleNet<Vec3>& net) { return net.points(); }

// The largest sin^2 between two vectors of a cone (its spread; 0 for a ray), and the smallest
// sin^2 between a vector of one cone and one of the other (their separation).
Scalar spread(const std::vector<Vec3>& cone) {
  Scalar worst = 0;
  for (const Vec3& a : cone)
    for (const Vec3& b : cone)
      if (dot(a, b) < 0) return 1;
      else worst = std::max(worst, sin2(a, b));
  return worst;
}

Scalar separation(const std::vector<Vec3>& c0, const std::vector<Vec3>& c1) {
  Scalar best = 1;
  for (const Vec3& a : c0)
    for (const Vec3& b : c1) best = std::min(best, sin2(a, b));
  return best;
}

// The largest sin^2 of a base angle (between the base and a side facet, Sec. 5.3) of the
// face element's linear version, 1 for a right or obtuse one; and (height / diameter)^2.
struct Shape {
  Scalar base_angle, height;
};

Shape shape(const FaceElement& f) {
  const int n = f.net.degree();
  const std::array<Vec3, 3> c{f.net.at(0, 0, 0), f.net.at(n, 0, 0), f.net.at(0, n, 0)};
  const Vec3& tip = f.net.at(0, 0, n);
  const Vec3 base = cross(c[1] - c[0], c[2] - c[0]);
  Shape s{0, 0};
  Scalar diameter = 0;
  for (int e = 0; e < 3; ++e) {
    const Vec3& a = c[static_cast<std::size_t>(e)];
    const Vec3& b = c[static_cast<std::size_t>((e + 1) % 3)];
    const Vec3 side = cross(b - a, tip - a);  // outward (face_element.h)
    s.base_angle = std::max(s.base_angle, dot(base, side) <= 0 ? Scalar(1) : sin2(base, side));
    diameter = std::max(diameter, dot(b - a, b - a));
  }
  const Scalar h = dot(tip - c[0], base);
  s.height = h * h / dot(base, base) / diameter;
  return s;
}

struct Level {
  Scalar blue, red, apart;
  std::optional<Shape> element;
};

// Levels 0..levels of 1:4 pieces, taking piece `which(level)` each time.
std::vector<Level> measure(const BezierTriangle& p, int levels, int piece) {
  std::vector<Level> out;
  SubPatch s = whole_patch(0, p);
  for (int level = 0; level <= levels; ++level) {
    const auto blue = vectors(blue_vectors(s.net)), red = vectors(red_vectors(s.net));
    Level l{spread(blue), spread(red), separation(blue, red), std::nullopt};
    if (auto f = patch_face_element(0, s.domain, s.net, Side::Positive)) l.element = shape(*f);
    out.push_back(l);
    s = split_1to4(s)[static_cast<std::size_t>(piece)];
  }
  return out;
}

double d(const Scalar& x) { return x.get_d(); }

void print(const char* what, const std::vector<Level>& ls) {
  std::cout << what << " (level: blue spread, red spread, blue-red separation [sin^2]; face element base angle "
               "[sin^2], (height/diameter)^2)\n";
  for (std::size_t i = 0; i < ls.size(); ++i) {
    std::cout << "  " << i << ": " << d(ls[i].blue) << ", " << d(ls[i].red) << ", " << d(ls[i].apart);
    if (ls[i].element) std::cout << "; " << d(ls[i].element->base_angle) << ", " << d(ls[i].element->height);
    else std::cout << "; not strongly guardable";
    std::cout << '\n';
  }
}

BezierTriangle fixture_patch(const char* name) {
  return patch_nets(input_patches(read_patch_file(std::string(BZG_FIXTURES) + "/" + name))).front();
}

// A strongly bent quadratic graph: z = 2 (x^2 + x y) over the unit triangle (heights of the
// control points 0, 0, 2 on the x-axis row, 1 in the middle: exact Bernstein coefficients).
BezierTriangle bent() {
  auto p = BezierTriangle::filled(2, Vec3{});
  for_each_triangle_index(2, [&](int i, int j) { p.at(i, j) = Vec3(rational(i, 2), rational(j, 2), 0); });
  p.at(2, 0).z = 2;
  p.at(1, 1).z = 1;
  return p;
}

}  // namespace

TEST_CASE("Lemma 8 and 11, measured: cones become rays apart, face elements become flat") {
  const int levels = 7;
  for (int piece : {0, 3}) {
    for (const auto& [name, p] : {std::pair{"cubic_triangle.bv", fixture_patch("cubic_triangle.bv")},
                                  std::pair{"z = 2 (x^2 + xy)", bent()}}) {
      CAPTURE(name);
      CAPTURE(piece);
      const auto ls = measure(p, levels, piece);
      print((std::string(name) + (piece == 0 ? ", corner pieces" : ", middle pieces")).c_str(), ls);
      // Lemma 8: spreads fall by about 4 per level (sin^2 of an O(h) angle); assert 16 over 4.
      CHECK(ls[levels].blue * 16 <= ls[levels - 4].blue);
      CHECK(ls[levels].red * 16 <= ls[levels - 4].red);
      // ... while the separation stays bounded below (it converges to that of the tangent
      // directions at the limit point).
      for (int l = levels - 4; l <= levels; ++l) CHECK(ls[static_cast<std::size_t>(l)].apart * 2 >= ls[levels].apart);
      CHECK(ls[levels].apart > 0);
      // Lemma 9 and 11: strongly guardable from some level on, then base angles and relative
      // heights fall (assert 4 over 4 levels, i.e. at least a factor sqrt 2 per two levels).
      for (int l = levels - 4; l <= levels; ++l) REQUIRE(ls[static_cast<std::size_t>(l)].element);
      CHECK(ls[levels].element->base_angle * 4 <= ls[levels - 4].element->base_angle);
      CHECK(ls[levels].element->height * 4 <= ls[levels - 4].element->height);
    }
  }
}
