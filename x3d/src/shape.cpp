#include "stride/x3d/shape.hpp"

#include <cmath>
#include <glm/geometric.hpp>

namespace stride::x3d {

Shape box_between(glm::dvec3 low, glm::dvec3 high, glm::dvec3 colour) {
  Shape s;
  s.kind = Shape::Kind::box;
  s.translation = (low + high) * 0.5;
  s.size = high - low;
  s.colour = colour;
  return s;
}

Shape sphere_at(glm::dvec3 centre, double radius, glm::dvec3 colour) {
  Shape s;
  s.kind = Shape::Kind::sphere;
  s.translation = centre;
  s.radius = radius;
  s.colour = colour;
  return s;
}

Shape cylinder_between(glm::dvec3 a, glm::dvec3 b, double radius, glm::dvec3 colour) {
  Shape s;
  s.kind = Shape::Kind::cylinder;
  s.translation = (a + b) * 0.5;
  const glm::dvec3 d = b - a;
  s.height = glm::length(d);
  s.radius = radius;
  s.colour = colour;
  // The turn that takes the cylinder's own axis (+Y) onto a -> b.
  const glm::dvec3 up{0, 1, 0};
  const glm::dvec3 dir = d / s.height;
  const glm::dvec3 axis = glm::cross(up, dir);
  const double sine = glm::length(axis);
  if (sine > 1e-12) {
    s.axis = axis / sine;
    s.angle = std::atan2(sine, glm::dot(up, dir));
  } else if (glm::dot(up, dir) < 0) {
    s.axis = {1, 0, 0};
    s.angle = std::acos(-1.0);
  }
  return s;
}

}  // namespace stride::x3d
