#pragma once
// The benchmark scenes, built with the C++ shape library so the benchmarks do not
// depend on the language. Each matches a workload script beside it (bench/*.imp).

#include <string>

#include "field/shape.hpp"

namespace imp::bench {

struct Scene {
    std::string name;
    Shape shape;
    Bounds box;   // where to mesh it
};

// two_spheres.imp: sphere(1).move(-0.5, 0, 0) | sphere(1).move(0.5, 0, 0) in [-2, 2]^3.
Scene two_spheres();
// pierced_part.imp: (sphere(1) & box(1.5)) minus three orthogonal cylinder(0.5), in
// [-1, 1]^3 (the part spans [-0.75, 0.75]^3).
Scene pierced_part();
// gyroid_sphere.imp: sphere(3) & the gyroid level set of period pi, in [-5, 5]^3.
Scene gyroid_sphere();
// blended_slab.imp: smooth_union(box([4, 4, 1]).move(0, 0, 0.5), sphere(2).move(2, 2, 0),
// 0.125) in [-5, 5]^3.
Scene blended_slab();

}  // namespace imp::bench
