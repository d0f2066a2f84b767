#include "froude/core/output/xdmf_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <sstream>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

constexpr long xdmf_polyhedron = 16;

[[noreturn]] void h5_fail(const fs::path& p, const std::string& what) {
    throw NumericalError("HDF5: " + what + " (" + p.string() + ")");
}

/// RAII for an hid_t with its close function.
struct H5Handle {
    hid_t id;
    herr_t (*close)(hid_t);
    ~H5Handle() {
        if (id >= 0) close(id);
    }
};

void write_dataset(hid_t loc, const std::string& name, hid_t type, const void* data, std::vector<hsize_t> dims,
                   const fs::path& file) {
    H5Handle space{H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose};
    H5Handle set{H5Dcreate2(loc, name.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
    if (set.id < 0) h5_fail(file, "cannot create dataset " + name);
    if (!dims.empty() && dims[0] > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
        h5_fail(file, "cannot write dataset " + name);
    }
}

void write_string_attr(hid_t loc, const std::string& name, const std::string& value) {
    H5Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, std::max<std::size_t>(1, value.size()));
    H5Handle space{H5Screate(H5S_SCALAR), H5Sclose};
    H5Handle attr{H5Acreate2(loc, name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    H5Awrite(attr.id, type.id, value.empty() ? "" : value.c_str());
}

std::string read_string_attr(hid_t loc, const std::string& name) {
    if (H5Aexists(loc, name.c_str()) <= 0) return {};
    H5Handle attr{H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose};
    H5Handle type{H5Aget_type(attr.id), H5Tclose};
    const std::size_t n = H5Tget_size(type.id);
    std::string s(n, '\0');
    H5Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(mem.id, n);
    H5Aread(attr.id, mem.id, s.data());
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
}

std::vector<double> read_doubles(hid_t loc, const std::string& name, const fs::path& file) {
    H5Handle set{H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) h5_fail(file, "missing dataset " + name);
    H5Handle space{H5Dget_space(set.id), H5Sclose};
    const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id));
    std::vector<double> v(n);
    if (n && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) h5_fail(file, "cannot read " + name);
    return v;
}

/// Creates the file under a temporary name; `commit` renames it into place.
struct AtomicH5 {
    fs::path target, tmp;
    hid_t file = -1;
    explicit AtomicH5(fs::path t) : target(std::move(t)), tmp(target.string() + ".tmp") {
        fs::create_directories(target.parent_path());
        file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        if (file < 0) h5_fail(tmp, "cannot create file");
    }
    void commit() {
        H5Fclose(file);
        file = -1;
        commit_atomic(tmp, target);
    }
    ~AtomicH5() {
        if (file >= 0) H5Fclose(file);
        std::error_code ec;
        fs::remove(tmp, ec);
    }
};

const char* xdmf_attribute_type(int n) {
    switch (n) {
        case 1: return "Scalar";
        case 3: return "Vector";
        case 6: return "Tensor6";
        default: return "Tensor";
    }
}

struct MeshCounts {
    long n_points = 0, n_cells = 0, topology_size = 0;
};

MeshCounts read_mesh_counts(const fs::path& mesh_h5) {
    MeshCounts c;
    H5Handle f{H5Fopen(mesh_h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (f.id < 0) h5_fail(mesh_h5, "cannot open");
    c.n_points = std::stol(read_string_attr(f.id, "n_points"));
    c.n_cells = std::stol(read_string_attr(f.id, "n_cells"));
    c.topology_size = std::stol(read_string_attr(f.id, "topology_size"));
    return c;
}

void write_xdmf_index(const fs::path& case_root) {
    const fs::path dir = output_dir(case_root);
    const MeshCounts m = read_mesh_counts(dir / "mesh.h5");
    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
    auto grid = [&](const std::string& name, const std::vector<std::pair<std::string, int>>& fields, const std::string& h5) {
        x << "  <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
          << "    <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << m.n_cells << "\">\n"
          << "      <DataItem Dimensions=\"" << m.topology_size << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">froude/mesh.h5:/topology</DataItem>\n"
          << "    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n"
          << "      <DataItem Dimensions=\"" << m.n_points << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">froude/mesh.h5:/points</DataItem>\n"
          << "    </Geometry>\n";
        for (const auto& [f, nc] : fields) {
            x << "    <Attribute Name=\"" << f << "\" AttributeType=\"" << xdmf_attribute_type(nc) << "\" Center=\"Cell\">\n"
              << "      <DataItem Dimensions=\"" << m.n_cells << " " << nc << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">froude/"
              << h5 << ":/fields/" << f << "/internal</DataItem>\n    </Attribute>\n";
        }
    };
    const auto times = list_time_h5(case_root);
    if (times.empty()) {
        grid("mesh", {}, "");
        x << "  </Grid>\n";
    } else {
        x << "  <Grid Name=\"" << case_root.filename().string() << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (const auto& [t, file] : times) {
            std::vector<std::pair<std::string, int>> fields;
            {
                H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
                if (f.id < 0) continue;
                std::stringstream names(read_string_attr(f.id, "fields"));
                std::string n;
                while (names >> n) {
                    H5Handle g{H5Gopen2(f.id, ("fields/" + n).c_str(), H5P_DEFAULT), H5Gclose};
                    fields.emplace_back(n, std::stoi(read_string_attr(g.id, "n_components")));
                }
            }
            grid("t=" + format_scalar(t, 12), fields, file.filename().string());
            x << "    <Time Value=\"" << format_scalar(t, 15) << "\"/>\n  </Grid>\n";
        }
        x << "  </Grid>\n";
    }
    x << "</Domain>\n</Xdmf>\n";
    write_file_atomic(case_root / (case_root.filename().string() + ".xdmf"), x.str());
}

}  // namespace

fs::path output_dir(const fs::path& case_root) { return case_root / "froude"; }

fs::path write_mesh_xdmf(const PolyMesh& mesh, const fs::path& case_root) {
    const fs::path dir = output_dir(case_root);
    // XDMF mixed topology, each cell a polyhedron: 16, n_faces, then n_points, points... per
    // face, faces oriented outwards from the cell.
    const auto off = mesh.cell_face_offsets();
    const auto cf = mesh.cell_face_labels();
    std::vector<long> topo;
    topo.reserve(static_cast<std::size_t>(mesh.n_cells()) * 32);
    for (label c = 0; c < mesh.n_cells(); ++c) {
        const auto b = static_cast<std::size_t>(off[static_cast<std::size_t>(c)]);
        const auto e = static_cast<std::size_t>(off[static_cast<std::size_t>(c) + 1]);
        topo.push_back(xdmf_polyhedron);
        topo.push_back(static_cast<long>(e - b));
        for (std::size_t k = b; k < e; ++k) {
            const label f = cf[k];
            const auto pts = mesh.face(f);
            topo.push_back(static_cast<long>(pts.size()));
            if (mesh.owner()[static_cast<std::size_t>(f)] == c) {
                for (label p : pts) topo.push_back(p);
            } else {
                for (auto it = pts.rbegin(); it != pts.rend(); ++it) topo.push_back(*it);
            }
        }
    }
    {
        AtomicH5 h5(dir / "mesh.h5");
        write_dataset(h5.file, "points", H5T_NATIVE_DOUBLE, mesh.points().data(), {static_cast<hsize_t>(mesh.n_points()), 3}, h5.tmp);
        write_dataset(h5.file, "topology", H5T_NATIVE_LONG, topo.data(), {topo.size()}, h5.tmp);
        write_string_attr(h5.file, "n_points", std::to_string(mesh.n_points()));
        write_string_attr(h5.file, "n_cells", std::to_string(mesh.n_cells()));
        write_string_attr(h5.file, "topology_size", std::to_string(topo.size()));
        h5.commit();
    }
    write_xdmf_index(case_root);
    return case_root / (case_root.filename().string() + ".xdmf");
}

fs::path write_time_h5(const PolyMesh& mesh, const fs::path& case_root, const TimeData& data) {
    const fs::path dir = output_dir(case_root);
    if (!fs::exists(dir / "mesh.h5")) write_mesh_xdmf(mesh, case_root);
    const fs::path target = dir / (data.time_name + ".h5");
    {
        AtomicH5 h5(target);
        write_string_attr(h5.file, "time", format_scalar(data.time, 17));
        write_string_attr(h5.file, "time_name", data.time_name);
        std::string names;
        for (const auto& f : data.fields) names += (names.empty() ? "" : " ") + f.name;
        write_string_attr(h5.file, "fields", names);
        H5Handle fields{H5Gcreate2(h5.file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
        for (const FieldData& f : data.fields) {
            FROUDE_REQUIRE(f.values.size() == static_cast<std::size_t>(mesh.n_cells() * f.n_components),
                           "field " + f.name + " has " + std::to_string(f.values.size()) + " values");
            H5Handle g{H5Gcreate2(fields.id, f.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
            const auto nc = static_cast<hsize_t>(f.n_components);
            write_dataset(g.id, "internal", H5T_NATIVE_DOUBLE, f.values.data(), {f.values.size() / nc, nc}, h5.tmp);
            write_string_attr(g.id, "n_components", std::to_string(f.n_components));
            write_string_attr(g.id, "class", f.class_name);
            write_string_attr(g.id, "dimensions", f.dimensions);
            write_string_attr(g.id, "boundaryField", f.boundary_text);
            H5Handle pg{H5Gcreate2(g.id, "patches", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
            std::string pnames;
            for (const PatchData& p : f.patches) {
                write_dataset(pg.id, p.name, H5T_NATIVE_DOUBLE, p.values.data(), {p.values.size() / nc, nc}, h5.tmp);
                pnames += (pnames.empty() ? "" : " ") + p.name;
            }
            write_string_attr(g.id, "patch_names", pnames);
        }
        if (!data.restart.empty()) {
            H5Handle rg{H5Gcreate2(h5.file, "restart", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
            std::string rnames;
            for (const NamedArray& a : data.restart) {
                write_dataset(rg.id, a.name, H5T_NATIVE_DOUBLE, a.values.data(), {a.values.size(), 1}, h5.tmp);
                rnames += (rnames.empty() ? "" : " ") + a.name;
            }
            write_string_attr(h5.file, "restart", rnames);
        }
        h5.commit();
    }
    write_xdmf_index(case_root);
    return target;
}

TimeData read_time_h5(const fs::path& file) {
    TimeData d;
    H5Handle f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (f.id < 0) h5_fail(file, "cannot open");
    d.time = std::stod(read_string_attr(f.id, "time"));
    d.time_name = read_string_attr(f.id, "time_name");
    std::stringstream names(read_string_attr(f.id, "fields"));
    std::string n;
    while (names >> n) {
        H5Handle g{H5Gopen2(f.id, ("fields/" + n).c_str(), H5P_DEFAULT), H5Gclose};
        if (g.id < 0) h5_fail(file, "missing field group " + n);
        FieldData fd;
        fd.name = n;
        fd.n_components = std::stoi(read_string_attr(g.id, "n_components"));
        fd.class_name = read_string_attr(g.id, "class");
        fd.dimensions = read_string_attr(g.id, "dimensions");
        fd.boundary_text = read_string_attr(g.id, "boundaryField");
        fd.values = read_doubles(g.id, "internal", file);
        std::stringstream pn(read_string_attr(g.id, "patch_names"));
        std::string p;
        H5Handle pg{H5Gopen2(g.id, "patches", H5P_DEFAULT), H5Gclose};
        while (pn >> p) fd.patches.push_back({p, read_doubles(pg.id, p, file)});
        d.fields.push_back(std::move(fd));
    }
    if (H5Aexists(f.id, "restart") > 0) {
        std::stringstream rn(read_string_attr(f.id, "restart"));
        H5Handle rg{H5Gopen2(f.id, "restart", H5P_DEFAULT), H5Gclose};
        while (rn >> n) d.restart.push_back({n, read_doubles(rg.id, n, file)});
    }
    return d;
}

std::vector<std::pair<double, fs::path>> list_time_h5(const fs::path& case_root) {
    std::vector<std::pair<double, fs::path>> out;
    const fs::path dir = output_dir(case_root);
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const fs::path p = e.path();
        if (p.extension() != ".h5" || p.filename() == "mesh.h5") continue;
        try {
            std::size_t used = 0;
            const std::string stem = p.stem().string();
            const double t = std::stod(stem, &used);
            if (used == stem.size()) out.emplace_back(t, p);
        } catch (const std::exception&) {
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace froude
