#pragma once
// Curvature on creases and at singular points (docs/curvature.md, "Creases and
// singular points").
//
// A crease: at p some min, max or abs of the field is tied (its branches agree within
// crease_tolerance(p): branch_ties.hpp), and the branches' surfaces through p have two
// or more normals there, more than kCreaseAngle apart: an edge (two normals) or a
// corner (three or more), such as a box's, or the rim where a cylinder is subtracted
// from a box. The surface has no single curvature there. The point takes all four
// curvatures of its sharpest side: of the branches' surfaces (sides) with defined
// curvature, the one whose larger principal curvature in magnitude, max(|k1|, |k2|),
// is largest; the first in the search's order (the field's own branches first) among
// equally sharp ones. A side curved on a radius within the tolerance is the crease
// itself, rounded below what the tolerance tells apart (a box distance just outside
// its corner), and is no side; neither, at a mesh vertex, is one the mesh cannot
// resolve (below). Ties whose sides share one normal (a capsule's seam, where only the
// curvature jumps) are no crease: such a point keeps the field's own curvature.
//
// A singular mesh vertex (mesh vertices only, where a cell size is known): its
// curvature is undefined (the gradient vanishes) or beyond what the mesh resolves,
// max(|k1|, |k2|) cell > kResolvedCurvature, a radius of curvature under a hundredth
// of a cell (a cone's apex: H grows as 1 / distance).
// Its curvatures are scaled down by one factor s to the resolution, max |k| =
// kResolvedCurvature / cell: H, k1 and k2 by s, K by s^2, so signs and the ratio of the
// principal curvatures stay; undefined ones stay undefined (files write 0).

#include <optional>

#include <glm/glm.hpp>

#include "query/curvature.hpp"
#include "query/surface_feature.hpp"
#include "tape/evaluators.hpp"

namespace imp {

// Relative tolerance of a tie: about eight units in the last place of a float
// coordinate, so that a vertex stored in float on an edge is still on it.
inline constexpr double kCreaseTolerance = 1e-6;
// Normals closer than this (radians) are one side's.
inline constexpr double kCreaseAngle = 1e-3;
// The sharpest curvature a mesh of cell size h resolves is this / h.
inline constexpr double kResolvedCurvature = 100.0;
// The flattest curvature a mesh of cell size h tells from none is this / h (a radius of
// ten million cells): where both principal curvatures are below it, they are rounding
// (a turned box's faces hold some) and the point is flat.
inline constexpr double kFlatCurvature = 1e-7;

// How near a tie a point counts as on it, as a distance: kCreaseTolerance
// max(|p|_inf, cell), with cell the mesh's cell size (0 for a point query).
double crease_tolerance(glm::dvec3 p, double cell = 0.0);

struct Crease {
    SurfaceFeature feature = SurfaceFeature::edge;   // edge or corner
    Curvatures sharpest;                            // its sharpest side's, feature set
};

// The crease p lies on, if any, after eval.eval(p, crease_tolerance(p, cell)) (eval's
// tape being the field's around p); cell > 0 also leaves out sides the mesh cannot
// resolve. Costs nothing more where nothing is tied.
std::optional<Crease> crease_after(BranchJetEvaluator& eval, glm::dvec3 p, double cell = 0.0);

// A cheaper first look, from gradients alone (BranchJetEvaluator::side_gradients):
// false where every side at p has its normal within kCreaseAngle / 2 of the first
// one's, so that crease_after could find no crease there; true where it may. Afterwards
// `eval` needs eval(p, ...) again before crease_after.
bool may_lie_on_crease(BranchJetEvaluator& eval, glm::dvec3 p, double cell = 0.0);

// max(|k1|, |k2|).
double sharpness(const Curvatures& c);

// Whether a mesh of cell size `cell` cannot resolve curvatures c.
bool unresolved(const Curvatures& c, double cell);

// Whether the curvatures of a jet are certainly resolved, from a bound that needs
// neither K nor a square root: max |k| <= |Hessian|_F / |grad|. False where it cannot
// tell (and where the jet defines no curvature).
bool surely_resolved(const Jet& jet, double cell);

// c scaled down to what a mesh of cell size `cell` resolves, as above; c itself where
// it is resolved.
Curvatures resolved(const Curvatures& c, double cell);

// c as 0 where a mesh of cell size `cell` cannot tell either principal curvature from
// 0; c itself, bit for bit, elsewhere.
Curvatures flattened(const Curvatures& c, double cell);
// Whether a value of curvature `kind` may be of such a flat point.
bool may_be_flat(double value, CurvatureKind kind, double cell);

}  // namespace imp
