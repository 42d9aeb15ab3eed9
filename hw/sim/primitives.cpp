#include "vigil/hw/sim/primitives.h"

#include <cmath>
#include <utility>

namespace vigil::sim {

bool Aabb::intersect(const Ray& ray, const Eigen::Vector3d& invDir, double tMin,
                     double tMax) const {
  for (int a = 0; a < 3; ++a) {
    double t0 = (lo[a] - ray.origin[a]) * invDir[a];
    double t1 = (hi[a] - ray.origin[a]) * invDir[a];
    if (t0 > t1) std::swap(t0, t1);
    // NaN (0 * inf on a slab boundary) compares false and leaves the interval untouched.
    if (t0 > tMin) tMin = t0;
    if (t1 < tMax) tMax = t1;
    if (tMin > tMax) return false;
  }
  return true;
}

ConvexPolyhedron::ConvexPolyhedron(std::vector<Eigen::Vector4d> planes,
                                   std::vector<Eigen::Vector3d> vertices)
    : planes_(std::move(planes)), vertices_(std::move(vertices)) {
  for (const auto& v : vertices_) bounds_.extend(v);
}

bool ConvexPolyhedron::intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const {
  double tEnter = -1e300, tExit = 1e300;
  int enterPlane = -1, exitPlane = -1;
  for (int i = 0; i < static_cast<int>(planes_.size()); ++i) {
    const Eigen::Vector3d n = planes_[i].head<3>();
    const double denom = n.dot(ray.direction);
    const double dist = planes_[i][3] - n.dot(ray.origin);  // >= 0 inside this half-space
    if (std::abs(denom) < 1e-15) {
      if (dist < 0.0) return false;  // parallel and outside
      continue;
    }
    const double t = dist / denom;
    if (denom < 0.0) {  // entering
      if (t > tEnter) tEnter = t, enterPlane = i;
    } else if (t < tExit) {
      tExit = t, exitPlane = i;
    }
    if (tEnter > tExit) return false;
  }
  // Rays starting inside (shadow rays from a surface) hit the exit face.
  if (tEnter > tMin && tEnter < tMax && enterPlane >= 0) {
    hit.t = tEnter;
    hit.normal = planes_[enterPlane].head<3>();
    return true;
  }
  if (tEnter <= tMin && tExit > tMin && tExit < tMax && exitPlane >= 0) {
    hit.t = tExit;
    hit.normal = planes_[exitPlane].head<3>();
    return true;
  }
  return false;
}

Cylinder::Cylinder(const Eigen::Vector3d& centre, const Eigen::Matrix3d& frame, double radius,
                   double halfLength)
    : radius_(radius), halfLength_(halfLength) {
  origin = centre;
  axes = frame;
}

bool Cylinder::intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const {
  const Eigen::Vector3d o = toLocal(ray.origin);
  const Eigen::Vector3d d = axes.transpose() * ray.direction;
  double best = tMax;
  Eigen::Vector3d bestNormal;
  bool found = false;
  // Side: x^2 + y^2 = r^2 with |z| <= h.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-18) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - radius_ * radius_;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      for (double t : {(-b - s) / a, (-b + s) / a}) {
        if (t <= tMin || t >= best) continue;
        const double z = o.z() + t * d.z();
        if (std::abs(z) > halfLength_) continue;
        best = t;
        bestNormal = Eigen::Vector3d(o.x() + t * d.x(), o.y() + t * d.y(), 0.0) / radius_;
        found = true;
        break;
      }
    }
  }
  // Caps: z = ±h with x^2 + y^2 <= r^2.
  if (std::abs(d.z()) > 1e-18) {
    for (double side : {-1.0, 1.0}) {
      const double t = (side * halfLength_ - o.z()) / d.z();
      if (t <= tMin || t >= best) continue;
      const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
      if (x * x + y * y > radius_ * radius_) continue;
      best = t;
      bestNormal = Eigen::Vector3d(0.0, 0.0, side);
      found = true;
    }
  }
  if (!found) return false;
  hit.t = best;
  hit.normal = (axes * bestNormal).normalized();
  return true;
}

Aabb Cylinder::bounds() const {
  Aabb box;
  const Eigen::Vector3d axis = axes.col(2) * halfLength_;
  // Extent of a disc of radius r with normal n along world axis a: r * sqrt(1 - n_a^2).
  Eigen::Vector3d ext;
  for (int a = 0; a < 3; ++a) {
    const double na = axes.col(2)[a];
    ext[a] = radius_ * std::sqrt(std::max(0.0, 1.0 - na * na));
  }
  box.extend(origin + axis + ext);
  box.extend(origin + axis - ext);
  box.extend(origin - axis + ext);
  box.extend(origin - axis - ext);
  return box;
}

Ellipsoid::Ellipsoid(const Eigen::Vector3d& centre, const Eigen::Matrix3d& frame,
                     const Eigen::Vector3d& radii)
    : radii_(radii) {
  origin = centre;
  axes = frame;
}

bool Ellipsoid::intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const {
  // Scale to the unit sphere; t is preserved by the affine map.
  const Eigen::Vector3d o = toLocal(ray.origin).cwiseQuotient(radii_);
  const Eigen::Vector3d d = (axes.transpose() * ray.direction).cwiseQuotient(radii_);
  const double a = d.squaredNorm();
  const double b = o.dot(d);
  const double c = o.squaredNorm() - 1.0;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  for (double t : {(-b - s) / a, (-b + s) / a}) {
    if (t <= tMin || t >= tMax) continue;
    const Eigen::Vector3d p = o + t * d;  // on the unit sphere
    // Normal of the ellipsoid: gradient of sum (x_i / r_i)^2.
    hit.t = t;
    hit.normal = (axes * p.cwiseQuotient(radii_)).normalized();
    return true;
  }
  return false;
}

Aabb Ellipsoid::bounds() const {
  Aabb box;
  Eigen::Vector3d ext;
  for (int a = 0; a < 3; ++a) {
    // Half extent along world axis a: sqrt(sum_j (R_aj r_j)^2).
    ext[a] = std::sqrt((axes.row(a).transpose().cwiseProduct(radii_)).squaredNorm());
  }
  box.extend(origin + ext);
  box.extend(origin - ext);
  return box;
}

std::unique_ptr<ConvexPolyhedron> makeBox(const Eigen::Vector3d& centre,
                                          const Eigen::Matrix3d& axes,
                                          const Eigen::Vector3d& halfExtents) {
  std::vector<Eigen::Vector4d> planes;
  std::vector<Eigen::Vector3d> vertices;
  for (int a = 0; a < 3; ++a) {
    for (double s : {-1.0, 1.0}) {
      const Eigen::Vector3d n = s * axes.col(a);
      planes.emplace_back(n.x(), n.y(), n.z(), n.dot(centre) + halfExtents[a]);
    }
  }
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    vertices.push_back(centre + axes * s.cwiseProduct(halfExtents));
  }
  auto box = std::make_unique<ConvexPolyhedron>(std::move(planes), std::move(vertices));
  box->origin = centre;
  box->axes = axes;
  return box;
}

std::unique_ptr<ConvexPolyhedron> makePrism(const Eigen::Vector3d& baseCentre,
                                            const Eigen::Matrix3d& axes, double halfWidth,
                                            double height, double halfLength) {
  const Eigen::Vector3d x = axes.col(0), y = axes.col(1), z = axes.col(2);
  std::vector<Eigen::Vector4d> planes;
  auto addPlane = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& through) {
    const Eigen::Vector3d u = n.normalized();
    planes.emplace_back(u.x(), u.y(), u.z(), u.dot(through));
  };
  addPlane(-z, baseCentre);                                        // base
  addPlane(y, baseCentre + halfLength * y);                        // end caps
  addPlane(-y, baseCentre - halfLength * y);
  const Eigen::Vector3d apex = baseCentre + height * z;
  addPlane(height * x + halfWidth * z, apex);  // right facet
  addPlane(-height * x + halfWidth * z, apex);  // left facet
  std::vector<Eigen::Vector3d> vertices;
  for (double s : {-1.0, 1.0}) {
    const Eigen::Vector3d c = baseCentre + s * halfLength * y;
    vertices.push_back(c + halfWidth * x);
    vertices.push_back(c - halfWidth * x);
    vertices.push_back(c + height * z);
  }
  auto prism = std::make_unique<ConvexPolyhedron>(std::move(planes), std::move(vertices));
  prism->origin = baseCentre;
  prism->axes = axes;
  return prism;
}

}  // namespace vigil::sim
