// Approximate convex decomposition of a closed mesh, for collision.
//
// MuJoCo collides every mesh geom as its convex hull, so a concave object (a
// mug, a bowl) needs several convex pieces; the hull alone would fill the
// mug's opening. The method, written for this project:
//  0. a solid that fills its hull but for `convex_tolerance` is its own piece;
//  1. voxelise the solid (a voxel is occupied when its centre is inside the
//     mesh or the surface passes through it);
//  2. cover the occupied voxels with axis-aligned boxes, greedily grown along
//     x, then y, then z: interior boxes freely, boxes of voxels the surface
//     passes through at most `max_box` voxels a side;
//  3. each box's piece is the convex hull of the solid inside the box: the
//     mesh triangles clipped to the box plus the box corners inside the mesh
//     (exactly conv(solid ∩ box));
//  4. merge neighbouring pieces bottom-up, cheapest first, while at most the
//     fraction `concavity` of the merged piece's hull is not the solid of its
//     boxes (measured by ray parity on 3x3 columns per voxel), then
//     further only while more than `max_pieces` remain. Pieces are kept as
//     their extreme points along 162 directions (an inscribed polytope within
//     about 1% of the piece's size), which keeps merging cheap.
// The error is about one voxel along the surface, plus the allowed concavity.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace gengrasp {

struct DecompositionParams {
  int resolution = 32;      // voxels along the longest side of the mesh's bounds
  double concavity = 0.1;   // allowed empty fraction of a piece's hull
  int max_pieces = 64;      // merging continues past `concavity` while more pieces remain
  int max_box = 4;          // largest side of the initial surface boxes, voxels
  double convex_tolerance = 0.08;  // empty fraction of the hull below which the solid is one piece
};

// Convex pieces (each a hull mesh with outward faces) covering the solid.
// Throws InputError when the mesh is not (nearly) watertight (`name` in the
// message): its inside would be undefined.
std::vector<TriangleMesh> convex_decomposition(const TriangleMesh& mesh, const std::string& name,
                                          const DecompositionParams& params = {});

}  // namespace gengrasp
