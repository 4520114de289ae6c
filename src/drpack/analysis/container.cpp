#include "drpack/analysis/container.hpp"

#include <array>

namespace drpack {

double ContainerShape::cross_section(const Container& c) const { return c.lx * c.ly; }

namespace {
// Every shape drpack knows, by name: the list a new container joins.
std::array<const ContainerShape*, 3> known_shapes() {
  return {&box_shape(), &cylinder_shape(), &periodic_shape()};
}
}  // namespace

const ContainerShape* find_container_shape(std::string_view name) {
  for (const ContainerShape* s : known_shapes())
    if (name == s->name()) return s;
  return nullptr;
}

std::vector<std::string_view> container_shape_names() {
  std::vector<std::string_view> names;
  for (const ContainerShape* s : known_shapes()) names.emplace_back(s->name());
  return names;
}

}  // namespace drpack
