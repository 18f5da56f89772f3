// SPDX-License-Identifier: AGPL-3.0-or-later
// The mesh as the mesh-level checks (facets, overlaps, boundary) read it, whatever the format:
// per element its degree, tag, an id for the point at each control index, its control points
// in bounded doubles (for the filters) and exactly (on demand, only where a filter cannot
// decide), and whether it takes part in the pairwise overlap test.
//
// Point ids: equal ids <=> equal exact points (the nodes of a .msh, the control points of a
// .bzg). Ids are compared only along whole facets, edges and corners: for a complete Lagrange
// element the control net of a facet (or an edge) is a bijective linear function of the nodes
// at the same lattice positions on it, so two facets' nets agree under a re-indexing of the
// triangle iff their node ids do (proofs_notes/injectivity_certificate.md, the filters).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "certify/checks/element.h"
#include "certify/checks/embedding_filter.h"
#include "certify/checks/lagrange.h"
#include "certify/checks/workers.h"
#include "certify/io/msh_file.h"

namespace bzg::certify {

class MeshView {
 public:
  virtual ~MeshView() = default;
  virtual std::size_t size() const = 0;
  virtual int degree(std::size_t e) const = 0;
  virtual std::size_t tag(std::size_t e) const = 0;
  // simplex3_count(degree(e)) ids in storage order (simplex.h).
  virtual const std::uint32_t* ids(std::size_t e) const = 0;
  virtual ElementNet exact(std::size_t e) const = 0;  // thread-safe
  // The simplex3_count(degree(e)) control points in storage order, into `out` (at least that
  // long; no allocation); false when an input is above the filter's range (bounded_double.h).
  virtual bool bounded(std::size_t e, std::span<BoundedPoint> out) const = 0;
  virtual bool pairwise(std::size_t e) const = 0;
};

// Exact nets given directly (the .bzg format, tests). Keeps references: the arguments must
// outlive the view.
class NetsView final : public MeshView {
 public:
  NetsView(const std::vector<ElementNet>& nets, const std::vector<std::size_t>& tags,
           const std::vector<bool>& pairwise);
  std::size_t size() const override { return nets_.size(); }
  int degree(std::size_t e) const override { return nets_[e].degree; }
  std::size_t tag(std::size_t e) const override { return tags_[e]; }
  const std::uint32_t* ids(std::size_t e) const override { return &ids_[offsets_[e]]; }
  ElementNet exact(std::size_t e) const override { return nets_[e]; }
  bool bounded(std::size_t e, std::span<BoundedPoint> out) const override;
  bool pairwise(std::size_t e) const override { return pairwise_[e]; }

 private:
  const std::vector<ElementNet>& nets_;
  const std::vector<std::size_t>& tags_;
  const std::vector<bool>& pairwise_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> ids_;
};

// The tetrahedra of a .msh: ids of the nodes (equal doubles are equal exact values there),
// control points converted from the nodes (lagrange.h) only when asked. Pairwise: the straight
// elements, decided exactly on the nodes (an element is straight iff every node lies at the
// affine lattice point of its corners).
class MshView final : public MeshView {
 public:
  // Straightness is decided on `threads` threads. Throws std::invalid_argument as exact_nets.
  explicit MshView(const MshFile& mesh, unsigned threads = 1);
  // On the team's threads; with the blocks' conversions when the caller has them already
  // (lagrange_conversions: certify_msh makes them once for this and the regularity check).
  MshView(const MshFile& mesh, Workers& workers, SharedConversions conversions = {});
  std::size_t size() const override { return elements_.size(); }
  int degree(std::size_t e) const override;
  std::size_t tag(std::size_t e) const override;
  const std::uint32_t* ids(std::size_t e) const override { return &ids_[offsets_[e]]; }
  ElementNet exact(std::size_t e) const override;
  bool bounded(std::size_t e, std::span<BoundedPoint> out) const override;
  bool pairwise(std::size_t e) const override { return straight_[e] != 0; }
  // Node tags used by the tetrahedra that lie at the position of another such tag: one node
  // here (ids are positions), two to a solver that connects elements by tags (a crack).
  std::size_t nodes_sharing_a_position() const { return nodes_sharing_a_position_; }

 private:
  struct Element {
    std::size_t block, index;
  };
  void build(Workers& workers);  // the ids and straightness, for both constructors
  const std::size_t* nodes(std::size_t e) const;
  bool straight(std::size_t e) const;

  const MshFile& mesh_;
  SharedConversions conversions_;  // one per block
  std::vector<Element> elements_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> ids_;
  std::vector<char> straight_;  // per element, 1: straight (one byte each: written in parallel)
  std::size_t nodes_sharing_a_position_ = 0;
};

// The Lagrange-to-Bernstein conversion of a Gmsh tetrahedron type; std::invalid_argument,
// naming the type, for an order above kMaxCertifyDegree or an incomplete element (those two
// checked alone by require_supported, at no cost), or reference nodes off the lattice.
std::unique_ptr<LagrangeToBernstein> lagrange_conversion(const MshElementType& t);
void require_supported(const MshElementType& t);

// lagrange_conversion of every tetrahedron block of the mesh, in order. The exact inverse
// behind each costs 0.1 ms at order 2, 0.6 ms at order 4 and 30 ms at order 7, serially:
// made once per certificate, not once per check that needs them.
SharedConversions lagrange_conversions(const MshFile& mesh);

}  // namespace bzg::certify
