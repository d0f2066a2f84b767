#pragma once
// A patch's entry of constant/waveProperties -> a wave theory, with OpenFOAM's keys: waveModel (StokesI,
// StokesII, StokesV (Fenton's fifth order: stokes_fifth.hpp), irregular), waveHeight (m; Hs for irregular), wavePeriod (s; Tp), waveAngle (deg), wavePhase
// (rad, default 1.5 pi as OpenFOAM: the surface starts at the still-water level, falling), rampTime (s),
// and Froude's current (m/s, along the waves); for irregular seas also gamma, nComponents, omegaMin, omegaMax
// (in units of omega_p) and seed. Bad values are errors at their entry: a wave steeper than the breaking
// limit, a non-positive period.
#include <memory>

#include "froude/core/io/dictionary.hpp"
#include "froude/vof/waves/wave_theory.hpp"

namespace froude::vof {

std::unique_ptr<WaveTheory> make_wave_theory(const Dict& patch_dict, scalar depth, scalar g);

}  // namespace froude::vof
