// The descriptions of the compiled fields (core/fields/src/presets.cpp), for lupdate: the scene panel shows
// them translated in the context "Presets" (presetDescription()). Kept by hand: test_ui_translations
// fails when this list and presetCatalog() differ.
#pragma once

#include <QtGlobal>

namespace fieldlab {

inline const char *const kPresetStrings[] = {
    //: preset rotation
    QT_TRANSLATE_NOOP("Presets", "rigid rotation (−ωy, ωx): circles; Euler spirals out, implicit Euler in"),
    //: preset decay
    QT_TRANSLATE_NOOP("Presets", "exponential decay −kx: Euler oscillates past h = 1/k and diverges past 2/k"),
    //: preset stiff-drift
    QT_TRANSLATE_NOOP("Presets", "(1, −ky): nothing happens in y, yet explicit steps must stay below 2/k"),
    //: preset harmonic
    QT_TRANSLATE_NOOP("Presets", "harmonic oscillator (v, −ω²x): energy drift per method"),
    //: preset damped-spring
    QT_TRANSLATE_NOOP("Presets", "mass on a damped spring (v, −(kx + cv)/m): regimes by c² − 4km"),
    //: preset pendulum
    QT_TRANSLATE_NOOP("Presets", "pendulum (ω, −(g/L) sin θ): centres at θ = 2πk, saddles at θ = π + 2πk"),
    //: preset van-der-pol
    QT_TRANSLATE_NOOP("Presets", "Van der Pol (y, μ(1 − x²)y − x): a limit cycle, stiff as μ grows"),
    //: preset vdpol-testset
    QT_TRANSLATE_NOOP("Presets", "Van der Pol of the Hairer–Wanner test set: y2' = ((1 − y1²)y2 − y1)/ε"),
    //: preset lotka-volterra
    QT_TRANSLATE_NOOP("Presets", "predator and prey (αx − βxy, δxy − γy): closed orbits around (γ/δ, α/β)"),
    //: preset fitzhugh-nagumo
    QT_TRANSLATE_NOOP("Presets", "FitzHugh–Nagumo neuron (v − v³/3 − w + I, (v + a − bw)/τ)"),
    //: preset arenstorf
    QT_TRANSLATE_NOOP("Presets", "Arenstorf orbit of the restricted three-body problem: periodic, needs adaptive steps"),
    //: preset robertson
    QT_TRANSLATE_NOOP("Presets", "Robertson's chemical kinetics: the classic stiff benchmark (log axes)"),
    //: preset brusselator
    QT_TRANSLATE_NOOP("Presets", "Brusselator (a + x²y − (b + 1)x, bx − x²y): a limit cycle for b > 1 + a²"),
    //: preset saddle
    QT_TRANSLATE_NOOP("Presets", "saddle (λx, −μy): one stable and one unstable direction"),
    //: preset spiral-sink
    QT_TRANSLATE_NOOP("Presets", "stable focus (−ax − ωy, ωx − ay): spirals into the origin"),
    //: preset center
    QT_TRANSLATE_NOOP("Presets", "centre (−2y, x): ellipses x² + 2y² = const"),
};

} // namespace fieldlab
