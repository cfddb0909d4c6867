#pragma once
// Hill's built-in convex solids (he loaded them from tetra.3vn ... diamond.3vn), built here
// from closed-form vertex coordinates; each face plane is found from the vertices as a facet
// of their convex hull (a plane through three vertices with all the others on one side), and
// its normal points outward.
//
// Every solid is centred on the origin and scaled so that its circumradius is exactly 1: the
// farthest vertices lie on the unit sphere, so each fits where Hill's `sphere` fits.
//
//   tetrahedron   alternate cube corners (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1);
//                 4 vertices, 4 triangles
//   octahedron    (+-1,0,0), (0,+-1,0), (0,0,+-1); 6 vertices, 8 triangles
//   dodecahedron  (+-1,+-1,+-1), (0,+-1/phi,+-phi), (+-1/phi,+-phi,0), (+-phi,0,+-1/phi),
//                 phi = (1+sqrt 5)/2; 20 vertices, 12 pentagons
//   icosahedron   (0,+-1,+-phi), (+-1,+-phi,0), (+-phi,0,+-1); 12 vertices, 20 triangles
//   buckyball     the truncated icosahedron: the even (cyclic) permutations of (0,+-1,+-3phi),
//                 (+-1,+-(2+phi),+-2phi), (+-phi,+-2,+-(2phi+1)); 60 vertices, 32 faces
//                 (12 pentagons, 20 hexagons)
//   diamond       a simplified brilliant cut with eight-fold symmetry about the z axis, the
//                 table on top (+z). With c_k = cos(45k degrees), s_k = sin(45k degrees),
//                 k = 0..7 (exact: 0, +-1, +-sqrt(2)/2), before scaling:
//                   table corners   (0.57 c_k, 0.57 s_k, 0.35)   an octagon, 57% of the width
//                   girdle corners  (c_k, s_k, +-0.03)           a band 0.06 thick
//                   culet           (0, 0, -0.89)                the pavilion's point
//                 25 vertices, 25 faces: the octagonal table, 8 crown trapezoids (table edge
//                 to girdle edge), 8 upright girdle rectangles and 8 pavilion triangles. The
//                 proportions are the classic ones (crown height 16% and pavilion depth 43%
//                 of the girdle diameter: crown angle 36.6, pavilion angle 40.7 degrees).
//                 The girdle corners are the farthest (distance sqrt(1.0009)), so the scale
//                 puts those 16 on the unit sphere and the rest inside it.
//
// Each builder returns one shared instance (built once, thread-safely).

#include "render/shapes/convex_polyhedron.hpp"

#include <memory>

namespace hillray {

std::shared_ptr<const ConvexPolyhedron> makeTetrahedron();
std::shared_ptr<const ConvexPolyhedron> makeOctahedron();
std::shared_ptr<const ConvexPolyhedron> makeDodecahedron();
std::shared_ptr<const ConvexPolyhedron> makeIcosahedron();
std::shared_ptr<const ConvexPolyhedron> makeBuckyball();
std::shared_ptr<const ConvexPolyhedron> makeDiamond();

}  // namespace hillray
