#pragma once
// 2D profiles: regions of the xy plane, given by a field of x and y alone (f < 0
// inside). A profile is held as the shape it sweeps along z (a prism without end), so
// every operation on shapes that leaves z alone works on profiles unchanged: CSG,
// blends, offsets, turns about z, repeats. Profiles become solids by extrude or
// revolve.
//
//   extrude(p, h)  the prism between z = 0 and z = h; optionally turned by `twist`
//                  degrees and scaled by `scale` (about the z axis) at the top,
//                  both growing linearly with z
//   revolve(p)     p's half x >= 0 turned about the z axis: p's x becomes the
//                  distance from the axis and its y the height z
//
// circle, rect, rounded_rect and polygon are exact signed distances, and extrude
// and revolve keep them so (revolve where p lies in x > 0 or is symmetric about
// x = 0: an edge on the axis would read as surface); a twisted or scaled extrusion is
// not a distance.

#include <memory>
#include <span>

#include <glm/glm.hpp>

#include "field/shape.hpp"

namespace imp {

struct Profile {
    Shape region;   // the field as a shape: independent of z, its box open along z
};

Profile make_circle(std::shared_ptr<Graph> g, double r, glm::dvec2 center = glm::dvec2(0.0));
// Full side lengths.
Profile make_rect(std::shared_ptr<Graph> g, glm::dvec2 size, glm::dvec2 center = glm::dvec2(0.0));
// The same outer size, corners rounded with `radius` (0 up to half the shorter side).
Profile make_rounded_rect(std::shared_ptr<Graph> g, glm::dvec2 size, double radius,
                          glm::dvec2 center = glm::dvec2(0.0));
// Any simple polygon (at least 3 points, either orientation, no edge crossing or
// touching another, no zero-length edge); a last point equal to the first is dropped.
// The field is the exact signed distance: the distance to the nearest edge, negative
// inside (where the polygon's trapezoids, see profiles.cpp, hold the point).
Profile make_polygon(std::shared_ptr<Graph> g, std::span<const glm::dvec2> points);

// At most this many points (the check that no edges cross takes their square).
inline constexpr std::size_t kMaxPolygonPoints = 10000;

// height > 0, twist finite (degrees over the height), scale >= 0 (at the top).
Shape extrude_profile(const Profile& p, double height, double twist_degrees = 0.0, double scale = 1.0);
Shape revolve_profile(const Profile& p);

// A shape as a profile: throws ShapeError unless its field is independent of z (a
// turn about any axis but z, say, tilts a profile out of its plane).
Profile profile_from_shape(Shape s);
bool depends_on_z(const Graph& g, NodeId root);

}  // namespace imp
