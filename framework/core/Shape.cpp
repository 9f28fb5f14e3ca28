#include "framework/core/Shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "framework/base/Types.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

namespace {

const char* kAxes[3] = {"x", "y", "z"};

std::string vectorText(const Point3& v, int dimension) {
  std::ostringstream s;
  s.precision(12);
  s << "[";
  for (int a = 0; a < dimension; ++a) s << (a ? ", " : "") << v[a];
  s << "]";
  return s.str();
}

class BoxShape final : public Shape {
 public:
  explicit BoxShape(const Region& box) : box_(box) {}
  bool contains(const Point3& x) const override {
    for (int a = 0; a < box_.dimension; ++a) {
      if (x[a] < box_.lo[a] || x[a] > box_.hi[a]) return false;
    }
    return true;
  }
  Region bounds() const override { return box_; }
  bool isBox() const override { return true; }
  std::string describe() const override {
    std::ostringstream s;
    s.precision(12);
    s << "{";
    for (int a = 0; a < box_.dimension; ++a) {
      s << (a ? ", " : " ") << kAxes[a] << " = [" << box_.lo[a] << ", " << box_.hi[a] << "]";
    }
    s << " }";
    return s.str();
  }

 private:
  Region box_;
};

// |x - center| <= radius.
class BallShape final : public Shape {
 public:
  BallShape(int dimension, const Point3& center, double radius)
      : dimension_(dimension), center_(center), radius_(radius) {}
  bool contains(const Point3& x) const override {
    double r2 = 0.0;
    for (int a = 0; a < dimension_; ++a) r2 += (x[a] - center_[a]) * (x[a] - center_[a]);
    return r2 <= radius_ * radius_;
  }
  Region bounds() const override {
    Region b;
    b.dimension = dimension_;
    for (int a = 0; a < dimension_; ++a) {
      b.lo[a] = center_[a] - radius_;
      b.hi[a] = center_[a] + radius_;
    }
    return b;
  }
  std::string describe() const override {
    std::ostringstream s;
    s.precision(12);
    s << "{ shape = \"ball\", center = " << vectorText(center_, dimension_)
      << ", radius = " << radius_ << " }";
    return s.str();
  }

 private:
  int dimension_;
  Point3 center_;
  double radius_;
};

// (x - point) . normal <= 0.
class HalfSpaceShape final : public Shape {
 public:
  HalfSpaceShape(int dimension, const Point3& point, const Point3& normal)
      : dimension_(dimension), point_(point), normal_(normal) {}
  bool contains(const Point3& x) const override {
    double s = 0.0;
    for (int a = 0; a < dimension_; ++a) s += (x[a] - point_[a]) * normal_[a];
    return s <= 0.0;
  }
  Region bounds() const override {
    // Bounded on one side along an axis it is normal to; unbounded otherwise.
    Region b;
    b.dimension = dimension_;
    int nonZero = 0, axis = 0;
    for (int a = 0; a < dimension_; ++a) {
      b.lo[a] = -kInfinity;
      b.hi[a] = kInfinity;
      if (normal_[a] != 0.0) ++nonZero, axis = a;
    }
    if (nonZero == 1) (normal_[axis] > 0.0 ? b.hi[axis] : b.lo[axis]) = point_[axis];
    return b;
  }
  std::string describe() const override {
    return "{ shape = \"half-space\", point = " + vectorText(point_, dimension_) +
           ", normal = " + vectorText(normal_, dimension_) + " }";
  }

 private:
  int dimension_;
  Point3 point_, normal_;
};

enum class Combination { Union, Intersection, Difference };

class CompositeShape final : public Shape {
 public:
  CompositeShape(Combination kind, std::vector<std::shared_ptr<const Shape>> parts)
      : kind_(kind), parts_(std::move(parts)) {}
  bool contains(const Point3& x) const override {
    switch (kind_) {
      case Combination::Union:
        return std::any_of(parts_.begin(), parts_.end(),
                           [&](const auto& p) { return p->contains(x); });
      case Combination::Intersection:
        return std::all_of(parts_.begin(), parts_.end(),
                           [&](const auto& p) { return p->contains(x); });
      case Combination::Difference:
        return parts_[0]->contains(x) &&
               std::none_of(parts_.begin() + 1, parts_.end(),
                            [&](const auto& p) { return p->contains(x); });
    }
    return false;
  }
  Region bounds() const override {
    Region b = parts_[0]->bounds();
    if (kind_ == Combination::Difference) return b;
    for (std::size_t k = 1; k < parts_.size(); ++k) {
      const Region o = parts_[k]->bounds();
      for (int a = 0; a < b.dimension; ++a) {
        const bool hull = kind_ == Combination::Union;
        b.lo[a] = hull ? std::min(b.lo[a], o.lo[a]) : std::max(b.lo[a], o.lo[a]);
        b.hi[a] = hull ? std::max(b.hi[a], o.hi[a]) : std::min(b.hi[a], o.hi[a]);
      }
    }
    return b;
  }
  std::string describe() const override {
    static const char* names[] = {"union", "intersection", "difference"};
    std::string s = std::string("{ shape = \"") + names[static_cast<int>(kind_)] + "\", of = [";
    for (std::size_t k = 0; k < parts_.size(); ++k) s += (k ? ", " : " ") + parts_[k]->describe();
    return s + " ] }";
  }

 private:
  Combination kind_;
  std::vector<std::shared_ptr<const Shape>> parts_;
};

std::shared_ptr<const Shape> readBox(const SceneNode& r, int dimension) {
  Region region;
  region.dimension = dimension;
  for (int a = 0; a < 3; ++a) {
    if (a >= dimension) {
      if (r.has(kAxes[a])) r.fail(kAxes[a], "the scene has dimension " + std::to_string(dimension));
      continue;
    }
    const auto bounds = r.numbers(kAxes[a]);
    if (bounds.size() != 2) r.fail(kAxes[a], "expected [low, high]");
    if (!(bounds[1] > bounds[0]) || !std::isfinite(bounds[0]) || !std::isfinite(bounds[1])) {
      std::ostringstream s;
      s << "empty region: [" << bounds[0] << ", " << bounds[1] << "] needs finite low < high";
      r.fail(kAxes[a], s.str());
    }
    region.lo[a] = bounds[0];
    region.hi[a] = bounds[1];
  }
  return std::make_shared<BoxShape>(region);
}

std::shared_ptr<const Shape> readNode(const SceneNode& r, int dimension) {
  const std::string ball = dimension == 2 ? "disc" : dimension == 3 ? "sphere" : "ball";
  const std::string kind = r.choice(
      "shape", "box",
      {"box", "ball", "disc", "sphere", "half-space", "union", "intersection", "difference"});
  if (kind == "box") return readBox(r, dimension);
  if ((kind == "disc" || kind == "sphere") && kind != ball) {
    r.fail("shape", "\"" + kind + "\" is for " + (kind == "disc" ? "2D" : "3D") + "; in " +
                        std::to_string(dimension) + "D write \"ball\"");
  }
  if (kind == "ball" || kind == "disc" || kind == "sphere") {
    return std::make_shared<BallShape>(dimension, readPoint(r, "center", dimension),
                                       r.positive("radius"));
  }
  if (kind == "half-space") {
    const Point3 n = readPoint(r, "normal", dimension);
    double norm = 0.0;
    for (double c : n) norm += c * c;
    if (!(norm > 0.0)) r.fail("normal", "must not be the zero vector");
    return std::make_shared<HalfSpaceShape>(dimension, readPoint(r, "point", dimension), n);
  }
  const auto members = r.tableArray("of");
  if (members.size() < 2) {
    r.fail("of",
           "needs an array of at least two shapes, e.g. of = [ { x = [0, 1] }, "
           "{ shape = \"ball\", center = [...], radius = 0.5 } ]");
  }
  std::vector<std::shared_ptr<const Shape>> parts;
  for (const SceneNode& m : members) parts.push_back(readNode(m, dimension));
  const Combination c = kind == "union"          ? Combination::Union
                        : kind == "intersection" ? Combination::Intersection
                                                 : Combination::Difference;
  return std::make_shared<CompositeShape>(c, std::move(parts));
}

}  // namespace

Point3 readPoint(const SceneNode& node, const char* key, int dimension) {
  const auto v = node.numbers(key);
  if (static_cast<int>(v.size()) != dimension) {
    node.fail(key, "expected " + std::to_string(dimension) + " coordinate(s), got " +
                       std::to_string(v.size()));
  }
  Point3 p{0.0, 0.0, 0.0};
  for (int a = 0; a < dimension; ++a) {
    if (!std::isfinite(v[a])) node.fail(key, "coordinates must be finite");
    p[a] = v[a];
  }
  return p;
}

std::shared_ptr<const Shape> readShape(const SceneNode& table, int dimension) {
  const SceneNode r = table.table("region");
  auto shape = readNode(r, dimension);
  const Region b = shape->bounds();
  for (int a = 0; a < dimension; ++a) {
    if (!std::isfinite(b.lo[a]) || !std::isfinite(b.hi[a])) {
      table.fail("region", std::string("is unbounded along ") + kAxes[a] +
                               ": intersect a half-space with a bounded shape (a box or a ball)");
    }
    if (!(b.hi[a] > b.lo[a])) {
      table.fail("region", std::string("is empty along ") + kAxes[a] +
                               " (the parts of an intersection do not meet)");
    }
  }
  return shape;
}

std::shared_ptr<const Shape> boxShape(const Region& box) {
  return std::make_shared<BoxShape>(box);
}

}  // namespace pecm
