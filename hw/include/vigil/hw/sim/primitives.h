#pragma once
// Solid primitives of the simulated station's ray caster: convex polyhedra (boxes, prisms,
// slabs), finite cylinders with caps and ellipsoids. World frame, metres. Every primitive
// has a local frame (origin, axes) so that its procedural texture moves with it.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "vigil/hw/sim/material.h"

namespace vigil::sim {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
};

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
  void extend(const Eigen::Vector3d& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); }
  void extend(const Aabb& b) { lo = lo.cwiseMin(b.lo), hi = hi.cwiseMax(b.hi); }
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  // Entry/exit parameters of the ray through the box, clipped to [tMin, tMax].
  bool intersect(const Ray& ray, const Eigen::Vector3d& invDir, double tMin, double tMax) const;
};

struct Hit {
  double t = 0.0;
  Eigen::Vector3d normal;  // world, unit, pointing out of the solid
  int primitive = -1;
};

class Primitive {
 public:
  virtual ~Primitive() = default;
  // Nearest intersection with t in (tMin, tMax); fills hit.t and hit.normal.
  virtual bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const = 0;
  virtual Aabb bounds() const = 0;

  // Local frame: local = axes^T (world - origin).
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Material material;
  int objectId = 0;  // ground-truth mask id (0 = nothing)

  Eigen::Vector3d toLocal(const Eigen::Vector3d& world) const {
    return axes.transpose() * (world - origin);
  }
};

// Intersection of half-spaces n_i · x <= d_i (n_i unit). Vertices give the bounds.
class ConvexPolyhedron : public Primitive {
 public:
  ConvexPolyhedron(std::vector<Eigen::Vector4d> planes, std::vector<Eigen::Vector3d> vertices);
  bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const override;
  Aabb bounds() const override { return bounds_; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }

 private:
  std::vector<Eigen::Vector4d> planes_;  // (n, d)
  std::vector<Eigen::Vector3d> vertices_;
  Aabb bounds_;
};

// Finite solid cylinder: axis through origin along axes.col(2), half-length halfLength.
class Cylinder : public Primitive {
 public:
  Cylinder(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes, double radius,
           double halfLength);
  bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const override;
  Aabb bounds() const override;
  double radius() const { return radius_; }
  double halfLength() const { return halfLength_; }

 private:
  double radius_, halfLength_;
};

// Ellipsoid with semi-axes radii along axes' columns.
class Ellipsoid : public Primitive {
 public:
  Ellipsoid(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
            const Eigen::Vector3d& radii);
  bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit) const override;
  Aabb bounds() const override;

 private:
  Eigen::Vector3d radii_;
};

class Sphere : public Ellipsoid {
 public:
  Sphere(const Eigen::Vector3d& centre, double radius)
      : Ellipsoid(centre, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(radius)) {}
};

// Builders. axes columns are the local x, y, z unit vectors (a rotation).
// Box with half extents along the local axes.
std::unique_ptr<ConvexPolyhedron> makeBox(const Eigen::Vector3d& centre,
                                          const Eigen::Matrix3d& axes,
                                          const Eigen::Vector3d& halfExtents);
// Triangular prism resting on its base: base of half-width halfWidth across local x, apex
// height `height` along local z (height == halfWidth gives two 45° facets), half-length
// along local y. centre is the middle of the base.
std::unique_ptr<ConvexPolyhedron> makePrism(const Eigen::Vector3d& baseCentre,
                                            const Eigen::Matrix3d& axes, double halfWidth,
                                            double height, double halfLength);

}  // namespace vigil::sim
