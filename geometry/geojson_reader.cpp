// GeoJSON reader (nlohmann::json), errors by JSON path.
#include "geometry/geojson_reader.hpp"

#include <nlohmann/json.hpp>

#include "geometry/input_error.hpp"

namespace quadra::geometry {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(source_ + ": " + path + ": " + what);
  }

  const json& member(const json& obj, const char* key, const std::string& path) const {
    if (!obj.is_object()) fail(path, std::string("expected an object, found ") + obj.type_name());
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing member \"") + key + "\"");
    return *it;
  }

  std::string type_of(const json& obj, const std::string& path) const {
    const json& t = member(obj, "type", path);
    if (!t.is_string())
      fail(path + ".type", std::string("expected a string, found ") + t.type_name());
    return t.get<std::string>();
  }

  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, std::string("expected an array, found ") + v.type_name());
    return v;
  }

  /// Rings of one Polygon's coordinates array at `path`.
  void polygon(const json& coords, const std::string& path, RawPolygon& out) const {
    array(coords, path);
    if (coords.empty()) fail(path, "Polygon with no ring");
    for (std::size_t r = 0; r < coords.size(); ++r) {
      const std::string rpath = path + "[" + std::to_string(r) + "]";
      const json& ring = array(coords[r], rpath);
      RawRing raw;
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const std::string ppath = rpath + "[" + std::to_string(i) + "]";
        const json& pos = array(ring[i], ppath);
        if (pos.size() < 2) {
          fail(ppath, "a position needs 2 numbers, found " + std::to_string(pos.size()));
        }
        double xy[2];
        for (int k = 0; k < 2; ++k) {
          if (!pos[k].is_number()) {
            fail(ppath + "[" + std::to_string(k) + "]",
                 std::string("expected a number, found ") + pos[k].type_name());
          }
          xy[k] = pos[k].get<double>();
        }
        raw.points.push_back(Point2{xy[0], xy[1]});
        raw.lines.push_back(0);
      }
      out.rings.push_back(std::move(raw));
    }
  }

  /// Reads a geometry object; returns false if it is not polygonal (and `skip_other` is set).
  bool geometry(const json& g, const std::string& path, RawPolygon& out, bool skip_other) const {
    if (skip_other && g.is_null()) return false;
    const std::string type = type_of(g, path);
    const std::string cpath = path + ".coordinates";
    if (type == "Polygon") {
      polygon(member(g, "coordinates", path), cpath, out);
      return true;
    }
    if (type == "MultiPolygon") {
      // Empty parts ([], which GeoJSON allows for empty geometries) are no polygon: skipped.
      const json& polys = array(member(g, "coordinates", path), cpath);
      std::vector<std::size_t> parts;
      for (std::size_t k = 0; k < polys.size(); ++k)
        if (!(polys[k].is_array() && polys[k].empty())) parts.push_back(k);
      if (parts.size() != 1) {
        std::string which;
        for (std::size_t k = 0; k < parts.size() && k < 4; ++k)
          which += (k ? ", " : " (") + cpath + "[" + std::to_string(parts[k]) + "]";
        if (!parts.empty()) which += parts.size() > 4 ? ", …)" : ")";
        fail(cpath, parts.empty() ? std::string("MultiPolygon with no polygon")
                                  : "MultiPolygon with " + std::to_string(parts.size()) +
                                        " polygons" + which + "; Quadra meshes one polygon");
      }
      polygon(polys[parts[0]], cpath + "[" + std::to_string(parts[0]) + "]", out);
      return true;
    }
    if (type == "GeometryCollection") {  // its first polygonal member, as for features
      const std::string gpath = path + ".geometries";
      const json& members = array(member(g, "geometries", path), gpath);
      for (std::size_t k = 0; k < members.size(); ++k)
        if (geometry(members[k], gpath + "[" + std::to_string(k) + "]", out, true)) return true;
      if (skip_other) return false;
      fail(gpath, "no Polygon or MultiPolygon geometry");
    }
    if (skip_other) return false;
    fail(path + ".type", "geometry type \"" + type + "\" is not Polygon or MultiPolygon");
  }

  RawPolygon read(const json& doc) const {
    RawPolygon out;
    out.source = source_;
    const std::string type = type_of(doc, "$");
    if (type == "FeatureCollection") {
      const json& features = array(member(doc, "features", "$"), "$.features");
      for (std::size_t f = 0; f < features.size(); ++f) {
        const std::string fpath = "$.features[" + std::to_string(f) + "]";
        if (geometry(member(features[f], "geometry", fpath), fpath + ".geometry", out, true)) {
          return out;
        }
      }
      fail("$.features", "no feature with a Polygon or MultiPolygon geometry");
    }
    if (type == "Feature") {
      const json& g = member(doc, "geometry", "$");
      if (g.is_null()) fail("$.geometry", "the feature has no geometry");
      geometry(g, "$.geometry", out, false);
      return out;
    }
    geometry(doc, "$", out, false);
    return out;
  }

 private:
  const std::string& source_;
};

}  // namespace

RawPolygon read_geojson(std::istream& in, const std::string& source) {
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(source + ": invalid JSON: " + e.what());
  } catch (const json::out_of_range& e) {
    // A number literal beyond the range of a double ("1e400"): the parser's out_of_range.406.
    throw InputError(source + ": invalid JSON: " + e.what());
  }
  return Reader(source).read(doc);
}

}  // namespace quadra::geometry
