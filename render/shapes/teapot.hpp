#pragma once
// Hill's `teapot`: the Newell teapot (teapot_patches.cpp) tessellated into a smooth triangle
// mesh, placed and sized as GLUT 3.7's glutSolidTeapot(1.0) draws it. GLUT draws the patches
// under glRotated(270, 1, 0, 0), glScaled(0.5, 0.5, 0.5), glTranslated(0, 0, -1.5), i.e. a
// data point (x, y, z) lands at 0.5 (x, z - 1.5, -y): y is up, the spout points to +x, the
// bottom is at y = -0.75, the lid knob at y = 0.825, the body's widest circle has radius 1.
// (freeglut 3.x centres it with 1.575 instead of 1.5, 0.0375 lower; hillray keeps the GLUT
// 3.7 / freeglut 2.x placement that Hill's programs were written against.)
//
// Each patch becomes tessellation x tessellation quads (two triangles each) with analytic
// normals from the patch derivatives; at a patch corner that collapses to a point (the lid
// knob, the centre of the bottom) the vanishing derivative is replaced by the mixed derivative,
// its limit direction. Triangles with two corners at such a point are degenerate and dropped:
// 8 patches lose `tessellation` triangles each, so the mesh has 32*t*t*2 - 8*t triangles.
// Patch boundaries are evaluated from the shared boundary curve in one canonical direction, so
// neighbouring patches produce bit-identical vertices, which are welded.

#include "render/shapes/triangle_mesh.hpp"

#include <memory>

namespace hillray {

inline constexpr int maxTeapotTessellation = 128;  // 1,048,576 triangles

// Throws std::invalid_argument unless 1 <= tessellation <= maxTeapotTessellation. The mesh for
// a tessellation is built once and shared.
std::shared_ptr<const TriangleMesh> makeTeapot(int tessellation = 8);

// The surface point and unnormalised normal of a patch at (u, v), in GLUT's placement: the
// exact surface the mesh approximates (for tests).
struct TeapotSample {
  Point3 point;
  Vec3 normal;
};
TeapotSample teapotSurface(int patch, double u, double v);

namespace teapot_data {
inline constexpr int patchCount = 32;
inline constexpr int pointCount = 306;
extern const int patches[patchCount][16];
extern const double points[pointCount][3];
}  // namespace teapot_data

}  // namespace hillray
