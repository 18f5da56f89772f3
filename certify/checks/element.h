// SPDX-License-Identifier: AGPL-3.0-or-later
// A curved tetrahedral element as the certifier sees it: the degree and the exact control
// points in storage order (certify/bernstein/simplex.h), whatever tool produced it.
#pragma once

#include <cstddef>
#include <vector>

#include "certify/io/patch_file.h"

namespace bzg::certify {

struct ElementNet {
  int degree = 1;
  std::vector<RawPoint> points;  // simplex3_count(degree) control points
};

}  // namespace bzg::certify
