#include "render/csg.hpp"

#include "render/accel/ray_box.hpp"
#include "render/float_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hillray {

Bounds3 conservativeWorldBounds(const Transform& worldFromObject, const Bounds3& objectBox) {
  if (objectBox.empty()) return Bounds3{};
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(objectBox.lower[axis]) || !std::isfinite(objectBox.upper[axis])) {
      return worldFromObject.applyToBounds(objectBox);
    }
  }
  Bounds3 result;
  for (int corner = 0; corner < 8; ++corner) {
    const Point3 p((corner & 1) ? objectBox.upper.x : objectBox.lower.x,
                   (corner & 2) ? objectBox.upper.y : objectBox.lower.y,
                   (corner & 4) ? objectBox.upper.z : objectBox.lower.z);
    Vec3 error;
    const Point3 q = transformPointWithError(worldFromObject.matrix(), p, Vec3(0.0), error);
    // q +- error, each rounded outwards, so the widening itself cannot fall short.
    Point3 lower, upper;
    for (int axis = 0; axis < 3; ++axis) {
      lower[axis] = std::nextafter(q[axis] - error[axis], -infinity);
      upper[axis] = std::nextafter(q[axis] + error[axis], infinity);
    }
    result.include(lower);
    result.include(upper);
  }
  return result;
}

namespace {

// A span end: t, its tolerance (below), the hit it is (index into Scratch::hits; -1 for the
// ends at -infinity and +infinity) and whether the Boolean's outward normal there is -normal.
struct End {
  double t;
  double tolerance;
  std::int32_t hit;
  bool flipped;
};
struct Span {
  End in;
  End out;
};
constexpr End startOfRay{-infinity, 0.0, -1, false};
constexpr End endOfRay{infinity, 0.0, -1, false};

// A crossing of a leaf's surface while it is gathered.
struct Crossing {
  double t;
  double tolerance;
  std::int32_t hit;
  int winding;  // +1 entering, -1 leaving
};

// Tolerance. Two crossings, or two ends of a span, within the sum of their tolerances are
// taken to be at the same point of the ray. A crossing's tolerance bounds how far its t may be
// from the true one along this ray: the projection onto the ray of (a) the hit point's own
// error bound, (b) the object ray's own bound (Ray::originError, directionError: what taking the
// world ray through the inverse transform rounded, Transform::applyInverseToRay; each operand
// sees a slightly different ray), counted twice: once for that rounding, once because the
// operands are intersected closed under it (a point within the bound of a flat face counts as
// on it, render/shapes/cube.cpp: a face's crossing is kept within the interval the closed faces
// chop, which may move it by up to as much again), and (c) a few
// ulps of the coordinates t is computed from, o + t d, which the hit point's bound need not hold
// (a cube's hit is put exactly on its face plane, so its bound across the face is zero, while
// its t is not exact). All three are relative to the magnitudes involved: no fixed epsilon,
// scale-free.
double crossingTolerance(const ShapeHit& hit, const Ray& objectRay) {
  const Vec3& o = objectRay.origin;
  const Vec3& d = objectRay.direction;
  const double t = std::abs(hit.t);
  Vec3 coordinateError;
  for (int axis = 0; axis < 3; ++axis) {
    coordinateError[axis] = hit.pointError[axis] +
                            2.0 * (objectRay.originError[axis] + t * objectRay.directionError[axis]) +
                            gamma(5) * (std::abs(o[axis]) + t * std::abs(d[axis]));
  }
  // Along the ray: the error box's extent in t. Across the surface: the box's extent along
  // the normal, which moves the crossing by that over the cosine of the incidence (a ray
  // grazing a surface has an ill-determined crossing, and gets the tolerance it needs).
  // Magnitudes by clearing the sign bit (std::abs: no branch; glm::abs is x >= 0 ? x : -x,
  // which GCC made a branch on each component's sign, and which differs from it only in
  // the sign it leaves on a zero or a NaN: a zero's sign cannot change a sum that is not zero,
  // nor any comparison made with the tolerance, and a NaN compares false either way).
  const auto magnitudes = [](const Vec3& v) { return Vec3(std::abs(v.x), std::abs(v.y), std::abs(v.z)); };
  const double along = glm::dot(coordinateError, magnitudes(d)) / glm::dot(d, d);
  // Whether the normal has a length: its square's sign decides it as well as the length itself
  // (the square root is monotonic and 0 only at 0; NaN fails both tests), without the root.
  const bool hasNormal = glm::dot(hit.geometricNormal, hit.geometricNormal) > 0.0;
  const double across = glm::dot(coordinateError, magnitudes(hit.geometricNormal)) /
                        std::abs(glm::dot(hit.geometricNormal, d));
  return std::max(along, hasNormal ? across : 0.0);
}

bool sameSpot(const End& a, const End& b) { return b.t - a.t <= a.tolerance + b.tolerance; }

}  // namespace

// How many hits a leaf's Shape::hitsInOrder gives at a time.
constexpr std::size_t leafBatchSize = 8;

// Per-thread buffers; one ray at a time per thread (the tracer never nests intersections).
struct CsgTree::Scratch {
  std::vector<Span> spans;  // a stack of span lists: each evaluation leaves its list on top
  std::vector<Crossing> crossings;
  // The leaves' hits, written in place by Shape::hitsInOrder a batch at a time, and the leaf
  // operand each kept one is of (the entries of hits and objects below hitCount are this
  // ray's). A batch starts where the leaf before kept its last crossing: the span ends name
  // their hits by index, so nothing is copied (each crossing was copied whole, 120 bytes,
  // into a list of its own). The entries are never cleared: past hitCount they hold an
  // earlier ray's hits, and only the first entry of a batch reaches what hitsInOrder writes
  // (its hits are what intersect calls give on one ShapeHit that starts as the first entry),
  // so each batch resets that one as a batch made afresh starts. The shapes that override
  // hitsInOrder (cube, tapered cylinder, tapered tube) write every field of each hit they
  // report (storeShapeHit); an override that wrote part of a ShapeHit would leave another
  // ray's fields in the rest. (ShapeContractTest.HitsInOrderDoNotDependOnTheEntriesPastTheFirst
  // holds them to it.)
  std::vector<ShapeHit> hits;
  std::vector<const SceneObject*> objects;
  std::size_t hitCount = 0;

  // Room for a batch at hitCount; the batch's first entry.
  ShapeHit* batchAtEnd() {
    if (hits.size() < hitCount + leafBatchSize) [[unlikely]] grow();
    return hits.data() + hitCount;
  }
  [[gnu::noinline]] void grow() {
    hits.resize(std::max(hitCount + leafBatchSize, 2 * hits.size()));
    objects.resize(hits.size());
  }
};

namespace {

// A list of spans regularised as it is made (the spans arriving in order): spans with no gap
// are joined, then spans of no length dropped. Joining first: two operands of a union that
// share a face, seen by a ray running along it, each give a span with one end on the shared
// face whose t is ill-determined (the ray grazes it, so its tolerance is long); each alone
// could be of no length, but they join into one span that is not (docs/robustness.md,
// "Shared faces"). A span joins the one made of those before it when its start is the same
// spot as that one's end; so the joined span is whole when the next span does not join it,
// and is kept then if it has a length: the two passes over a finished list (join all, then
// drop) in one.
class RegularisedList {
 public:
  explicit RegularisedList(std::vector<Span>& spans) : spans_(spans) {}
  void add(const Span& span) {
    if (open_ && sameSpot(joined_.out, span.in)) {
      joined_.out = span.out;
      return;
    }
    flush();
    joined_ = span;
    open_ = true;
  }
  // After the last span.
  void finish() { flush(); }

 private:
  void flush() {
    if (open_ && !sameSpot(joined_.in, joined_.out)) spans_.push_back(joined_);
  }
  std::vector<Span>& spans_;
  Span joined_{startOfRay, endOfRay};
  bool open_ = false;
};

// Regularise the list spans[first, end) in place, as RegularisedList makes one.
void regularise(std::vector<Span>& spans, std::size_t first) {
  std::size_t kept = first;
  for (std::size_t i = first; i < spans.size(); ++i) {
    const Span span = spans[i];
    if (kept > first && sameSpot(spans[kept - 1].out, span.in)) {
      spans[kept - 1].out = span.out;
      continue;
    }
    spans[kept++] = span;
  }
  spans.resize(kept);
  kept = first;
  for (std::size_t i = first; i < spans.size(); ++i) {
    if (!sameSpot(spans[i].in, spans[i].out)) spans[kept++] = spans[i];
  }
  spans.resize(kept);
}

template <BooleanOperation operation>
bool combine(bool inA, bool inB) {
  if constexpr (operation == BooleanOperation::unionOf) return inA || inB;
  if constexpr (operation == BooleanOperation::intersectionOf) return inA && inB;
  if constexpr (operation == BooleanOperation::differenceOf) return inA && !inB;
}

// The ends of a list in order: in0, out0, in1, out1, ...
const End& endAt(const Span* list, std::size_t index) {
  const Span& span = list[index / 2];
  return index % 2 == 0 ? span.in : span.out;
}

// `operation` of the lists [aFirst, aEnd) and [bFirst, bEnd) of `spans`, each span in order
// given to output(span) (which may append to `spans`: the lists are read by index).
template <BooleanOperation operation, class Output>
void combineLists(const std::vector<Span>& spans, std::size_t aFirst, std::size_t aEnd, std::size_t bFirst,
                  std::size_t bEnd, Output&& output) {
  const std::size_t aEnds = 2 * (aEnd - aFirst);
  const std::size_t bEnds = 2 * (bEnd - bFirst);
  // Ends at -infinity are passed before the sweep; ends at +infinity are never reached.
  std::size_t ia = 0, ib = 0;
  bool inA = false, inB = false;
  if (aEnds > 0 && spans[aFirst].in.t == -infinity) { inA = true; ia = 1; }
  if (bEnds > 0 && spans[bFirst].in.t == -infinity) { inB = true; ib = 1; }
  bool inside = combine<operation>(inA, inB);
  End open = startOfRay;
  constexpr bool subtracting = operation == BooleanOperation::differenceOf;
  for (;;) {
    // Read afresh each time round: output may have moved the list.
    const Span* a = spans.data() + aFirst;
    const Span* b = spans.data() + bFirst;
    const double tA = ia < aEnds ? endAt(a, ia).t : infinity;
    const double tB = ib < bEnds ? endAt(b, ib).t : infinity;
    const double t = std::min(tA, tB);
    if (t == infinity) break;
    const bool stepA = tA == t;
    const bool stepB = tB == t;
    const bool nextA = stepA ? !inA : inA;
    const bool nextB = stepB ? !inB : inB;
    const bool nextInside = combine<operation>(nextA, nextB);
    if (nextInside != inside) {
      // Union and intersection rise with both operands, a difference with A and against B: an
      // operand that stepped the way the result did exists; its surface is the Boolean's.
      End end;
      if (stepA && nextA == nextInside) {
        end = endAt(a, ia);
      } else {
        end = endAt(b, ib);
        if (subtracting) end.flipped = !end.flipped;
      }
      if (nextInside) {
        open = end;
      } else {
        output(Span{open, end});
      }
    }
    inside = nextInside;
    inA = nextA;
    inB = nextB;
    if (stepA) ++ia;
    if (stepB) ++ib;
  }
  if (inside) output(Span{open, endOfRay});
}

// combineLists with the node's operation, the result appended to `spans`, regularised as it is
// made (RegularisedList) where `regularised`.
void appendCombined(BooleanOperation operation, bool regularised, std::vector<Span>& spans,
                    std::size_t aFirst, std::size_t aEnd, std::size_t bFirst, std::size_t bEnd) {
  const auto run = [&](auto&& output) {
    switch (operation) {
      case BooleanOperation::unionOf:
        combineLists<BooleanOperation::unionOf>(spans, aFirst, aEnd, bFirst, bEnd, output);
        break;
      case BooleanOperation::intersectionOf:
        combineLists<BooleanOperation::intersectionOf>(spans, aFirst, aEnd, bFirst, bEnd, output);
        break;
      case BooleanOperation::differenceOf:
        combineLists<BooleanOperation::differenceOf>(spans, aFirst, aEnd, bFirst, bEnd, output);
        break;
    }
  };
  if (regularised) {
    RegularisedList list(spans);
    run([&](const Span& span) { list.add(span); });
    list.finish();
  } else {
    run([&](const Span& span) { spans.push_back(span); });
  }
}

}  // namespace

CsgTree::CsgTree(const SceneObject& boolean) {
  if (!boolean.isBoolean()) throw std::invalid_argument("CsgTree: not a Boolean object");
  compile(boolean);
}

std::uint32_t CsgTree::compile(const SceneObject& object) {
  const auto index = std::uint32_t(nodes_.size());
  nodes_.emplace_back();
  nodes_[index].object = &object;
  if (!object.isBoolean()) {
    switch (solidKindOf(*object.shape)) {
      case SolidKind::solid: nodes_[index].kind = NodeKind::solid; break;
      case SolidKind::halfSpace: nodes_[index].kind = NodeKind::halfSpace; break;
      case SolidKind::patch: nodes_[index].kind = NodeKind::patch; break;
    }
    nodes_[index].statsKind = shapeKindId(object.shape->kind());
    nodes_[index].bounds =
        conservativeWorldBounds(object.worldFromObject, solidObjectBounds(*object.shape));
    return index;
  }
  std::vector<std::uint32_t> children;
  children.reserve(object.operands.size());
  for (const SceneObject& operand : object.operands) children.push_back(compile(operand));
  Node& node = nodes_[index];
  node.kind = NodeKind::boolean;
  node.operation = *object.operation;
  node.firstChild = std::uint32_t(children_.size());
  node.childCount = std::uint32_t(children.size());
  children_.insert(children_.end(), children.begin(), children.end());
  Bounds3 bounds;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Bounds3& child = nodes_[children[i]].bounds;
    if (node.operation == BooleanOperation::unionOf || i == 0) {
      bounds.include(child);
    } else if (node.operation == BooleanOperation::intersectionOf) {
      bounds.lower = glm::max(bounds.lower, child.lower);
      bounds.upper = glm::min(bounds.upper, child.upper);
    }
  }
  if (bounds.empty()) bounds = Bounds3{};
  node.bounds = bounds;
  for (const std::uint32_t child : children) {
    const Bounds3& box = nodes_[child].bounds;
    nodes_[child].boxHoldsParents = !bounds.empty() && !box.empty() &&
                                    glm::all(glm::lessThanEqual(box.lower, bounds.lower)) &&
                                    glm::all(glm::greaterThanEqual(box.upper, bounds.upper));
  }
  return index;
}

void CsgTree::gatherLeaf(const Node& node, const Ray& ray, Scratch& scratch) const {
  const SceneObject& object = *node.object;
  const Shape& shape = *object.shape;
  // With its error bound: the operand's faces are closed under it (csg.hpp).
  const Ray objectRay = object.worldFromObject.applyInverseToRay(ray);
  scratch.crossings.clear();
  // The shape's hits one after another, each strictly beyond the one before on the same ray
  // (Shape::hitsInOrder: what asking intersect from each hit's t gives), a batch at a time,
  // in place in the scratch's hits (Scratch::hits).
  constexpr std::size_t batchSize = leafBatchSize;
  ShapeHit* batch = scratch.batchAtEnd();
  batch[0] = ShapeHit{};  // as a batch made afresh starts
  double tMin = 0.0;
  // The winding count's lowest point along the ray, counted as the crossings are kept.
  int depth = 0, lowest = 0;
  for (;;) {
    const std::size_t base = scratch.hitCount;
    const std::size_t found = shape.hitsInOrder(objectRay, tMin, std::span<ShapeHit>(batch, batchSize));
    // As many intersection tests as intersect() calls would be: one per hit, and the one that
    // finds none after a batch that is not full.
    for (std::size_t i = 0; i < found; ++i) {
      countIntersectionTest(node.statsKind);
      countIntersectionHit(node.statsKind);
    }
    if (found < batchSize) countIntersectionTest(node.statsKind);
    std::size_t keptEnd = base;  // past the last hit kept as a crossing
    for (std::size_t i = 0; i < found; ++i) {
      const ShapeHit& hit = batch[i];
      const double facing = glm::dot(hit.geometricNormal, objectRay.direction);
      if (!(facing != 0.0)) continue;  // running in the surface: no crossing
      const int winding = facing < 0.0 ? +1 : -1;
      const double tolerance = crossingTolerance(hit, objectRay);
      // At the origin, within rounding: a ray spawned off the Boolean's surface where two
      // operands' surfaces meet (an edge of the Boolean) starts past both of them, not only
      // past the one it was spawned from, so this crossing is behind it.
      if (hit.t <= tolerance) continue;
      if (!scratch.crossings.empty()) {
        const Crossing& last = scratch.crossings.back();
        if (last.winding == winding && hit.t - last.t <= last.tolerance + tolerance) continue;
      }
      scratch.crossings.push_back(Crossing{hit.t, tolerance, std::int32_t(base + i), winding});
      scratch.objects[base + i] = &object;
      keptEnd = base + i + 1;
      depth += winding;
      lowest = std::min(lowest, depth);
    }
    // The next batch (or the next leaf's) starts past the hits kept: the others are not read.
    scratch.hitCount = keptEnd;
    if (found < batchSize) break;
    // Strictly beyond the last one next time, on the same ray, from a batch that starts as it.
    const ShapeHit last = batch[batchSize - 1];
    tMin = last.t;
    batch = scratch.batchAtEnd();
    batch[0] = last;
  }

  // The winding count starts where it never goes negative along the ray.
  depth = -lowest;
  if (scratch.crossings.empty() && node.kind == NodeKind::halfSpace) {
    // No crossing ahead: the ray stays on one side, the origin's (or, starting exactly on the
    // plane, the side it runs into; running in the plane: the closed half-space holds it).
    const double z = objectRay.origin.z;
    if (z < 0.0 || (z == 0.0 && objectRay.direction.z <= 0.0)) depth = 1;
  }
  End open = startOfRay;
  for (const Crossing& crossing : scratch.crossings) {
    const int next = depth + crossing.winding;
    const End end{crossing.t, crossing.tolerance, crossing.hit, false};
    if (depth <= 0 && next > 0) open = end;
    if (depth > 0 && next <= 0) scratch.spans.push_back(Span{open, end});
    depth = next;
  }
  // Still inside at the end: to infinity for the half-space; a bounded solid's unmatched
  // entering (a tangent ray, an open mesh) opens nothing.
  if (depth > 0 && node.kind == NodeKind::halfSpace) scratch.spans.push_back(Span{open, endOfRay});
}

void CsgTree::evaluate(std::uint32_t index, const Ray& ray, const RayBoxTest& boxTest,
                       Scratch& scratch) const {
  const Node& node = nodes_[index];
  const std::size_t first = scratch.spans.size();
  // A box holding its parent's is met, as the parent's was (Node::boxHoldsParents): per
  // axis, RayBoxTest's near t is (plane - origin) * r * shrink, the near plane being the lower
  // one where r >= +0 and the upper one where r < 0, so a plane further out gives a near t no
  // greater (each rounding is monotone; where r is infinite, a plane through the origin gives
  // NaN, which keeps the bound, and one further out -infinity, which keeps it too), and alike
  // a far t no less: the interval left is never narrower than the parent's.
  if (node.kind == NodeKind::patch || node.bounds.empty() ||
      (!node.boxHoldsParents && !boxTest.meets(node.bounds, 0.0, infinity))) {
    return;
  }
  if (node.kind != NodeKind::boolean) {
    gatherLeaf(node, ray, scratch);
    return;
  }
  // The result is regularised; the last operand's combination regularises it as it is made.
  bool regularised = false;
  for (std::uint32_t c = 0; c < node.childCount; ++c) {
    const std::uint32_t child = children_[node.firstChild + c];
    if (c == 0) {
      evaluate(child, ray, boxTest, scratch);
      continue;
    }
    const std::size_t accumulated = scratch.spans.size();
    // Nothing left to intersect or subtract from: the rest cannot change it.
    if (accumulated == first && node.operation != BooleanOperation::unionOf) return;
    evaluate(child, ray, boxTest, scratch);
    const std::size_t operandEnd = scratch.spans.size();
    if (operandEnd == accumulated && node.operation != BooleanOperation::intersectionOf) {
      continue;  // an empty operand leaves a union or a difference as it was
    }
    const bool last = c + 1 == node.childCount;
    appendCombined(node.operation, last, scratch.spans, first, accumulated, accumulated, operandEnd);
    regularised = last;
    const std::size_t resultEnd = scratch.spans.size();
    std::copy(scratch.spans.begin() + std::ptrdiff_t(operandEnd),
              scratch.spans.begin() + std::ptrdiff_t(resultEnd),
              scratch.spans.begin() + std::ptrdiff_t(first));
    scratch.spans.resize(first + (resultEnd - operandEnd));
  }
  if (!regularised) regularise(scratch.spans, first);
}

namespace {
CsgTree::Scratch& threadScratch();
}

bool CsgTree::intersect(const Ray& worldRay, double tMax, CsgHit& hit) const {
  Scratch& scratch = threadScratch();
  scratch.spans.clear();
  scratch.hitCount = 0;
  // One reciprocal direction for every node's box: each node made its own before, the same
  // three divisions of the same ray.
  evaluate(0, worldRay, RayBoxTest(worldRay), scratch);
  if (scratch.spans.empty()) return false;
  const Span& span = scratch.spans.front();
  const End& end = span.in.hit >= 0 ? span.in : span.out;
  if (end.hit < 0 || !(end.t < tMax)) return false;
  hit = CsgHit(scratch.hits[std::size_t(end.hit)], scratch.objects[std::size_t(end.hit)], end.flipped);
  return true;
}

std::vector<CsgSpanEnds> CsgTree::spans(const Ray& worldRay) const {
  Scratch& scratch = threadScratch();
  scratch.spans.clear();
  scratch.hitCount = 0;
  // One reciprocal direction for every node's box: each node made its own before, the same
  // three divisions of the same ray.
  evaluate(0, worldRay, RayBoxTest(worldRay), scratch);
  std::vector<CsgSpanEnds> result;
  for (const Span& span : scratch.spans) {
    CsgSpanEnds ends;
    ends.tIn = span.in.t;
    ends.tOut = span.out.t;
    if (span.in.hit >= 0) ends.objectIn = scratch.objects[std::size_t(span.in.hit)];
    if (span.out.hit >= 0) ends.objectOut = scratch.objects[std::size_t(span.out.hit)];
    result.push_back(ends);
  }
  return result;
}

namespace {
CsgTree::Scratch& threadScratch() {
  thread_local CsgTree::Scratch scratch;
  return scratch;
}
}  // namespace

}  // namespace hillray
