// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reference/elements/element_kind.h"

namespace bzg {

const char* to_string(ElementKind k) {
  switch (k) {
    case ElementKind::Face: return "face";
    case ElementKind::InnerEdge: return "inner-edge";
    case ElementKind::BoundaryEdge: return "boundary-edge";
    case ElementKind::Straight: return "straight";
  }
  return "?";
}

}  // namespace bzg
