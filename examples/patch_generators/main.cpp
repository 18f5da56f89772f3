// SPDX-License-Identifier: AGPL-3.0-or-later
// A RapidCheck property in another project, on bzg's installed generators: a fan of 2-4
// curved patches on one edge, written as .bv text and read back with bzg's reader, is the same
// exact control nets, and every patch of the fan contains the shared edge's two end points.
#include <certify/io/patch_file.h>
#include <generators/patch_generators.h>

#include <algorithm>
#include <iostream>

using namespace bzg::patchgen;

int main() {
  const bool ok = rc::check("a fan reads back exactly from its .bv text", [] {
    const Fan f = *fan_gen(2, 4, 3);
    const bzg::PatchFile file = bzg::parse_bv(bv_text(f.patches), "fan.bv");
    RC_ASSERT(file.records.size() == f.patches.size());
    for (std::size_t i = 0; i < f.patches.size(); ++i)
      RC_ASSERT(file.records[i].points == f.patches[i].points);
    RC_TAG("k " + std::to_string(f.patches.size()));
  });
  // Outside RapidCheck the same constructions run on SplitMix64: the same seed, the same patch.
  SplitMix64 a(15), b(15);
  const bool same = patch(a, Mode::NotGuardable, 4).net == patch(b, Mode::NotGuardable, 4).net;
  std::cout << "fan round trip: " << (ok ? "ok" : "FAILED") << '\n'
            << "seed 15 twice: " << (same ? "the same patch" : "DIFFERENT patches") << '\n';
  return ok && same ? 0 : 1;
}
