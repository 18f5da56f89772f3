// SPDX-License-Identifier: AGPL-3.0-or-later
// The kinds of elements of the output mesh (Sec. 3: steps 1-3 of the method).
#pragma once

namespace bzg {

enum class ElementKind {
  Face,          // on an input patch (Sec. 4.2)
  InnerEdge,     // on an inner edge between patches (Sec. 4.3.1)
  BoundaryEdge,  // on a boundary edge (Sec. 4.3.2)
  Straight,      // filling the remaining polyhedral space (Sec. 4.4)
};

const char* to_string(ElementKind k);

}  // namespace bzg
