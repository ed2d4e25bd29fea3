// Approximate convex decomposition of a closed mesh, for collision.
//
// MuJoCo collides every mesh geom as its convex hull, so a concave object (a
// mug, a bowl) needs several convex pieces; the hull alone would fill the
// mug's opening. The method, written for this project:
//  1. voxelise the solid (a voxel is occupied when its centre is inside the
//     mesh or the surface passes through it);
//  2. cover the occupied voxels with axis-aligned boxes, greedily grown along
//     x, then y, then z, at most `max_box` voxels a side;
//  3. each box's piece is the convex hull of the solid inside the box: the
//     mesh triangles clipped to the box plus the box corners inside the mesh
//     (exactly conv(solid ∩ box));
//  4. merge neighbouring pieces bottom-up, cheapest first, while the merged
//     piece's hull volume exceeds the solid it covers (measured by ray parity
//     on 3x3 columns per voxel) by at most `concavity` (relative), then
//     further only while more than `max_pieces` remain.
// The error is about one voxel along the surface, plus the allowed concavity.
#pragma once

#include <vector>

#include "hardware/sim/tri_mesh.h"

namespace gengrasp::sim {

struct DecompositionParams {
  int resolution = 32;      // voxels along the longest side of the mesh's bounds
  double concavity = 0.15;  // allowed relative excess of a piece's hull volume over its solid
  int max_pieces = 32;      // merging continues past `concavity` while more pieces remain
  int max_box = 4;          // largest side of the initial boxes, voxels
};

// Convex pieces (each a hull mesh with outward faces) covering the solid.
// Throws InputError when the mesh is not (nearly) watertight (`name` in the
// message): its inside would be undefined.
std::vector<TriMesh> convex_decomposition(const TriMesh& mesh, const std::string& name,
                                          const DecompositionParams& params = {});

}  // namespace gengrasp::sim
