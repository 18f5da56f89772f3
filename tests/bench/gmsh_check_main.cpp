// SPDX-License-Identifier: AGPL-3.0-or-later
// bzg_gmsh_check FILE.msh: the Gmsh side of the whole-process comparison in
// `./run bench certify`, the smallest program a Gmsh user would write: read the file with the
// Gmsh SDK and run Gmsh's core Jacobian check (gmsh_core.h) on every 3-D element. Prints
// "elements N nonpositive M"; exit 0, or 2 when the file cannot be read.
#include <gmsh.h>

#include <cstdio>
#include <exception>
#include <string>

#include "tests/bench/gmsh_core.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bzg_gmsh_check FILE.msh\n");
    return 2;
  }
  // Gmsh opens a missing file as an empty model without an error.
  if (std::FILE* f = std::fopen(argv[1], "rb")) {
    std::fclose(f);
  } else {
    std::fprintf(stderr, "bzg_gmsh_check: %s: cannot open\n", argv[1]);
    return 2;
  }
  try {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::open(argv[1]);
    const auto r = bzg::bench::gmsh_core_check(bzg::bench::volume_element_tags());
    std::printf("elements %zu nonpositive %zu\n", r.elements, r.nonpositive);
    gmsh::finalize();
  } catch (const std::string& message) {
    // Gmsh 4.8 throws its error messages as std::string.
    std::fprintf(stderr, "bzg_gmsh_check: %s: %s\n", argv[1], message.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bzg_gmsh_check: %s: %s\n", argv[1], e.what());
    return 2;
  }
  return 0;
}
