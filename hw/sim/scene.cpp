#include "vigil/hw/sim/scene.h"

#include <algorithm>
#include <stdexcept>

namespace vigil::sim {

int Scene::add(std::unique_ptr<Primitive> primitive) {
  primitives_.push_back(std::move(primitive));
  built_ = false;
  return static_cast<int>(primitives_.size()) - 1;
}

void Scene::nameObject(int id, const std::string& name) {
  if (id < 1 || id > 255) throw std::logic_error("object ids must lie in 1..255");
  for (auto& o : objects_) {
    if (o.id == id) {
      o.name = name;
      return;
    }
  }
  objects_.push_back({id, name});
}

std::string Scene::objectName(int id) const {
  for (const auto& o : objects_)
    if (o.id == id) return o.name;
  return {};
}

void Scene::build() {
  order_.resize(primitives_.size());
  for (int i = 0; i < size(); ++i) order_[i] = i;
  nodes_.clear();
  nodes_.reserve(2 * primitives_.size() + 1);
  if (!primitives_.empty()) buildNode(0, size());
  built_ = true;
}

int Scene::buildNode(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, centres;
  for (int i = first; i < first + count; ++i) {
    const Aabb b = primitives_[order_[i]]->bounds();
    box.extend(b);
    centres.extend(b.centre());
  }
  nodes_[index].box = box;
  if (count <= 2) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split along the widest axis of the centres.
  int axis = 0;
  const Eigen::Vector3d extent = centres.hi - centres.lo;
  if (extent.y() > extent[axis]) axis = 1;
  if (extent.z() > extent[axis]) axis = 2;
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int a, int b) {
                     return primitives_[a]->bounds().centre()[axis] <
                            primitives_[b]->bounds().centre()[axis];
                   });
  const int left = buildNode(first, mid - first);
  const int right = buildNode(mid, first + count - mid);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

template <bool AnyHit>
bool Scene::traverse(const Ray& ray, double tMin, double tMax, Hit* hit) const {
  if (!built_) throw std::logic_error("Scene::build() must run before queries");
  if (nodes_.empty()) return false;
  const Eigen::Vector3d invDir = ray.direction.cwiseInverse();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  bool found = false;
  double best = tMax;
  Hit candidate;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.intersect(ray, invDir, tMin, best)) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        if (primitives_[order_[i]]->intersect(ray, tMin, best, candidate)) {
          if (AnyHit) return true;
          best = candidate.t;
          candidate.primitive = order_[i];
          *hit = candidate;
          found = true;
        }
      }
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return found;
}

bool Scene::intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const {
  return traverse<false>(ray, tMin, tMax, &hit);
}

bool Scene::occluded(const Ray& ray, double tMin, double tMax) const {
  return traverse<true>(ray, tMin, tMax, nullptr);
}

}  // namespace vigil::sim
