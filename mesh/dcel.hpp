#pragma once
// Doubly connected edge list: flat arrays of nodes, half-edges and faces (DESIGN §2).
//
// Conventions: a face lies to the LEFT of its half-edges, so bounded faces are traversed
// counter-clockwise; boundary half-edges whose left side is outside the domain (or inside a hole)
// have face == kOuter. Twins are allocated in pairs: twin(h) == h ^ 1. Removed records stay in
// the arrays, marked removed, until compact() renumbers them.
#include <any>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/point.hpp"
#include "mesh/ids.hpp"

namespace quadra::mesh {

using geometry::Point2;

/// Value of a boundary tag for a half-edge that is not on an input edge.
inline constexpr std::uint32_t kNoTag = 0xffffffffu;

/// A half-edge record (paper: Orig, Twin, Pred, Succ, Inc-face).
struct Halfedge {
  NodeId origin;    ///< node it leaves
  HalfedgeId twin;  ///< opposite half-edge
  HalfedgeId next;  ///< successor in its face cycle
  HalfedgeId prev;  ///< predecessor in its face cycle
  FaceId face;      ///< face on its left (kOuter outside the domain)
};

/// A node record: coordinates and one half-edge leaving it.
struct Node {
  Point2 point;         ///< coordinates (double)
  HalfedgeId halfedge;  ///< a half-edge whose origin is this node (invalid if isolated)
};

/// A face record: one half-edge of its outer cycle (hole cycles: Dcel::inner_cycles). Four
/// bytes: a million faces carry no per-face vector for the few that have holes.
struct Face {
  HalfedgeId halfedge;  ///< a half-edge of the face's outer boundary cycle
};

/// Type-erased per-element attribute storage that grows with the DCEL (pmp-style properties).
class AttributeBase {
 public:
  virtual ~AttributeBase() = default;
  virtual void resize(std::size_t n) = 0;                       ///< grow/shrink to n elements
  virtual void reserve(std::size_t n) = 0;                      ///< room for n elements
  virtual void copy(std::uint32_t from, std::uint32_t to) = 0;  ///< copy element from -> to
  virtual void permute(const std::vector<std::uint32_t>& new_to_old) = 0;  ///< compaction
};

/// A typed attribute array indexed by one id type; a view that stays valid while the DCEL lives.
template <class IdT, class T>
class Attribute {
 public:
  Attribute() = default;
  /// Element access.
  T& operator[](IdT id) { return (*data_)[id.idx()]; }
  /// Element access.
  const T& operator[](IdT id) const { return (*data_)[id.idx()]; }
  /// True if bound to a DCEL.
  [[nodiscard]] bool valid() const { return data_ != nullptr; }
  /// The underlying array (one entry per record, removed ones included).
  [[nodiscard]] const std::vector<T>& vector() const { return *data_; }

 private:
  friend class Dcel;
  explicit Attribute(std::vector<T>* d) : data_(d) {}
  std::vector<T>* data_ = nullptr;
};

/// The mesh: three flat arrays with O(1) local operations.
class Dcel {
 public:
  Dcel();
  ~Dcel();
  Dcel(Dcel&&) noexcept;
  Dcel& operator=(Dcel&&) noexcept;
  Dcel(const Dcel&);
  Dcel& operator=(const Dcel&);

  // ---- construction ---------------------------------------------------------------------
  /// Builds one bounded face from rings of points: rings[0] counter-clockwise (outer boundary),
  /// the others clockwise holes (inner cycles of the same face). Boundary half-edge i of ring r
  /// (points[i] -> points[i+1]) gets boundary tag tags[r][i] when tags is given, else kNoTag.
  static Dcel from_rings(const std::vector<std::vector<Point2>>& rings,
                         const std::vector<std::vector<std::uint32_t>>& tags = {});
  /// Adds an isolated node (used by mesh builders); O(1).
  NodeId add_node(Point2 p);
  /// Makes room for `extra_*` more records of each kind (and their tags and attributes), so a
  /// builder that knows how many it will add (a structured grid of a million quads) grows the
  /// arrays once, to the size needed, instead of by doubling: no copies, no over-allocation
  /// (peak memory). No effect where the capacity already suffices; ids and contents unchanged.
  void reserve_more(std::size_t extra_nodes, std::size_t extra_halfedges, std::size_t extra_faces);
  /// Adds a bounded face whose boundary runs counter-clockwise through the given existing nodes,
  /// reusing existing twin half-edges where an edge between two consecutive nodes already
  /// exists (so a conforming mesh can be built element by element); O(ring size) amortized.
  /// New edges get a twin with face kOuter. The kOuter cycles stay linked after every call (no
  /// finalize step): the boundary is re-linked at each node of the new face, and where the
  /// boundary touches a node more than once the gaps are ordered by angle (node coordinates).
  /// Throws std::logic_error (nothing changed) for < 3 nodes, repeated or unknown nodes, a
  /// non-positive signed area (not counter-clockwise), an edge already bounded on that side, a
  /// node with no boundary gap, or two reused edges at a node not consecutive on the boundary.
  FaceId add_face(std::span<const NodeId> ccw_nodes);

  // ---- queries ---------------------------------------------------------------------------
  /// record
  [[nodiscard]] const Halfedge& halfedge(HalfedgeId h) const { return halfedges_[h.idx()]; }
  [[nodiscard]] const Node& node(NodeId n) const { return nodes_[n.idx()]; }  ///< record
  [[nodiscard]] const Face& face(FaceId f) const { return faces_[f.idx()]; }  ///< record
  /// One half-edge per inner (hole) cycle of f not yet joined (empty for nearly every face).
  [[nodiscard]] const std::vector<HalfedgeId>& inner_cycles(FaceId f) const;
  [[nodiscard]] Point2 point(NodeId n) const { return nodes_[n.idx()].point; }  ///< coordinates
  void set_point(NodeId n, Point2 p) { nodes_[n.idx()].point = p; }             ///< move a node
  [[nodiscard]] NodeId origin(HalfedgeId h) const { return halfedges_[h.idx()].origin; }  ///< Orig
  [[nodiscard]] NodeId target(HalfedgeId h) const { return origin(twin(h)); }  ///< Orig of twin
  [[nodiscard]] HalfedgeId twin(HalfedgeId h) const { return halfedges_[h.idx()].twin; }  ///< Twin
  [[nodiscard]] HalfedgeId next(HalfedgeId h) const { return halfedges_[h.idx()].next; }  ///< Succ
  [[nodiscard]] HalfedgeId prev(HalfedgeId h) const { return halfedges_[h.idx()].prev; }  ///< Pred
  /// Inc-face
  [[nodiscard]] FaceId face_of(HalfedgeId h) const { return halfedges_[h.idx()].face; }
  [[nodiscard]] bool is_boundary(HalfedgeId h) const;  ///< true if h or its twin has face kOuter

  /// Record array sizes (removed records included): valid ids are below these.
  [[nodiscard]] std::uint32_t node_capacity() const { return std::uint32_t(nodes_.size()); }
  /// see above
  [[nodiscard]] std::uint32_t halfedge_capacity() const { return std::uint32_t(halfedges_.size()); }
  /// see above
  [[nodiscard]] std::uint32_t face_capacity() const { return std::uint32_t(faces_.size()); }
  /// Live record counts.
  [[nodiscard]] std::uint32_t num_nodes() const;
  [[nodiscard]] std::uint32_t num_edges() const;      ///< live half-edge pairs
  [[nodiscard]] std::uint32_t num_faces() const;      ///< live bounded faces
  [[nodiscard]] bool is_removed(HalfedgeId h) const;  ///< removed by remove_edge
  [[nodiscard]] bool is_removed(FaceId f) const;      ///< removed by remove_edge (merged away)
  /// Always false for now: no operation removes nodes (compact() keeps isolated nodes too).
  [[nodiscard]] bool is_removed(NodeId n) const;
  /// The half-edge from a to b, or an invalid id if there is none; O(degree a).
  [[nodiscard]] HalfedgeId find_halfedge(NodeId a, NodeId b) const;

  // ---- traversal -------------------------------------------------------------------------
  /// Traverse-face: calls fn(h) for each half-edge of f's outer cycle, in order; O(size f).
  /// A template, not a std::function: the call per half-edge was most of the cost of the walks
  /// every stage makes (face_points, face_size, face_halfedges).
  template <class F>
  void traverse_face(FaceId f, F&& fn) const {
    const HalfedgeId start = faces_[f.idx()].halfedge;
    HalfedgeId h = start;
    do {
      fn(h);
      h = next(h);
    } while (h != start);
  }
  /// The half-edges of f's outer cycle, in order, starting at face(f).halfedge; O(size f).
  [[nodiscard]] std::vector<HalfedgeId> face_halfedges(FaceId f) const;
  /// The nodes of f's outer cycle in counter-clockwise order; O(size f).
  [[nodiscard]] std::vector<NodeId> face_nodes(FaceId f) const;
  /// Number of half-edges of f's outer cycle; O(size f).
  [[nodiscard]] std::uint32_t face_size(FaceId f) const;
  /// Calls fn(h) for each half-edge leaving n, counter-clockwise around n, starting at
  /// node(n).halfedge and stepping h = twin(prev(h)) (next(twin(h)) would be clockwise). Works on
  /// the boundary too because kOuter cycles are linked; nothing is called for isolated nodes.
  /// O(degree).
  void for_each_outgoing(NodeId n, const std::function<void(HalfedgeId)>& fn) const;
  /// Number of edges at n; O(degree).
  [[nodiscard]] std::uint32_t degree(NodeId n) const;

  // ---- operations ------------------------------------------------------------------------
  /// Split-face: joins origin(ei) to origin(ej) by a new edge inside f; ei and ej must lie on
  /// f's outer cycle, have distinct origins and not be consecutive-with-same-edge. f keeps the
  /// cycle ei … prev(ej) + new half-edge (origin(ej) -> origin(ei)); the new face, returned,
  /// gets the new half-edge (origin(ei) -> origin(ej)), ej … prev(ei). O(1) + O(size new face).
  /// Inner cycles of f stay with f. Throws std::logic_error (nothing changed) when f is not a
  /// live bounded face, ei or ej is not on f's outer cycle, origin(ei) == origin(ej), or
  /// ej == next(ei) or ei == next(ej) (either side would be a 2-gon duplicating a cycle edge).
  /// A duplicate of an edge elsewhere (not on the cycle next to ei/ej) is not checked.
  /// face(f).halfedge becomes ei; the new face copies f's face attributes; the new pair gets
  /// kNoTag and the half-edge attributes' init values. The outer-cycle check walks the new
  /// face's side; only for a face with inner cycles it may also walk the rest of f.
  FaceId split_face(FaceId f, HalfedgeId ei, HalfedgeId ej);
  /// Joins an inner (hole) cycle of f to its outer cycle by a new edge from origin(e_outer) to
  /// origin(e_inner); no new face. Returns the new half-edge leaving origin(e_outer). The
  /// linking is O(1) + O(#inner cycles of f); validating that e_outer is on f's outer cycle and
  /// e_inner on one of its inner cycles walks both cycles. Throws std::logic_error otherwise.
  HalfedgeId connect_hole(FaceId f, HalfedgeId e_outer, HalfedgeId e_inner);
  /// Split-edge: inserts a node at p on the edge of h; h keeps its origin and now ends at the
  /// new node; the returned half-edge leaves the new node in h's direction. The new half-edges
  /// copy the half-edge attributes of h and twin(h). O(1).
  HalfedgeId split_edge(HalfedgeId h, Point2 p);
  /// Remove-edge: removes h and twin(h), merging their two bounded faces into face_of(h); the
  /// face of twin(h) is marked removed. Both faces must be bounded and different, and h, twin(h)
  /// must lie on their faces' outer cycles (always so for edges with bounded faces on both
  /// sides built by these operations); throws std::logic_error otherwise, nothing changed. The
  /// inner cycles of the removed face move to the survivor; node(n).halfedge of both endpoints
  /// is re-pointed if needed. O(size f1 + size f2).
  void remove_edge(HalfedgeId h);
  /// Rotate-edge: moves the edge of h (between bounded faces f1 = face_of(h) and f2 =
  /// face_of(twin(h)), neither with inner cycles) to join origin(ei) and origin(ej), as
  /// remove_edge(h) then split_face(f1, ei, ej) would, but reusing the pair of h and both faces (no
  /// record is added or removed: nothing grows). ei must be on f1's cycle and ej on f2's, neither
  /// h, twin(h) nor the half-edge after them (the new edge would share an end with the old one).
  /// Afterwards h runs origin(ej) -> origin(ei) in f1, whose cycle is ei … prev(ej) h; twin(h) runs
  /// origin(ei) -> origin(ej) in f2, whose cycle is ej … prev(ei) twin(h). Tags and attributes of
  /// the pair stay. Throws std::logic_error (nothing changed) otherwise. O(size f1 + size f2).
  void rotate_edge(HalfedgeId h, HalfedgeId ei, HalfedgeId ej);
  /// Renumbers live records densely (removed ones dropped), keeping relative order and
  /// permuting attributes. O(total size).
  void compact();

  // ---- invariants ------------------------------------------------------------------------
  /// Verifies twin(twin h)=h, next(prev h)=h, prev(next h)=h, consistent face labels along
  /// every cycle, node.halfedge leaves the node, every bounded face cycle has >= 3 edges, the
  /// face's halfedge lies on its own cycle, and Euler's formula for the bounded faces
  /// V - E + sum_f (1 - inner_f) = 1 - #holes (with #holes = kOuter cycles - 1, for one
  /// connected mesh). Returns an empty string when all hold, else the first violation found.
  /// Also: rotation around every node reaches all of its outgoing half-edges, every bounded
  /// half-edge is on its face's outer or one inner cycle, no edge has kOuter on both sides.
  /// V counts nodes with at least one edge (isolated nodes are ignored). For meshes in several
  /// pieces (e.g. while add_face builds) the general planar form is checked:
  /// V - E + sum_f (1 - inner_f) = 2 (C - sum_f inner_f) - K, with C the connected components
  /// of the edge graph and K the kOuter cycles; for one connected mesh it is the formula above.
  /// O(total size).
  [[nodiscard]] std::string check_invariants() const;

  // ---- attributes ------------------------------------------------------------------------
  /// Per-node attribute array, created with value init on first request (by name). Records
  /// added later get init; a later request by the same name returns the same array (its init
  /// argument is then ignored); the same name with another type throws std::logic_error.
  /// bool is not supported (std::vector<bool> has no T&): use std::uint8_t.
  template <class T>
  Attribute<NodeId, T> node_attribute(const std::string& name, T init = T{});
  /// Per-half-edge attribute array (see node_attribute).
  template <class T>
  Attribute<HalfedgeId, T> halfedge_attribute(const std::string& name, T init = T{});
  /// Per-face attribute array (see node_attribute).
  template <class T>
  Attribute<FaceId, T> face_attribute(const std::string& name, T init = T{});

  /// Built-in half-edge attribute: input edge tag of boundary half-edges (kNoTag elsewhere).
  /// Both twins of a boundary edge carry the tag; split_edge keeps it on both pieces.
  [[nodiscard]] std::uint32_t boundary_tag(HalfedgeId h) const { return tags_[h.idx()]; }
  void set_boundary_tag(HalfedgeId h, std::uint32_t tag) { tags_[h.idx()] = tag; }  ///< set it

 private:
  struct AttributeSet;
  /// Which record array an attribute follows.
  enum Kind : int { kNodeKind = 0, kHalfedgeKind = 1, kFaceKind = 2 };
  template <class T>
  std::vector<T>* attribute_vector(int kind, const std::string& name, T init);

  Halfedge& he(HalfedgeId h) { return halfedges_[h.idx()]; }
  void link(HalfedgeId a, HalfedgeId b);  // next(a) = b, prev(b) = a
  HalfedgeId new_edge_pair();             // appends a pair with tags and attributes grown
  FaceId new_face();                      // appends a face with attributes grown
  NodeId new_node(Point2 p);              // appends a node with attributes grown
  void grow_attributes(int kind, std::size_t n);
  void copy_attributes(int kind, std::uint32_t from, std::uint32_t to);
  bool on_cycle(HalfedgeId start, HalfedgeId target) const;  // target reached from start by next
  void check_split_face(FaceId f, HalfedgeId ei, HalfedgeId ej) const;
  void check_add_face(std::span<const NodeId> nodes, const std::vector<HalfedgeId>& found) const;
  void relink_boundary_at(NodeId v, const std::vector<HalfedgeId>& outgoing);
  std::vector<HalfedgeId> outgoing(NodeId n) const;

  std::vector<Node> nodes_;
  std::vector<Halfedge> halfedges_;
  std::vector<Face> faces_;
  std::vector<std::uint32_t> tags_;                                   // parallel to halfedges_
  std::unordered_map<std::uint32_t, std::vector<HalfedgeId>> inner_;  // face -> hole cycles
  std::uint32_t removed_edges_ = 0;           // removed half-edge pairs (until compact)
  std::uint32_t removed_faces_ = 0;           // removed faces (until compact)
  std::unique_ptr<AttributeSet> attributes_;  // may be null (moved-from or never used)
};

}  // namespace quadra::mesh

#include "mesh/dcel_attributes.hpp"
