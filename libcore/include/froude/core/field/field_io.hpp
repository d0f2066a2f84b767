#pragma once
// Reading and writing OpenFOAM field files (0/U, 0.5/p, ...): FoamFile header with the field
// class, dimensions, internalField, boundaryField with one entry per patch (matched by name,
// then by regular expression, then by patch group, as OpenFOAM does). ASCII or binary.
#include <filesystem>
#include <string>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/output/field_data.hpp"

namespace froude {

struct FieldReadOptions {
    /// Keep boundary conditions Froude does not implement (for converters), instead of failing.
    bool keep_unknown_bcs = false;
};

/// The boundaryField entry for a patch, in OpenFOAM's order: its name, its groups (literal keys),
/// then a pattern; null if none, and for an empty patch matched only by a pattern (which then
/// takes the empty condition, as in OpenFOAM).
const Entry* find_patch_entry(const Dict& boundary_field, const Patch& p);

/// OpenFOAM's class name of a volume field of T: volScalarField, volVectorField, ...
template <class T>
std::string vol_field_class();

/// Build a field from a parsed field file.
template <class T>
VolField<T> vol_field_from_dict(const std::string& name, const Dict& file, const PolyMesh& mesh,
                                const BcRegistries& bcs, const FieldReadOptions& opts = {});

/// A field from a parsed field file whose FoamFile header must name a volume field of T; the field
/// is named `name` (OpenFOAM names a field by its file).
template <class T>
VolField<T> vol_field_from_file(const std::string& name, const Dict& file, const PolyMesh& mesh, const BcRegistries& bcs,
                                const FieldReadOptions& opts = {});

/// Read `file` (e.g. case/0/U); its header must name a volume field of T.
template <class T>
VolField<T> read_vol_field(const std::filesystem::path& file, const PolyMesh& mesh, const BcRegistries& bcs,
                           const ParseOptions& parse = {}, const FieldReadOptions& opts = {});

/// The whole file in OpenFOAM format.
template <class T>
std::string write_vol_field(const VolField<T>& field, const std::string& time_name, int precision, bool binary);

/// The field as stored in HDF5 (values, patch values, boundary text for toFoam).
template <class T>
FieldData to_field_data(const VolField<T>& field, int precision);

/// Rebuilds a field saved with to_field_data (read back with read_time_h5) exactly: cell and
/// patch values bit for bit, boundary conditions from their stored text. Used for restart.
template <class T>
VolField<T> restore_vol_field(const FieldData& data, const PolyMesh& mesh, const BcRegistries& bcs,
                              const FieldReadOptions& opts = {});

/// A surfaceScalarField file (the flux phi): internal faces, then each patch's values as
/// `calculated` (empty patches: no values), as OpenFOAM writes it.
std::string write_surface_field(const SurfaceField<scalar>& field, const std::string& time_name, int precision, bool binary);
/// Reads a surfaceScalarField file written by OpenFOAM or Froude.
SurfaceField<scalar> read_surface_field(const std::string& name, const Dict& file, const PolyMesh& mesh);

/// The field class named in a field file's header ("" if the file has none).
std::string field_file_class(const std::filesystem::path& file);

/// A field file written back from stored data (toFoam).
std::string write_field_data(const FieldData& data, const std::string& time_name, int precision, bool binary);

}  // namespace froude
