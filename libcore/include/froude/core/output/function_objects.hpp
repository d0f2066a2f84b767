#pragma once
// The function objects of controlDict's `functions` that Froude provides, with OpenFOAM's keys and
// output layout, executed by the solver after every time step:
//   probes       cell values of `fields` at `probeLocations` (the cell containing each point),
//                postProcessing/<name>/<startTime>/<field>, one line per time
//   fieldMinMax  min and max of `fields` over cells and boundary faces (values of scalars,
//                magnitudes of vectors; `mode component` not yet) with their locations,
//                postProcessing/<name>/<startTime>/fieldMinMax.dat, and two log lines per field
// `writeControl timeStep` with `writeInterval N` (default every step), or `writeTime` (with the
// solver's writes). The turbulence layer adds yPlus and wallShearStress
// (output/wall_function_objects.hpp). Other types are listed once by RunControl as unsupported. In a parallel run rank 0 writes what all ranks hold; fieldMinMax's
// log lines name the processor (and give its own cell number), as OpenFOAM's.
#include <filesystem>
#include <functional>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/field/vol_field.hpp"
#include "froude/core/io/time.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

/// The fields a function object may look at, by name.
struct FieldSet {
    std::vector<const VolField<scalar>*> scalars;
    std::vector<const VolField<Vec3>*> vectors;
};

/// A function object's writeControl / writeInterval.
struct WriteEvery {
    long interval = 1;
    bool at_write_times = false;  ///< writeControl writeTime (or outputTime)
    explicit WriteEvery(const Dict& d);
    bool due(const Time& t) const { return at_write_times ? t.is_write_time() : t.index() % interval == 0; }
};

class FunctionObject {
public:
    virtual ~FunctionObject() = default;
    /// Called after every time step; the object decides from its write controls whether to write.
    virtual void execute(const Time& time, Log& log) = 0;
    /// Called when the solver writes a time directory (`dir`): objects that make fields write them.
    virtual void write_fields(const std::filesystem::path& dir, const std::string& time_name, int precision, bool binary) {
        (void)dir, (void)time_name, (void)precision, (void)binary;
    }
};

class FunctionObjects {
public:
    /// Builds the probes and fieldMinMax entries of `control_dict`'s `functions` (InputError naming
    /// the entry for unknown fields or bad keys). Output goes below `case_root`/postProcessing,
    /// written by rank 0 of `comm` from values gathered over all ranks (the mesh is this rank's part).
    FunctionObjects(const Dict& control_dict, const PolyMesh& mesh, const std::filesystem::path& case_root,
                    const std::string& start_time, const FieldSet& fields, const Communicator& comm = Communicator::self());
    void execute(const Time& time, Log& log);
    /// The fields the objects make, into the time directory the solver writes.
    void write_fields(const std::filesystem::path& dir, const std::string& time_name, int precision, bool binary);
    /// Adds an object built elsewhere (a layer above this one: turbulence's yPlus).
    void add(std::unique_ptr<FunctionObject> f) { objects_.push_back(std::move(f)); }
    std::size_t size() const { return objects_.size(); }

private:
    std::vector<std::unique_ptr<FunctionObject>> objects_;
};

/// Calls `make(name, dict, output dir)` for each entry of `control_dict`'s functions whose type
/// is in `types` (the entry and its `libs` then count as read); the output directory is
/// `case_root`/postProcessing/<name>/<start_time>.
void for_each_function(const Dict& control_dict, const std::vector<std::string>& types, const std::filesystem::path& case_root,
                       const std::string& start_time,
                       const std::function<void(const std::string&, const std::string&, const Dict&, const std::filesystem::path&)>& make);

/// The cell containing `x` (convex-cell test on the face planes), or -1.
label find_cell(const PolyMesh& mesh, const Vec3& x);

}  // namespace froude
