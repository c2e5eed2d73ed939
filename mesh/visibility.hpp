#pragma once
// Exact wedge and segment-visibility tests over a DCEL, with Boost.Geometry rtrees of its edges
// and nodes so that a query costs O(log n + what it touches) instead of a scan.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "mesh/dcel.hpp"
#include "mesh/splitting_cost.hpp"

namespace quadra::mesh {

/// Exact: the direction from c.at to q lies strictly inside the corner's open angular sector
/// (the face side of prev -> at -> next). Reflex and flat corners are handled.
[[nodiscard]] bool in_open_wedge(const Corner& c, Point2 q);

/// Exact: a chord from c.at towards q cuts the corner into two angles that are each strictly
/// below 180° (so a reflex corner is resolved, a convex one split inside).
[[nodiscard]] bool splits_below_180(const Corner& c, Point2 q);

/// Exact: the ray from c.at through q splits the (reflex) corner into two angles of at most
/// 180°, neither of them 0° — a chord along an incident edge's extension leaves an exactly flat
/// node, which a convex piece allows (orthogonal polygons are cut this way into rectangles).
[[nodiscard]] bool splits_at_most_180(const Corner& c, Point2 q);

/// Exact: the corner's interior angle is above 180° (clockwise turn prev -> at -> next, or a
/// 360° spike). Flat (exactly collinear, continuing) corners are not reflex.
[[nodiscard]] bool corner_is_reflex(const Corner& c);

/// The edge index of half-edge h (twins share it): h.idx() / 2.
[[nodiscard]] inline std::uint32_t edge_of(HalfedgeId h) { return h.idx() >> 1; }

/// A ray hit: the half-edge of the hit edge and the hit parameter along it (floating point).
struct RayHit {
  HalfedgeId halfedge;  ///< half-edge (even one of the pair) of the first edge hit
  double t_ray = 0.0;   ///< distance parameter along the ray direction
  double s_edge = 0.0;  ///< parameter along origin(halfedge) -> target(halfedge), in [0, 1]
};

/// Rtree of the DCEL's edges (by bounding box); the geometry of an edge is read from the DCEL
/// at query time, so a box only has to contain its edge (split edges keep their old box).
class EdgeIndex {
 public:
  /// Indexes every live edge of dcel; the index reads dcel by reference while it lives.
  explicit EdgeIndex(const Dcel& dcel);
  ~EdgeIndex();
  EdgeIndex(const EdgeIndex&) = delete;
  EdgeIndex& operator=(const EdgeIndex&) = delete;
  /// Adds an edge (after split_edge or a new chord piece); O(log n).
  void insert(std::uint32_t edge);
  /// Exact: the closed segment [p, q] shares no point with any indexed edge, except edges
  /// incident to node np or node nq (pass an invalid id for none) and the edge skip_edge.
  [[nodiscard]] bool segment_clear(Point2 p, Point2 q, NodeId np, NodeId nq,
                                   std::uint32_t skip_edge = kNoTag) const;
  /// Floating point: every indexed edge not incident to np or nq (and not skip_edge) keeps a
  /// distance of at least clearance from the segment [p, q]. A chord that passes a node or edge
  /// closer than that leaves a face too thin to fill (a rounding-level sliver).
  [[nodiscard]] bool segment_has_clearance(Point2 p, Point2 q, NodeId np, NodeId nq,
                                           double clearance,
                                           std::uint32_t skip_edge = kNoTag) const;
  /// First edge (not incident to origin_node) hit by the ray o + t·dir, t > 0, computed in
  /// floating point (a candidate generator; the caller validates exactly). max_t bounds t.
  [[nodiscard]] std::optional<RayHit> cast_ray(Point2 o, Point2 dir, NodeId origin_node,
                                               double max_t) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Rtree of node points for k-nearest candidate queries.
class NodeIndex {
 public:
  /// Indexes every live node of dcel.
  explicit NodeIndex(const Dcel& dcel);
  /// An empty index (nodes come by insert).
  NodeIndex();
  ~NodeIndex();
  NodeIndex(const NodeIndex&) = delete;
  NodeIndex& operator=(const NodeIndex&) = delete;
  /// Adds a node; O(log n).
  void insert(NodeId n, Point2 p);
  /// The k nodes nearest to p, sorted by id (deterministic order); O(log n + k).
  [[nodiscard]] std::vector<NodeId> nearest(Point2 p, std::uint32_t k) const;
  /// Number of indexed nodes.
  [[nodiscard]] std::uint32_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quadra::mesh
