#pragma once
// blockMeshDict as data (private to libcore): blocks, curved edges and patches read and checked,
// and the points of one block from its vertices, edge divisions and curved edges.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/block_edges.hpp"

namespace froude::detail {

using Quad = std::array<label, 4>;

// OpenFOAM's hex model: the six faces (outward normals) in its order, and the twelve edges in
// the order edgeGrading lists them (four along x, four along y, four along z).
constexpr std::array<Quad, 6> hex_faces{{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};
constexpr std::array<std::array<int, 2>, 12> hex_edges{
    {{0, 1}, {3, 2}, {7, 6}, {4, 5}, {0, 3}, {1, 2}, {5, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

struct BlockSpec {
    std::array<label, 8> verts{};
    std::array<label, 3> n{};
    std::string zone;
    std::array<std::vector<GradingSection>, 12> grading;
    SourcePos pos;
};

struct CurvedEdgeSpec {
    label v0, v1;
    std::unique_ptr<BlockEdge> curve;
};

struct PatchSpec {
    std::string name, type;
    std::vector<std::string> groups;
    std::vector<Quad> faces;
    std::vector<std::pair<std::string, std::string>> extra;
    SourcePos pos;
};

/// Everything blockMesh needs from a blockMeshDict.
struct BlockMeshSpec {
    scalar scale = 1;
    std::vector<Vec3> vertices;
    std::vector<BlockSpec> blocks;
    std::vector<CurvedEdgeSpec> edges;
    std::vector<PatchSpec> patches;
    std::string default_name = "defaultFaces";
    std::string default_type = "empty";
};

/// Reads and checks a blockMeshDict; InputError (file:line, key) on bad input.
BlockMeshSpec read_block_mesh_spec(const Dict& dict);

/// Points of one block, i fastest, then j, then k (unscaled).
std::vector<Vec3> block_points(const BlockSpec& b, const std::vector<Vec3>& verts, const std::vector<CurvedEdgeSpec>& curved);

}  // namespace froude::detail
