// SPDX-License-Identifier: AGPL-3.0-or-later
// bzg_random_inputs DIR COUNT SEED: writes COUNT patch files DIR/random_K.bv drawn from the
// RapidCheck generators (touching pairs, swept cubics with and without a loop, graph
// triangles, arbitrary and possibly irregular triangles, and their reverses), with exact
// rational coordinates, for `./run sanitize` to feed to `bzg validate` and `bzg info`.
#include <rapidcheck.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "generators/core_generators.h"
#include "generators/guard_generators.h"
#include "generators/validate_generators.h"

using namespace bzg;

namespace {

template <class T>
T sample(const rc::Gen<T>& g, std::uint64_t seed) {
  return g(rc::Random(seed), rc::kNominalSize).value();
}

std::vector<BezierTriangle> draw(std::uint64_t k, std::uint64_t seed) {
  const std::uint64_t s = seed * 1000003 + k;
  switch (k % 6) {
    case 0: {
      const gen::TouchingPair t = sample(gen::touching_pair(), s);
      return {t.p, t.q};
    }
    case 1:
      return {sample(gen::swept_cubic(true, k % 12 == 1), s).net};
    case 2:
      return {sample(gen::swept_cubic(false, true), s).net,
              reverse(sample(gen::graph_triangle(1, 3, {rational(1, 4)}), s + 1))};
    case 3:
      return {sample(gen::graph_triangle(1, 4, {rational(1, 16), Scalar(1)}), s),
              sample(gen::graph_triangle(1, 4, {rational(1, 16), Scalar(1)}), s + 1),
              sample(gen::graph_triangle(1, 4, {rational(1, 16), Scalar(1)}), s + 2)};
    case 4:  // arbitrary control points: often irregular or intersecting
      return {sample(gen::bezier_triangle(1, 3), s), sample(gen::bezier_triangle(1, 3), s + 1)};
    default: {
      const gen::TouchingPair t = sample(gen::touching_pair(), s);
      return {reverse(t.p), t.q, sample(gen::swept_cubic(true, true), s + 1).net};
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: bzg_random_inputs DIR COUNT SEED\n";
    return 2;
  }
  const std::string dir = argv[1];
  const std::uint64_t count = std::strtoull(argv[2], nullptr, 10);
  const std::uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  for (std::uint64_t k = 0; k < count; ++k) {
    std::ofstream out(dir + "/random_" + std::to_string(k) + ".bv");
    for (const BezierTriangle& t : draw(k, seed)) {
      out << "3 " << t.degree() << '\n';
      for (int j = 0; j <= t.degree(); ++j)  // row-ascending: p_00 .. p_n0, ..., p_0n
        for (int i = 0; i + j <= t.degree(); ++i) {
          const Vec3& p = t.at(i, j);
          out << p.x.get_str() << ' ' << p.y.get_str() << ' ' << p.z.get_str() << '\n';
        }
    }
    if (!out) {
      std::cerr << "bzg_random_inputs: cannot write " << dir << '\n';
      return 2;
    }
  }
  return 0;
}
