// SPDX-License-Identifier: AGPL-3.0-or-later
// The certificate `bzg check-mesher` asks of another mesher's output, from the independent
// certifier (bzg_certify, linked as in mesh_certificate.h):
//   .bzg (exact): the full certificate of `bzg-certify OUT --patches IN`: every element
//         regular, facets conform, no overlapping pair, injectivity, conformance to IN;
//         and, beyond it, the sides of the input: every patch facet has an element on both
//         sides, or every one on one side (a hole at a patch, e.g. a dropped element there,
//         is a valid mesh of another region, which the certificate alone accepts);
//   .msh (rounded): that of `bzg-certify OUT`: regularity, facets, overlaps, injectivity;
//         conformance to the patches cannot be checked (a .msh does not say which facet lies
//         on which patch) and is reported not-checked.
// An inconclusive element or an undecided check is not a certificate.
#pragma once

#include <string>

namespace bzg {

struct OutputCertificate {
  bool certified = false;
  bool readable = true;  // false: the file could not be read as a mesh (summary says why)
  std::string summary;   // "CERTIFIED ..." or "NOT CERTIFIED: ...; first problem: ..."
};

OutputCertificate certify_output(const std::string& output, const std::string& input,
                                 unsigned threads);

}  // namespace bzg
