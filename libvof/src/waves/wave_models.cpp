#include "froude/vof/waves/wave_models.hpp"

#include <cmath>
#include <numbers>

#include "froude/core/io/writer.hpp"
#include "froude/vof/waves/irregular_waves.hpp"
#include "froude/vof/waves/stokes_fifth.hpp"
#include "froude/vof/waves/stokes_waves.hpp"

namespace froude::vof {

namespace {

/// wavePeriod, or Froude's waveLength (the period from the linear dispersion relation with the current); both
/// given must agree with the relation within 1 %.
scalar period(const Dict& d, scalar depth, scalar g, scalar current) {
    const Entry* length = d.find("waveLength");
    if (!length) return d.get<scalar>("wavePeriod");
    const auto L = length->get<scalar>();
    if (!(L > 0)) length->fail("the wavelength must be positive", "a length > 0 (m)");
    const scalar k = 2 * std::numbers::pi / L;
    const scalar T_L = 2 * std::numbers::pi / (k * current + std::sqrt(g * k * std::tanh(k * depth)));
    if (!d.contains("wavePeriod")) return T_L;
    const auto T = d.get<scalar>("wavePeriod");
    if (T > 0) {
        const scalar L_T = 2 * std::numbers::pi / wave_number(2 * std::numbers::pi / T, depth, g, current);
        if (std::abs(L_T - L) > 0.01 * L) {
            length->fail("waveLength " + format_scalar(L, 6) + " m and wavePeriod " + format_scalar(T, 6) + " s disagree in " +
                             format_scalar(depth, 6) + " m of water: the dispersion relation gives L = " + format_scalar(L_T, 6) +
                             " m for that period (T = " + format_scalar(T_L, 6) + " s for that length)",
                         "one of the two, or a consistent pair");
        }
    }
    return T;
}

}  // namespace

std::unique_ptr<WaveTheory> make_wave_theory(const Dict& d, scalar depth, scalar g) {
    const std::string model = d.get_choice("waveModel", {"StokesI", "StokesII", "StokesV", "irregular"});
    WaveParameters p;
    p.H = d.get<scalar>("waveHeight");
    p.h = depth;
    p.g = g;
    p.beta = d.get_or<scalar>("waveAngle", 0.0) * std::numbers::pi / 180.0;
    p.phase = d.get_or<scalar>("wavePhase", 1.5 * std::numbers::pi);
    p.ramp_time = d.get_or<scalar>("rampTime", 0.0);
    p.current = d.get_or<scalar>("current", 0.0);
    p.T = period(d, depth, g, p.current);
    if (p.ramp_time < 0) d.at("rampTime").fail("must not be negative");
    if (model == "irregular") {
        if (!(p.H > 0)) d.at("waveHeight").fail("the significant wave height must be positive");
        if (!(p.T > 0)) d.at("wavePeriod").fail("the peak period must be positive");
        SpectrumParameters s;
        s.gamma = d.get_or<scalar>("gamma", 3.3);
        s.n_components = static_cast<int>(d.get_or<label>("nComponents", 100));
        s.omega_min = d.get_or<scalar>("omegaMin", 0.5);
        s.omega_max = d.get_or<scalar>("omegaMax", 3.0);
        s.seed = static_cast<unsigned>(d.get_or<label>("seed", 1));
        if (s.n_components < 1) d.at("nComponents").fail("must be at least 1");
        if (!(s.omega_max > s.omega_min && s.omega_min > 0)) d.at("omegaMax").fail("needs 0 < omegaMin < omegaMax");
        if (s.gamma < 1) d.at("gamma").fail("the peak enhancement factor must be at least 1 (1: Pierson-Moskowitz)");
        return std::make_unique<IrregularWaves>(p, s);
    }
    if (const auto bad = check_regular_wave(p)) {
        if (const Entry* e = d.find(bad->first)) e->fail(bad->second);
        d.fail(bad->second + " (the depth is the still-water depth against the patch, or `waterDepth`)");
    }
    if (model == "StokesV") return std::make_unique<StokesFifth>(p);
    return std::make_unique<StokesWave>(p, model == "StokesI" ? 1 : 2);
}

}  // namespace froude::vof
