// SPDX-License-Identifier: AGPL-3.0-or-later
#include <doctest/doctest.h>
#include <rapidcheck.h>

#include "generators/core_generators.h"
#include "reference/core/vec3.h"

using namespace bzg;

TEST_CASE("cross, dot and det follow the right-hand rule exactly") {
  const Vec3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  CHECK(cross(ex, ey) == ez);
  CHECK(cross(ey, ex) == -ez);
  CHECK(dot(Vec3(rational(1, 3), 2, 0), Vec3(3, rational(1, 2), 7)) == 2);
  CHECK(det(ex, ey, ez) == 1);
  CHECK(det(ey, ex, ez) == -1);
  CHECK(det(ex, ey, ex + ey) == 0);
}

TEST_CASE("det is alternating and cross is orthogonal to its factors") {
  CHECK(rc::check("det(a,b,c) = -det(b,a,c) = det(b,c,a); a.(a x b) = 0", [] {
    const Vec3 a = *gen::small_vec3(), b = *gen::small_vec3(), c = *gen::small_vec3();
    RC_ASSERT(det(a, b, c) == -det(b, a, c));
    RC_ASSERT(det(a, b, c) == det(b, c, a));
    RC_ASSERT(dot(a, cross(a, b)) == 0);
    RC_ASSERT(dot(b, cross(a, b)) == 0);
  }));
}
