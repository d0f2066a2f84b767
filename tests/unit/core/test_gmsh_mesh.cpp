// gmshToFoam's reader: MSH 2.2 and 4.1 (ASCII) with mixed elements, physical groups as patches and
// cell zones (meshes from tests/data/gmsh/make_meshes.py; OpenFOAM v1912's gmshToFoam gives the
// same counts, volumes and patches on the 2.2 files, VALIDATION.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "froude/core/io/file_io.hpp"
#include "froude/core/mesh/gmsh_mesh.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

const std::filesystem::path kData = std::filesystem::path(FROUDE_TEST_DATA) / "gmsh";

label patch_size(const PolyMesh& m, const std::string& name) {
    const label p = m.find_patch(name);
    return p < 0 ? -1 : m.patches()[static_cast<std::size_t>(p)].size;
}

std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("froude-test-" + name);
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST(Gmsh, MixedElementsInBothFormatsGiveOneMesh) {
    for (const char* file : {"mixed.msh22", "mixed.msh41"}) {
        const PolyMesh m = read_gmsh(kData / file);
        EXPECT_EQ(m.n_cells(), 9) << file;
        EXPECT_EQ(m.n_points(), 17) << file;
        EXPECT_EQ(m.n_faces(), 31) << file;
        EXPECT_EQ(m.n_internal_faces(), 15) << file;
        EXPECT_EQ(patch_size(m, "inlet"), 1) << file;
        EXPECT_EQ(patch_size(m, "walls"), 14) << file;
        EXPECT_EQ(patch_size(m, "defaultFaces"), 1) << file;
        ASSERT_EQ(m.cell_zones().size(), 2U) << file;
        EXPECT_EQ(m.cell_zones()[0].name, "fluid");
        EXPECT_EQ(m.cell_zones()[0].items.size(), 3U);
        const MeshCheckReport r = check_mesh(m);
        EXPECT_TRUE(r.ok()) << format_check_report(m, r);
        EXPECT_NEAR(r.total_volume, 3.0, 1e-12);
        EXPECT_EQ(r.shapes.hexahedra, 1);
        EXPECT_EQ(r.shapes.prisms, 2);
        EXPECT_EQ(r.shapes.pyramids, 6);
    }
}

TEST(Gmsh, TetrahedraOfEitherHandednessPointTheirFacesOut) {
    const PolyMesh m = read_gmsh(kData / "tets.msh22");
    EXPECT_EQ(m.n_cells(), 6);
    for (const scalar v : m.cell_volumes()) EXPECT_NEAR(v, 1.0 / 6, 1e-14);
    // The same mesh with every tetrahedron's last two nodes swapped (left-handed in gmsh's terms).
    std::ifstream in(kData / "tets.msh22");
    std::stringstream text;
    std::string line;
    bool elements = false;
    while (std::getline(in, line)) {
        if (line == "$Elements") elements = true;
        std::istringstream w(line);
        std::vector<long> v;
        long x = 0;
        while (w >> x) v.push_back(x);
        if (elements && v.size() == 9 && v[1] == 4) std::swap(v[7], v[8]);
        if (elements && v.size() == 9) {
            for (std::size_t i = 0; i < v.size(); ++i) text << (i ? " " : "") << v[i];
            text << "\n";
        } else {
            text << line << "\n";
        }
    }
    const PolyMesh flipped = read_gmsh(write("tets-flipped.msh", text.str()));
    EXPECT_TRUE(check_mesh(flipped).ok());
    for (const scalar v : flipped.cell_volumes()) EXPECT_NEAR(v, 1.0 / 6, 1e-14);
}

TEST(Gmsh, UnsupportedOrBrokenFilesNameTheLine) {
    std::string err = test::error_of([] { read_gmsh(write("v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n")); });
    EXPECT_NE(err.find("froude-test-v3.msh:2"), std::string::npos) << err;
    EXPECT_NE(err.find("MSH 2.2 or 4.1"), std::string::npos) << err;
    err = test::error_of([] { read_gmsh(write("bin.msh", "$MeshFormat\n2.2 1 8\n$EndMeshFormat\n")); });
    EXPECT_NE(err.find("binary .msh files are not supported"), std::string::npos) << err;
    err = test::error_of([] {
        read_gmsh(write("missing-node.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 4 2 0 0 1 2 3 4\n$EndElements\n"));
    });
    EXPECT_NE(err.find("node 2, which $Nodes does not define"), std::string::npos) << err;
    err = test::error_of([] { read_gmsh(write("short.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n")); });
    EXPECT_NE(err.find("the file ends inside $Nodes"), std::string::npos) << err;
}
