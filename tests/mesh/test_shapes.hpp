#pragma once
// Fields for the mesh tests, built straight on the expression graph: a graph and the
// tape compiled from it, kept together so evaluators can refer to the tape.

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "field/graph.hpp"
#include "tape/tape.hpp"

namespace imp::test {

struct Field {
    std::shared_ptr<Graph> graph = std::make_shared<Graph>();
    NodeId root = kNoNode;
    Tape tape;

    void compile() { tape = Tape::compile(*graph, root); }
};

inline NodeId length3(Graph& g, NodeId x, NodeId y, NodeId z) {
    return g.sqrt(g.add(g.add(g.square(x), g.square(y)), g.square(z)));
}

inline NodeId sphere_node(Graph& g, glm::dvec3 c, double r) {
    const NodeId x = g.sub(g.x(), g.constant(c.x));
    const NodeId y = g.sub(g.y(), g.constant(c.y));
    const NodeId z = g.sub(g.z(), g.constant(c.z));
    return g.sub(length3(g, x, y, z), g.constant(r));
}

// max(|x| - h, |y| - h, |z| - h): a cube of half-side h (exact on its faces).
inline NodeId cube_node(Graph& g, double h) {
    const NodeId k = g.constant(h);
    return g.max(g.max(g.sub(g.abs(g.x()), k), g.sub(g.abs(g.y()), k)), g.sub(g.abs(g.z()), k));
}

// An infinite cylinder of radius r around the axis `axis` (0, 1, 2) through the origin.
inline NodeId cylinder_node(Graph& g, int axis, double r) {
    const NodeId u = axis == 0 ? g.y() : g.x();
    const NodeId v = axis == 2 ? g.y() : g.z();
    return g.sub(g.sqrt(g.add(g.square(u), g.square(v))), g.constant(r));
}

inline Field sphere(double r, glm::dvec3 c = glm::dvec3(0.0)) {
    Field f;
    f.root = sphere_node(*f.graph, c, r);
    f.compile();
    return f;
}

// Around the z axis: ring radius R, tube radius r.
inline Field torus(double R, double r) {
    Field f;
    Graph& g = *f.graph;
    const NodeId ring = g.sub(g.sqrt(g.add(g.square(g.x()), g.square(g.y()))), g.constant(R));
    f.root = g.sub(g.sqrt(g.add(g.square(ring), g.square(g.z()))), g.constant(r));
    f.compile();
    return f;
}

inline Field cube(double half) {
    Field f;
    f.root = cube_node(*f.graph, half);
    f.compile();
    return f;
}

// A cube pierced by three orthogonal cylindrical holes: genus 5, Euler characteristic -8.
inline Field pierced_cube(double half, double hole) {
    Field f;
    Graph& g = *f.graph;
    const NodeId holes = g.min(g.min(cylinder_node(g, 0, hole), cylinder_node(g, 1, hole)),
                               cylinder_node(g, 2, hole));
    f.root = g.max(cube_node(g, half), g.neg(holes));
    f.compile();
    return f;
}

enum class Csg { Union, Intersection, Difference };

// Two unit spheres whose centres lie 1.2 apart along x.
inline Field two_spheres(Csg op) {
    Field f;
    Graph& g = *f.graph;
    const NodeId a = sphere_node(g, {-0.6, 0.0, 0.0}, 1.0);
    const NodeId b = sphere_node(g, {0.6, 0.0, 0.0}, 1.0);
    f.root = op == Csg::Union ? g.min(a, b) : op == Csg::Intersection ? g.max(a, b) : g.max(a, g.neg(b));
    f.compile();
    return f;
}

// x^2/a^2 + y^2/b^2 + z^2/c^2 - 1: not a distance field, so refinement has work to do.
inline Field ellipsoid(double a, double b, double c) {
    Field f;
    Graph& g = *f.graph;
    const NodeId sx = g.square(g.div(g.x(), g.constant(a)));
    const NodeId sy = g.square(g.div(g.y(), g.constant(b)));
    const NodeId sz = g.square(g.div(g.z(), g.constant(c)));
    f.root = g.sub(g.add(g.add(sx, sy), sz), g.constant(1.0));
    f.compile();
    return f;
}

struct Ball {
    glm::dvec3 centre;
    double radius;
};

// The union of the balls, in order (a chain of min).
inline Field union_of(const std::vector<Ball>& balls) {
    Field f;
    Graph& g = *f.graph;
    for (const Ball& b : balls) {
        const NodeId s = sphere_node(g, b.centre, b.radius);
        f.root = f.root == kNoNode ? s : g.min(f.root, s);
    }
    f.compile();
    return f;
}

// The union of `count` spheres with pseudo-random centres in [-0.9, 0.9]^3 and radii
// in [0.05, 0.15]: many tangles, near-touches and thin necks, and a long tape.
inline Field sphere_cloud(int count, unsigned seed) {
    auto next = [&seed] {
        seed = seed * 1103515245u + 12345u;
        return double(seed >> 8 & 0xffff) / 65535.0;
    };
    std::vector<Ball> balls;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 c(next() * 1.8 - 0.9, next() * 1.8 - 0.9, next() * 1.8 - 0.9);
        balls.push_back({c, 0.05 + 0.1 * next()});
    }
    return union_of(balls);
}

}  // namespace imp::test
