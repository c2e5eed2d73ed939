#pragma once
// Template definitions of Dcel's attribute arrays (included by dcel.hpp): named typed arrays, one
// set per record kind, heap-allocated so that Attribute views stay valid while the arrays grow.
#include <array>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace quadra::mesh {

namespace detail {

/// An attribute array that can also be deep-copied (Dcel's copy constructor needs it).
class ClonableAttribute : public AttributeBase {
 public:
  /// A deep copy of this array.
  [[nodiscard]] virtual std::unique_ptr<ClonableAttribute> clone() const = 0;
};

/// The storage behind Attribute<IdT, T>: the values plus the init value for new records.
template <class T>
class AttributeArray final : public ClonableAttribute {
 public:
  /// n elements, all init.
  AttributeArray(std::size_t n, T init) : init_(init), data_(n, init_) {}
  void resize(std::size_t n) override { data_.resize(n, init_); }
  void reserve(std::size_t n) override { data_.reserve(n); }
  void copy(std::uint32_t from, std::uint32_t to) override { data_[to] = data_[from]; }
  void permute(const std::vector<std::uint32_t>& new_to_old) override {
    std::vector<T> out;
    out.reserve(new_to_old.size());
    for (std::uint32_t old : new_to_old) out.push_back(std::move(data_[old]));
    data_ = std::move(out);
  }
  [[nodiscard]] std::unique_ptr<ClonableAttribute> clone() const override {
    return std::make_unique<AttributeArray>(*this);
  }
  /// The values, one per record.
  std::vector<T>& data() { return data_; }

 private:
  T init_;
  std::vector<T> data_;
};

}  // namespace detail

/// All attribute arrays of one Dcel, by kind (node, half-edge, face) and name.
struct Dcel::AttributeSet {
  using Map = std::map<std::string, std::unique_ptr<detail::ClonableAttribute>>;
  std::array<Map, 3> kinds;  ///< indexed by Dcel::Kind

  /// A deep copy.
  [[nodiscard]] std::unique_ptr<AttributeSet> clone() const {
    auto out = std::make_unique<AttributeSet>();
    for (std::size_t k = 0; k < kinds.size(); ++k)
      for (const auto& [name, a] : kinds[k]) out->kinds[k].emplace(name, a->clone());
    return out;
  }
};

template <class T>
std::vector<T>* Dcel::attribute_vector(int kind, const std::string& name, T init) {
  static_assert(!std::is_same_v<T, bool>, "bool attributes are not supported: use std::uint8_t");
  if (!attributes_) attributes_ = std::make_unique<AttributeSet>();
  auto& map = attributes_->kinds[kind];
  if (auto it = map.find(name); it != map.end()) {
    auto* typed = dynamic_cast<detail::AttributeArray<T>*>(it->second.get());
    if (typed == nullptr)
      throw std::logic_error("Dcel attribute '" + name + "' exists with another type");
    return &typed->data();
  }
  const std::size_t n = kind == kNodeKind       ? nodes_.size()
                        : kind == kHalfedgeKind ? halfedges_.size()
                                                : faces_.size();
  auto array = std::make_unique<detail::AttributeArray<T>>(n, std::move(init));
  auto* data = &array->data();
  map.emplace(name, std::move(array));
  return data;
}

template <class T>
Attribute<NodeId, T> Dcel::node_attribute(const std::string& name, T init) {
  return Attribute<NodeId, T>(attribute_vector<T>(kNodeKind, name, std::move(init)));
}

template <class T>
Attribute<HalfedgeId, T> Dcel::halfedge_attribute(const std::string& name, T init) {
  return Attribute<HalfedgeId, T>(attribute_vector<T>(kHalfedgeKind, name, std::move(init)));
}

template <class T>
Attribute<FaceId, T> Dcel::face_attribute(const std::string& name, T init) {
  return Attribute<FaceId, T>(attribute_vector<T>(kFaceKind, name, std::move(init)));
}

}  // namespace quadra::mesh
