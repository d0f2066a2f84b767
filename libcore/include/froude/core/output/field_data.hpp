#pragma once
// A field as stored on disk, independent of the field classes: cell values, per-patch face
// values, and the OpenFOAM text needed to write it back as a time-directory file (class,
// dimensions, boundaryField dictionary). The HDF5 writer and the OpenFOAM converters share it.
#include <string>
#include <vector>

namespace froude {

struct PatchData {
    std::string name;
    std::vector<double> values;  ///< n_faces * n_components
};

struct FieldData {
    std::string name;                 ///< p, U, alpha.water
    std::string class_name;           ///< volScalarField, volVectorField, ...
    int n_components = 1;
    std::vector<double> values;       ///< n_cells * n_components
    std::vector<PatchData> patches;
    std::string dimensions;           ///< "[0 1 -1 0 0 0 0]"
    std::string boundary_text;        ///< boundaryField entries in OpenFOAM syntax (values included)
};

/// A named array of numbers kept only for an exact restart (face fluxes, old-time levels, time
/// step sizes): stored in the time file, not shown in the XDMF index.
struct NamedArray {
    std::string name;
    std::vector<double> values;
};

struct TimeData {
    double time = 0;
    std::string time_name;
    std::vector<FieldData> fields;
    std::vector<NamedArray> restart;
    /// The restart array `name`, or nullptr.
    const NamedArray* find_restart(const std::string& name) const {
        for (const auto& a : restart)
            if (a.name == name) return &a;
        return nullptr;
    }
};

}  // namespace froude
