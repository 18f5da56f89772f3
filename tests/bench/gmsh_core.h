// SPDX-License-Identifier: AGPL-3.0-or-later
// Gmsh's fastest per-element validity check, for `./run bench certify`: the core routine
// jacobianBasedQuality::minMaxJacobianDeterminant (the one AnalyseMeshQuality calls, Bezier
// bounds of det J in doubles). libgmsh 4.8 exports it but gmsh.h does not declare it, so it is
// declared here from Gmsh's qualityMeasuresJacobian.h (4.8), together with the two GModel
// members that give an element by tag; check the symbols with
//   nm -DC /usr/lib/x86_64-linux-gnu/libgmsh.so.4.8 | grep -e minMaxJacobianDeterminant -e
//   'GModel::current' -e getMeshElementByTag
// Only pointers to these classes are used, never their layout.
#pragma once

#include <cstddef>
#include <vector>

class MElement;
template <class scalar>
class fullMatrix;

class GModel {
 public:
  static GModel* current(int index = -1);
  MElement* getMeshElementByTag(int n);
};

namespace jacobianBasedQuality {
void minMaxJacobianDeterminant(MElement* el, double& min, double& max,
                               const fullMatrix<double>* normals = nullptr, bool debug = false);
}

namespace bzg::bench {

struct GmshCoreResult {
  std::size_t elements = 0;
  std::size_t nonpositive = 0;  // elements whose lower bound of det J is <= 0
};

// The current model's 3-D element tags (gmsh::model::mesh::getElements), once.
std::vector<std::size_t> volume_element_tags();

// minMaxJacobianDeterminant on each of these elements of the current model.
GmshCoreResult gmsh_core_check(const std::vector<std::size_t>& tags);

}  // namespace bzg::bench
