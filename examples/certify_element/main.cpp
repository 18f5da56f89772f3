// SPDX-License-Identifier: AGPL-3.0-or-later
// Certify a quadratic tetrahedron whose edge midpoint p_100 is lifted by t along z:
// det J = 1 - 2 t u, regular for t < 1/2 and not for t >= 1/2.
#include <certify/certify.h>

#include <iostream>

int main() {
  for (const mpq_class t : {mpq_class(1, 4), mpq_class(1, 2)}) {
    std::vector<bzg::RawPoint> p;
    // Layer k = 0: p_000 p_100 p_200 p_010 p_110 p_020; layer 1: p_001 p_101 p_011; p_002.
    for (const auto& q : {bzg::RawPoint{0, 0, 0}, bzg::RawPoint{mpq_class(1, 2), 0, t},
                          bzg::RawPoint{1, 0, 0}, bzg::RawPoint{0, mpq_class(1, 2), 0},
                          bzg::RawPoint{mpq_class(1, 2), mpq_class(1, 2), 0}, bzg::RawPoint{0, 1, 0},
                          bzg::RawPoint{0, 0, mpq_class(1, 2)},
                          bzg::RawPoint{mpq_class(1, 2), 0, mpq_class(1, 2)},
                          bzg::RawPoint{0, mpq_class(1, 2), mpq_class(1, 2)}, bzg::RawPoint{0, 0, 1}})
      p.push_back(q);
    const auto r = bzg::certify::certify_element(2, p);
    std::cout << "t = " << t << ": " << bzg::certify::to_string(r.verdict);
    if (r.witness) std::cout << ", det J = " << r.witness->det_j << " at u = " << r.witness->point[0];
    std::cout << '\n';
  }
}
