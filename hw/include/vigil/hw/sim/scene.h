#pragma once
// A set of primitives with a bounding-volume hierarchy, for nearest-hit and any-hit
// (shadow) queries.

#include <memory>
#include <string>
#include <vector>

#include "vigil/hw/sim/primitives.h"

namespace vigil::sim {

// What an object id in the ground-truth mask stands for.
struct ObjectInfo {
  int id = 0;
  std::string name;  // "platform", "rail", "knife blade", ...
};

class Scene {
 public:
  // Adds a primitive and returns its index. Invalidates the hierarchy until build().
  int add(std::unique_ptr<Primitive> primitive);
  // Names an object id for the ground truth (ids 1..255, they go into an 8-bit mask).
  void nameObject(int id, const std::string& name);
  // Builds the hierarchy; call once after the last add().
  void build();

  // Nearest hit with t in (tMin, tMax).
  bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const;
  // True when anything lies on the ray with t in (tMin, tMax).
  bool occluded(const Ray& ray, double tMin, double tMax) const;

  const Primitive& primitive(int index) const { return *primitives_[index]; }
  int size() const { return static_cast<int>(primitives_.size()); }
  const std::vector<ObjectInfo>& objects() const { return objects_; }
  std::string objectName(int id) const;

 private:
  struct Node {
    Aabb box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf range in order_
  };
  int buildNode(int first, int count);
  template <bool AnyHit>
  bool traverse(const Ray& ray, double tMin, double tMax, Hit* hit) const;

  std::vector<std::unique_ptr<Primitive>> primitives_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
  std::vector<ObjectInfo> objects_;
  bool built_ = false;
};

}  // namespace vigil::sim
