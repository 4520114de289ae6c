#pragma once
// The container a specimen is prepared in, as a value: its bounding box and its shape, a small
// interface that answers what the rest of drpack asks of a container (where spheres may be
// placed, its side walls, its core, its periodic images, the region near its walls). drpack has
// the paper's box, a cylindrical mould (a triaxial specimen's) and a laterally periodic cell (no
// side walls: a specimen cut from an unbounded layer), one file each under containers/; all stand
// on the floor z = 0 and are closed at z = lz by a lid, later the platen. A new container is a new
// file there and a line in container.cpp's list of shapes (docs/architecture.md).
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "drpack/analysis/region_volume.hpp"
#include "drpack/core/periodic_cell.hpp"
#include "drpack/core/units.hpp"

namespace drpack {

struct Container;

// A side wall as geometry, for the specimen's walls and the peers' decks: the plane
// normal . x = offset (normal into the container), or the vertical cylinder of `radius` about
// `axis`, the container inside it.
struct SideWall {
  const char* name = "";
  bool cylinder = false;
  Vec3 normal{};
  double offset = 0.0;
  Vec3 axis{};
  double radius = 0.0;
  double area = 0.0;  // over the container's height, m2
};

// The volume of the region at least a distance d from the side walls, and the spheres' solid in it.
struct InnerRegion {
  double volume = 0.0, solid = 0.0;
};

class ContainerShape {
 public:
  virtual ~ContainerShape() = default;
  virtual const char* name() const = 0;  // container.shape in the case file
  // Sized by container.diameter (lx = ly) rather than container.x and container.y.
  virtual bool round() const { return false; }
  // The horizontal area inside the side walls, m2.
  virtual double cross_section(const Container& c) const;
  // Distance from a point to the nearest side wall (negative outside; infinite without walls).
  virtual double side_gap(const Container& c, const Vec3& x) const = 0;
  // How far sideways a sphere centred at x may reach and stay whole in the container: its walls,
  // or a periodic cell's faces (its images reach one d_max beyond them).
  virtual double sideways_room(const Container& c, const Vec3& x) const { return side_gap(c, x); }
  // The largest box between heights z_lo and z_hi that keeps `margin` from the side walls (the
  // core is a box, so that its volumes stay exact). Empty (hi < lo) when the margin leaves nothing.
  virtual Box3 inset(const Container& c, double margin, double z_lo, double z_hi) const = 0;
  virtual std::vector<SideWall> side_walls(const Container& c) const = 0;
  virtual PeriodicCell periodic_cell(const Container&) const { return {}; }
  // How near the bounding box's lateral faces a sphere of radius r may be placed (a periodic
  // cell's spheres may sit across them: their part beyond is their image's).
  virtual double placement_margin(double r) const { return r; }
  // For the porosity against the distance from the side walls: the farthest distance, and the
  // region at least d from them between z_lo and z_hi.
  virtual double deepest_wall_distance(const Container& c) const = 0;
  virtual InnerRegion inner_region(const Container& c, double d, double z_lo, double z_hi,
                                   std::span<const Vec3> positions, std::span<const double> radii) const = 0;
  virtual const char* core_words() const = 0;  // what the core is, for the summary
};

const ContainerShape& box_shape();
const ContainerShape& cylinder_shape();
const ContainerShape& periodic_shape();
// The one place a shape's name is looked up; nullptr for an unknown name.
const ContainerShape* find_container_shape(std::string_view name);
// The names, as the case file's container.shape takes them.
std::vector<std::string_view> container_shape_names();

struct Container {
  double lx = 0.1, ly = 0.1, lz = 0.3;  // m: the bounding box (a round container's lx = ly = diameter)
  const ContainerShape* shape = &box_shape();

  const char* shape_name() const { return shape->name(); }
  bool has_side_walls() const { return !side_walls().empty(); }
  PeriodicCell periodic_cell() const { return shape->periodic_cell(*this); }
  double radius() const { return 0.5 * lx; }               // a round container's
  Vec3 axis() const { return {0.5 * lx, 0.5 * ly, 0.0}; }  // the vertical axis through the centre
  double cross_section() const { return shape->cross_section(*this); }
  double side_gap(const Vec3& x) const { return shape->side_gap(*this, x); }
  double sideways_room(const Vec3& x) const { return shape->sideways_room(*this, x); }
  Box3 inset(double margin, double z_lo, double z_hi) const {
    return shape->inset(*this, margin, z_lo, z_hi);
  }
  std::vector<SideWall> side_walls() const { return shape->side_walls(*this); }
};

}  // namespace drpack
