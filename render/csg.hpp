#pragma once
// Booleans (constructive solid geometry) of any solids, nested: union, intersection and
// difference (the first operand minus all the others), by interval sets along the ray.
//
// Method. For a ray, every leaf operand gives the list of spans of the ray inside it, each
// span's ends carrying the surface hit that bounds it. A leaf's crossings are gathered by
// asking its shape again and again for the nearest hit beyond the last one (tMin = the last
// t, strictly greater, on the same object ray, so the values stay comparable along the ray and
// nothing accumulates; Shape::hitsInOrder gives those hits, from one solve where the shape can).
// Each crossing is entering or leaving by the sign of its geometric
// normal against the ray (the sign survives any affine transform, so it is taken in object
// space), and a winding count over the crossings (entering +1, leaving -1, inside where > 0)
// makes the spans; this also makes a self-overlapping closed mesh (the teapot's spout and
// handle in its body) the union of its shells. The count starts where it never goes negative
// (a ray starting inside a solid meets a leaving crossing first). A Boolean combines its
// operands' span lists pairwise in one sweep ((A - B) - C for a difference), and the result is
// then regularised (below). The operands are intersected as any object is, closed under the
// object ray's own error bound (render/geometry.hpp: a point within it of a flat face or a
// triangle counts as on it), so two operands sharing a face overlap by their bounds and a ray
// along the seam meets one or both, as outside a Boolean. Two t are "the same point" when they differ by no more than the
// sum of their tolerances: a bound on how far each computed t may be from the true one,
// from the hit point's error bound, the rounding of the object ray and of o + t d (csg.cpp).
//
// Robustness.
// - A crossing met twice (two triangles sharing the edge the ray passes through, whose own t
//   differ by an ulp; a quartic root found again from a nearer bracket) has the same
//   orientation as its copy and lies within their joint tolerance: the copy is dropped.
// - A ray through a cube's edge or tangent to a sphere meets the solid in a span no longer than
//   the rounding of its ends: such spans are dropped. A bounded solid's last entering crossing
//   without a leaving one (a tangent ray, an open mesh) opens no span.
// - Spans closer than their ends' tolerance are joined: the seam where two operands of a union
//   meet (one left, the other entered, at t an ulp apart) is no surface. Joining comes before
//   dropping spans of no length, and a leaf's spans are regularised only in the Boolean that
//   combines them: a ray running along a face two operands share has, in each, a span ending on
//   that face at an ill-determined t (its tolerance as long as the span), which alone would be
//   dropped, while the two join into one.
// - Coplanar faces: a difference whose subtracted part shares a face with the first operand
//   (and covers it) removes the face: what is left between the two coincident faces is a span
//   within rounding, dropped; the first surface hit is then the next one (the subtracted
//   part's inner face, or beyond). Faces coincide when their computed t are within tolerance.
//
// Operands that are not solids (decided and documented here):
// - a plane is the half-space z <= 0 of its object space, as POV-Ray's plane;
// - a square is a zero-thickness patch: it contains no point, so it adds nothing to a union
//   and removes nothing in a difference (regularised Booleans drop what has no volume). Its
//   surface never shows in a Boolean.
//
// Union here removes inner surfaces (POV-Ray's `merge`; POV-Ray's `union` keeps them, which
// only shows with transparent operands).
//
// The hit returned is the first span end with 0 < t < tMax: the object whose surface it is (a
// leaf operand, so its material is that operand's) and whether its normal is to be flipped
// (a surface of a subtracted operand, an odd number of times). The normal so oriented is the
// outward normal of the Boolean's surface, so a tracer can tell entering from leaving.
//
// No allocation per ray: span lists live in per-thread scratch buffers that keep their
// capacity from ray to ray (a scene with more crossings than ever before grows them once).

#include "render/geometry.hpp"
#include "render/render_statistics.hpp"
#include "render/scene.hpp"
#include "render/shapes/shape.hpp"

#include <cstdint>
#include <vector>

namespace hillray {

class RayBoxTest;  // render/accel/ray_box.hpp

// How a shape takes part in a Boolean is its kind's SolidKind, and the box of it as a solid
// solidObjectBounds (both render/shapes/shape.hpp).

// The world box of `objectBox` under `worldFromObject`, widened by the rounding of the
// transform (render/float_error.hpp), so a hit computed in object space is never outside it.
// Unbounded boxes are transformed as Transform::applyToBounds does.
Bounds3 conservativeWorldBounds(const Transform& worldFromObject, const Bounds3& objectBox);

// The boundary point of a Boolean a ray meets.
struct CsgHit {
  CsgHit() = default;
  // Spelled out for making one from its parts (clang 14, the sanitizer build's compiler, has no
  // parenthesised initialisation of aggregates).
  CsgHit(const ShapeHit& hit_, const SceneObject* object_, bool flipped_)
      : hit(hit_), object(object_), flipped(flipped_) {}

  ShapeHit hit;                        // in the object space of `object`
  const SceneObject* object = nullptr;  // the leaf operand whose surface it is
  bool flipped = false;                // the Boolean's outward normal is -hit.normal
};

// One span of a ray inside a solid, for tests and diagnostics: t of its ends (-infinity /
// +infinity where the ray is inside from its start / to infinity) and the leaf operands whose
// surfaces they are (null at the infinite ends).
struct CsgSpanEnds {
  double tIn = -infinity;
  double tOut = infinity;
  const SceneObject* objectIn = nullptr;
  const SceneObject* objectOut = nullptr;
};

// A Boolean object compiled for intersection: a flat tree of its nodes with conservative world
// boxes of the solids. Refers to the SceneObject, which must outlive it.
class CsgTree {
 public:
  explicit CsgTree(const SceneObject& boolean);

  // The first boundary point with 0 < t < tMax.
  // Every call of a leaf's Shape::intersect counts as an intersection test of its shape kind
  // in the render statistics (render/render_statistics.hpp), and as a hit when it finds one.
  bool intersect(const Ray& worldRay, double tMax, CsgHit& hit) const;

  // Every span of the ray (t > 0) inside the Boolean, in order.
  std::vector<CsgSpanEnds> spans(const Ray& worldRay) const;

  // A box holding the whole solid (so also its surface); infinite axes possible.
  const Bounds3& bounds() const { return nodes_.front().bounds; }

  struct Scratch;  // per-thread span and hit buffers (csg.cpp)

 private:
  enum class NodeKind : std::uint8_t { solid, halfSpace, patch, boolean };
  struct Node {
    Bounds3 bounds;                     // of the solid, world space, conservative
    const SceneObject* object = nullptr;
    NodeKind kind = NodeKind::solid;
    BooleanOperation operation = BooleanOperation::unionOf;
    // The parent's box lies within this one's, so a ray the parent's box test lets through
    // passes this one's too (RayBoxTest's verdict is monotone in the box: csg.cpp), and it is
    // not asked again: an intersection's operands (its box is their boxes' common part) and a
    // difference's first operand (its box is that operand's).
    bool boxHoldsParents = false;
    std::uint32_t firstChild = 0;       // into children_
    std::uint32_t childCount = 0;
    ShapeKindId statsKind = 0;          // a leaf's shape kind in the render statistics
  };
  std::uint32_t compile(const SceneObject& object);
  void evaluate(std::uint32_t node, const Ray& ray, const RayBoxTest& boxTest,
                Scratch& scratch) const;
  void gatherLeaf(const Node& node, const Ray& ray, Scratch& scratch) const;

  std::vector<Node> nodes_;  // nodes_[0] is the root
  std::vector<std::uint32_t> children_;
};

}  // namespace hillray
