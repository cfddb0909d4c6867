#pragma once
// The object-space point at which a solid texture is evaluated (render/textures/
// solid_texture.hpp): the hit point taken back into the object's space with its error bound
// (render/float_error.hpp, transformPointWithError), then pushed into the solid past that
// bound along the object-space normal (offsetRayOrigin towards -n), so a face lying exactly on
// a pattern boundary takes one value everywhere instead of flickering with the last bit of the
// point.
//
// solidTexturePoints makes it for a packet's hits at once, four hits on one object to an AVX
// register where the processor has AVX: each lane the one hit's arithmetic, the same
// operations in the same order on the same doubles (no fused ones; IEEE square root and
// division in SIMD lanes are correctly rounded, as scalar ones are), the ulp step of the
// pushed point made on its bits; a four whose hits are on different objects, or whose point
// lands on zero or beyond the finite doubles (the step's special cases), is made hit by hit.

#include <span>

#include "render/intersection.hpp"

namespace hillray {

Point3 solidTexturePoint(const SurfaceInteraction& hit);

// points[k] = solidTexturePoint(*hits[k]) for each k, bit for bit (the spans of one length).
void solidTexturePoints(std::span<const SurfaceInteraction* const> hits, std::span<Point3> points);

namespace texture_points {
// The hit-by-hit form and the four-lane one (which needs AVX), for the tests.
void oneAtATime(std::span<const SurfaceInteraction* const> hits, std::span<Point3> points);
void fourAtATime(std::span<const SurfaceInteraction* const> hits, std::span<Point3> points);
}  // namespace texture_points

}  // namespace hillray
