// Generated from resources/scenes/*.json by scripts/update-translations.sh: do not edit.
// The gallery's texts, translated in the context "Gallery" (render/gallery_text.h).
#pragma once

#include <QtGlobal>

namespace fieldlab {

inline const char *const kGalleryStrings[] = {
    //: 01-euler-spiral.json: title
    QT_TRANSLATE_NOOP("Gallery", "Euler spirals out"),
    //: 01-euler-spiral.json: description
    QT_TRANSLATE_NOOP("Gallery", "The rotation field's trajectories are circles. Euler leaves every circle outward, whatever h; implicit Euler falls inward; RK4 and the implicit midpoint stay on it."),
    //: 02-decay-stability.json: title
    QT_TRANSLATE_NOOP("Gallery", "Decay: the limits 1/k and 2/k"),
    //: 02-decay-stability.json: description
    QT_TRANSLATE_NOOP("Gallery", "x' = 1, y' = -ky with k = 1: the horizontal axis is time, so each curve is y(t). Euler is monotone for h below 1/k, flips sign between 1/k and 2/k, and diverges past 2/k; implicit Euler never does."),
    //: 03-stiff-drift.json: title
    QT_TRANSLATE_NOOP("Gallery", "Stiff drift: nothing happens, yet explicit steps must be tiny"),
    //: 03-stiff-drift.json: description
    QT_TRANSLATE_NOOP("Gallery", "x' = 1, y' = -ky with k = 1000 from y = 0.00001: y stays at zero. Euler is stable only for h below 2/k = 0.002: at h = 0.0021 it grows by 10 % a step and leaves the picture; implicit Euler takes h = 0.1 safely; adaptive dopri5 survives by crawling, radau5 strides."),
    //: 04-harmonic-energy.json: title
    QT_TRANSLATE_NOOP("Gallery", "Harmonic oscillator: energy drift per method"),
    //: 04-harmonic-energy.json: description
    QT_TRANSLATE_NOOP("Gallery", "x'' = -x: the exact orbits are circles of constant energy. Euler gains energy, implicit Euler loses it, RK4 drifts slowly, and the implicit midpoint keeps it exactly."),
    //: 05a-damped-spring-c0.5.json: title
    QT_TRANSLATE_NOOP("Gallery", "Damped spring, c = 0.5"),
    //: 05a-damped-spring-c0.5.json: description
    QT_TRANSLATE_NOOP("Gallery", "A mass on a spring with damping c = 0.5, k = m = 1: under-damped: it oscillates while it decays (c² < 4km). Change c to move between the three regimes."),
    //: 05b-damped-spring-c2.json: title
    QT_TRANSLATE_NOOP("Gallery", "Damped spring, c = 2"),
    //: 05b-damped-spring-c2.json: description
    QT_TRANSLATE_NOOP("Gallery", "A mass on a spring with damping c = 2, k = m = 1: critically damped: the fastest return without overshoot (c² = 4km). Change c to move between the three regimes."),
    //: 05c-damped-spring-c5.json: title
    QT_TRANSLATE_NOOP("Gallery", "Damped spring, c = 5"),
    //: 05c-damped-spring-c5.json: description
    QT_TRANSLATE_NOOP("Gallery", "A mass on a spring with damping c = 5, k = m = 1: over-damped: it creeps back without oscillating (c² > 4km). Change c to move between the three regimes."),
    //: 06-pendulum.json: title
    QT_TRANSLATE_NOOP("Gallery", "Pendulum: centres, saddles and the separatrix"),
    //: 06-pendulum.json: description
    QT_TRANSLATE_NOOP("Gallery", "Small swings are nearly harmonic; larger ones slow down; above the separatrix the pendulum goes over the top. Euler's swings grow until it goes over the top when it should not."),
    //: 07-van-der-pol.json: title
    QT_TRANSLATE_NOOP("Gallery", "Van der Pol, μ = 1: a limit cycle"),
    //: 07-van-der-pol.json: description
    QT_TRANSLATE_NOOP("Gallery", "Every trajectory, from inside or outside, winds onto the same closed orbit, of period 6.663. Euler's cycle is visibly larger than the true one at h = 0.05."),
    //: 08-van-der-pol-stiff.json: title
    QT_TRANSLATE_NOOP("Gallery", "Van der Pol, μ = 1000: stiff"),
    //: 08-van-der-pol-stiff.json: description
    QT_TRANSLATE_NOOP("Gallery", "Slow crawls along the cubic nullcline alternate with jumps. Explicit dopri5, even adaptive, needs hundreds of thousands of steps and stops at its step bound; radau5 needs a few hundred."),
    //: 09-lotka-volterra.json: title
    QT_TRANSLATE_NOOP("Gallery", "Lotka–Volterra: predators and prey"),
    //: 09-lotka-volterra.json: description
    QT_TRANSLATE_NOOP("Gallery", "Prey grow, predators eat them, and both come back: the orbits are closed. Euler's orbits spiral outward, breaking the conserved quantity."),
    //: 10-arenstorf.json: title
    QT_TRANSLATE_NOOP("Gallery", "Arenstorf orbit: fixed steps versus adaptive"),
    //: 10-arenstorf.json: description
    QT_TRANSLATE_NOOP("Gallery", "A spacecraft's periodic orbit around the Earth and the Moon. Near the Earth it moves fast and needs tiny steps; far away large ones will do. RK4 at a fixed step that is fine elsewhere flies off; adaptive dopri5 closes the orbit with about 1400 evaluations."),
    //: 11-robertson.json: title
    QT_TRANSLATE_NOOP("Gallery", "Robertson kinetics: the classic stiff benchmark"),
    //: 11-robertson.json: description
    QT_TRANSLATE_NOOP("Gallery", "Three species react on time scales from 1e-5 to 1e11. On log axes y1 falls while y2 rises to its 1e-5 plateau then decays. radau5 needs a few hundred steps to reach t = 1e11."),
    //: 12-saddle.json: title
    QT_TRANSLATE_NOOP("Gallery", "Saddle"),
    //: 12-saddle.json: description
    QT_TRANSLATE_NOOP("Gallery", "One direction repels, the other attracts: trajectories come in along the y axis and leave along the x axis. Start a seed just off the stable axis and watch it leave along the unstable one."),
    //: 13-spiral-sink.json: title
    QT_TRANSLATE_NOOP("Gallery", "Spiral sink (stable focus)"),
    //: 13-spiral-sink.json: description
    QT_TRANSLATE_NOOP("Gallery", "Complex eigenvalues with negative real part: every trajectory spirals into the origin. Euler at h = 0.2 spirals in too, but on a different curve than RK4."),
    //: 14-center.json: title
    QT_TRANSLATE_NOOP("Gallery", "Centre: closed ellipses"),
    //: 14-center.json: description
    QT_TRANSLATE_NOOP("Gallery", "Purely imaginary eigenvalues: the orbits x² + 2y² = c are closed. Euler opens them into spirals; the implicit midpoint keeps them closed."),
    //: 15-drawn-field.json: title
    QT_TRANSLATE_NOOP("Gallery", "A field drawn by hand"),
    //: 15-drawn-field.json: description
    QT_TRANSLATE_NOOP("Gallery", "Two strokes: a loop and a straight current. Near a stroke the flow follows it; far from both it stops. Draw your own with the brush."),
    //: 16-discontinuous.json: title
    QT_TRANSLATE_NOOP("Gallery", "A discontinuous field: the step size collapses"),
    //: 16-discontinuous.json: description
    QT_TRANSLATE_NOOP("Gallery", "y' = -sign(y): the flow pushes every point onto the line y = 0 and then chatters across it. An adaptive method asked for an accuracy it cannot reach at the jump shrinks its step to hmin and gives up; fixed steps zig-zag."),
    //: 17-fitzhugh-nagumo.json: title
    QT_TRANSLATE_NOOP("Gallery", "FitzHugh–Nagumo: a neuron that fires"),
    //: 17-fitzhugh-nagumo.json: description
    QT_TRANSLATE_NOOP("Gallery", "A fast voltage and a slow recovery variable: with the input current I = 0.5 the neuron fires periodically on a relaxation cycle. Every start ends on the same cycle."),
    //: 18-brusselator.json: title
    QT_TRANSLATE_NOOP("Gallery", "Brusselator: a chemical clock"),
    //: 18-brusselator.json: description
    QT_TRANSLATE_NOOP("Gallery", "For b > 1 + a² the equilibrium (a, b/a) is unstable and the concentrations oscillate on a limit cycle. Every start ends on the same cycle, inside or outside it."),
    //: 19-stiff-spring-chain.json: title
    QT_TRANSLATE_NOOP("Gallery", "A stiff spring chain: explicit methods explode"),
    //: 19-stiff-spring-chain.json: description
    QT_TRANSLATE_NOOP("Gallery", "Eight masses hang from a pinned end on springs of stiffness 100000 N/m, stepped at the animation rate h = 1/60 s. Every explicit method, even RK4, is far past its stability limit and explodes; implicit Euler in the reduced sparse form swings down and stays put, losing energy instead of gaining it."),
    //: 20-cloth.json: title
    QT_TRANSLATE_NOOP("Gallery", "A cloth of 400 particles"),
    //: 20-cloth.json: description
    QT_TRANSLATE_NOOP("Gallery", "A 20 × 20 sheet of masses and springs pinned at three points of its top edge falls under gravity. Implicit Euler in the reduced sparse form takes animation-sized steps, each costing about as much as the cloth has springs."),
    //: 21-bouncing-ball.json: title
    QT_TRANSLATE_NOOP("Gallery", "A bouncing ball: impacts are events"),
    //: 21-bouncing-ball.json: description
    QT_TRANSLATE_NOOP("Gallery", "A ball dropped from 1 m bounces on the floor with restitution 0.8. Each impact is located on the step's interpolant, the velocity is reflected and the integration restarts there, so the bounce times match the closed form whatever the step."),
};

} // namespace fieldlab
