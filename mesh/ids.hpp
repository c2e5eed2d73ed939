#pragma once
// Typed 32-bit indices into the DCEL's flat arrays: a FaceId is not a NodeId.
#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace quadra::mesh {

/// A strongly typed 32-bit index; the default-constructed id is invalid (max value).
template <class Tag>
class Id {
 public:
  using value_type = std::uint32_t;
  /// The invalid index (max value), as in CGAL's Surface_mesh.
  static constexpr value_type kInvalid = std::numeric_limits<value_type>::max();

  constexpr Id() = default;
  constexpr explicit Id(value_type v) : v_(v) {}
  /// The raw index, for array access.
  [[nodiscard]] constexpr value_type idx() const { return v_; }
  /// True unless this is the invalid id.
  [[nodiscard]] constexpr bool valid() const { return v_ != kInvalid; }
  friend constexpr auto operator<=>(Id, Id) = default;

 private:
  value_type v_ = kInvalid;
};

struct NodeTag {};
struct HalfedgeTag {};
struct FaceTag {};

/// Index of a mesh node.
using NodeId = Id<NodeTag>;
/// Index of a half-edge; twins are allocated in pairs (2k, 2k+1).
using HalfedgeId = Id<HalfedgeTag>;
/// Index of a bounded face.
using FaceId = Id<FaceTag>;

/// The unbounded outer face (also the inside of holes): a distinguished id with no record.
inline constexpr FaceId kOuter{FaceId::kInvalid - 1};

}  // namespace quadra::mesh

template <class Tag>
struct std::hash<quadra::mesh::Id<Tag>> {
  std::size_t operator()(quadra::mesh::Id<Tag> id) const noexcept { return id.idx(); }
};
