// An object's mesh as convex parts, since an engine collides a mesh as its convex hull and a part that is not convex
// (the bracket's L) would be filled in. An approximation (docs/evaluation.md): the solid is voxelised (a voxel is
// solid when its centre is inside the mesh), the solid voxels are clustered by position (k-means, seeded, so a mesh
// always gives the same parts), and each cluster's part is the hull of its voxels, with the corners that fall outside
// the mesh taken in to the voxel's centre. A cluster is a compact blob, so its hull fills little that is not solid;
// the parts stand inside the surface by up to half a voxel.
#pragma once

#include <grasp/physics/simulation.hpp>

#include <cstdint>
#include <vector>

namespace grasp::physics {

struct Decomposition {
    int parts = 32;  // on the bracket: 7.8 % of its volume added where none is, 2.9 % missed (one hull: 22.4 %, 0)
    int voxels_along_longest_side = 40;
};

// `vertices` are xyz triplets in metres, `triangles` index triplets of a closed mesh. One part is the hull of the
// mesh's own vertices. Throws std::invalid_argument for a mesh without area, one that encloses no voxel, or a
// decomposition asking for fewer than one part or four voxels.
std::vector<ConvexPart> convex_parts(const std::vector<float>& vertices, const std::vector<uint32_t>& triangles,
                                     const Decomposition& decomposition = {});

}  // namespace grasp::physics
