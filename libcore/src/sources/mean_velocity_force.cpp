#include "froude/core/sources/mean_velocity_force.hpp"

#include "froude/core/bc/coupled.hpp"
#include "froude/core/io/file_io.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

std::filesystem::path properties_file(const std::filesystem::path& time_dir, const std::string& name) {
    return time_dir / "uniform" / (name + "Properties");
}

}  // namespace

MeanVelocityForce::MeanVelocityForce(const SourceContext& ctx, const std::string& name, const Dict& dict)
    : FvSource(name, dict),
      dict_(coeffs(dict, "meanVelocityForce")),
      comm_(ctx.fv.comm()),
      log_(ctx.log),
      cells_(dict_, ctx.fv.mesh(), ctx.fv.comm()) {
    if (fields().size() != 1) dict_.at("fields").fail("meanVelocityForce drives one velocity field", "fields (U);");
    const Vec3 ubar = dict_.get<Vec3>("Ubar");
    ubar_ = mag(ubar);
    if (ubar_ <= 0) dict_.at("Ubar").fail("Ubar must not be zero: it gives the flow direction", "the mean velocity, e.g. (0.1335 0 0)");
    direction_ = ubar / ubar_;
    relaxation_ = dict_.get_or<scalar>("relaxation", 1.0);
    if (relaxation_ <= 0 || relaxation_ > 1) dict_.at("relaxation").fail("relaxation must lie in (0, 1]", "a factor in (0, 1]");
    // As OpenFOAM: the gradient reached by an earlier run, if the start time holds it.
    const auto file = properties_file(ctx.cs.time_root() / ctx.fv.time().name(), name);
    if (std::filesystem::exists(file)) gradient_ = read_dictionary(file).get<scalar>("gradient");
}

void MeanVelocityForce::add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const {
    if (rho) dict_.at("Ubar").fail("meanVelocityForce is kinematic: it drives incompressible single-phase flow (flow) only", "a flow case");
    const auto V = eqn.fv().mesh().cell_volumes();
    const Vec3 s = gradient() * direction_;
    for (const label c : cells_.cells()) eqn.source()[static_cast<std::size_t>(c)] += V[static_cast<std::size_t>(c)] * s;
}

void MeanVelocityForce::constrain(const FvMatrix<Vec3>& eqn) {
    const std::vector<scalar> A = eqn.A();
    rA_.clear();
    for (const label c : cells_.cells()) rA_.push_back(1.0 / A[static_cast<std::size_t>(c)]);
    // The increment of the last correction is now part of the equation's source.
    gradient_ += increment_;
    increment_ = 0;
}

void MeanVelocityForce::correct(VolField<Vec3>& U) {
    FROUDE_REQUIRE(rA_.size() == cells_.cells().size(), "meanVelocityForce corrected before its equation was built");
    const auto V = U.mesh().cell_volumes();
    auto u = U.cells();
    scalar sums[2] = {0, 0};  // volume integrals of U . d and of 1/A
    for (std::size_t i = 0; i < rA_.size(); ++i) {
        const auto c = static_cast<std::size_t>(cells_.cells()[i]);
        sums[0] += dot(u[c], direction_) * V[c];
        sums[1] += rA_[i] * V[c];
    }
    comm_.sum(std::span<scalar>(sums));
    const scalar ubar_now = sums[0] / cells_.volume(), rA_mean = sums[1] / cells_.volume();
    increment_ = relaxation_ * (ubar_ - ubar_now) / rA_mean;
    for (std::size_t i = 0; i < rA_.size(); ++i) u[static_cast<std::size_t>(cells_.cells()[i])] += (rA_[i] * increment_) * direction_;
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        if (U.boundary(p).coupled()) U.boundary(p).evaluate(U.cells(), {});  // the cells across have moved too
    }
    log_.line("Pressure gradient source: uncorrected Ubar = " + format_scalar(ubar_now, log_.precision()) +
              ", pressure gradient = " + format_scalar(gradient(), log_.precision()));
}

std::vector<NamedArray> MeanVelocityForce::state() const { return {{"gradient", {gradient_, increment_}}}; }

void MeanVelocityForce::restore_state(const TimeData& data) {
    const NamedArray* g = data.find_restart("gradient");
    if (!g) return;  // a restart file of a run without this source: the properties file (or 0) stands
    FROUDE_REQUIRE(g->values.size() == 2, "meanVelocityForce: the restart file's gradient has " + std::to_string(g->values.size()) + " values");
    gradient_ = g->values[0];
    increment_ = g->values[1];
}

void MeanVelocityForce::write_state(const std::filesystem::path& time_dir) const {
    const auto file = properties_file(time_dir, name());
    std::filesystem::create_directories(file.parent_path());
    const std::string text = foam_header({"dictionary", name() + "Properties", time_dir.filename().string() + "/uniform", false, ""}) +
                             "gradient        " + format_scalar(gradient(), 17) + ";\n\n" + foam_footer();
    write_file_atomic(file, text);
}

std::vector<std::string> MeanVelocityForce::summary() const {
    return {"    " + cells_.description(), "    mean velocity " + format_scalar(ubar_, 6) + " along (" + format_scalar(direction_.x(), 6) + " " +
                                                 format_scalar(direction_.y(), 6) + " " + format_scalar(direction_.z(), 6) +
                                                 "), initial pressure gradient " + format_scalar(gradient_, 6)};
}

}  // namespace froude
