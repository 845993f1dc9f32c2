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
    //: 01-euler-spiral.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space to play one turn (t = 2π). Then, in the Integrators dock, set Euler's h to 0.05 and then 0.01; drag the seed out to (2, 0)."),
    //: 01-euler-spiral.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Each Euler step multiplies the radius by √(1 + h²): after one turn at h = 0.1 Euler ends at radius 1.37, outside the dashed circle, and implicit Euler inside at 0.73 (= 1/1.37). RK4 and the implicit midpoint stay on the circle. Euler's gap r − 1 is 0.37, 0.17 and 0.03 at h = 0.1, 0.05 and 0.01: it shrinks with h but never closes, and it is the same in proportion for every seed."),
    //: 02-decay-stability.json: title
    QT_TRANSLATE_NOOP("Gallery", "Decay: the limits 1/k and 2/k"),
    //: 02-decay-stability.json: description
    QT_TRANSLATE_NOOP("Gallery", "x' = 1, y' = -ky with k = 1: the horizontal axis is time, so each curve is y(t). Euler is monotone for h below 1/k, flips sign between 1/k and 2/k, and diverges past 2/k; implicit Euler never does."),
    //: 02-decay-stability.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and watch the four curves leave y = 1. Then set the first Euler's h to 1 (= 1/k) and then to 2 (= 2/k); finally drag the k slider to 2."),
    //: 02-decay-stability.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Each Euler step multiplies y by 1 − kh: 0.5 at h = 0.5, a monotone decay; −0.5 at h = 1.5, past 1/k = 1, so the sign flips every step yet it decays; −1.5 at h = 2.5, past 2/k = 2, so it flips and grows (5.06 at t = 10, off the picture). At h = 1/k y drops to 0 in one step; at h = 2/k it flips between +1 and −1 for ever. Implicit Euler multiplies by 1/(1 + kh) = 0.29 at h = 2.5: stable at every h. At k = 2 the limits halve and h = 1.5 diverges too."),
    //: 03-stiff-drift.json: title
    QT_TRANSLATE_NOOP("Gallery", "Stiff drift: nothing happens, yet explicit steps must be tiny"),
    //: 03-stiff-drift.json: description
    QT_TRANSLATE_NOOP("Gallery", "x' = 1, y' = -ky with k = 1000 from y = 0.00001: y stays at zero. Euler is stable only for h below 2/k = 0.002: at h = 0.0021 it grows by 10 % a step and leaves the picture; implicit Euler takes h = 0.1 safely; adaptive dopri5 survives by crawling, radau5 strides."),
    //: 03-stiff-drift.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Set the first Euler's h from 0.0019 to 0.002 (= 2/k) and then to 0.0025; open View ▸ Analysis ▸ Step size to see the steps dopri5 and radau5 choose; then drag the k slider down to 500."),
    //: 03-stiff-drift.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The exact y falls from 0.00001 to 0 within t = 0.005 and nothing happens after that. Euler multiplies y by 1 − kh: −0.9 at h = 0.0019, a zig-zag that dies out; −1.1 at h = 0.0021, 10 % growth a step that leaves the picture after 8 steps (t = 0.017). Implicit Euler strides to t = 1 in 10 steps of 0.1. Adaptive dopri5 survives but its h is held near its stability limit 3.3/k: 306 steps; radau5 needs 9. At k = 500 the limit 2/k is 0.004 and both Euler rows are stable."),
    //: 04-harmonic-energy.json: title
    QT_TRANSLATE_NOOP("Gallery", "Harmonic oscillator: energy drift per method"),
    //: 04-harmonic-energy.json: description
    QT_TRANSLATE_NOOP("Gallery", "x'' = -x: the exact orbits are circles of constant energy. Euler gains energy, implicit Euler loses it, RK4 drifts slowly, and the implicit midpoint keeps it exactly."),
    //: 04-harmonic-energy.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and let it run to t = 30; open View ▸ Analysis ▸ Invariant to see each method's energy against t. Then set Euler's h to 0.025 and the implicit midpoint's to 1."),
    //: 04-harmonic-energy.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Each Euler step multiplies the energy by 1 + h²: after 600 steps of 0.05 it is 4.5 times larger (the amplitude 2.1 times); implicit Euler divides it by as much (amplitude 0.47). RK4 at h = 0.3 loses only 0.1 % in its 100 steps, and the implicit midpoint keeps the energy exactly, even at h = 1. At h = 0.025 Euler's energy grows 2.1 times instead of 4.5: the drift halves in the exponent."),
    //: 05a-damped-spring-c0.5.json: title
    QT_TRANSLATE_NOOP("Gallery", "Damped spring, c = 0.5"),
    //: 05a-damped-spring-c0.5.json: description
    QT_TRANSLATE_NOOP("Gallery", "A mass on a spring with damping c = 0.5, k = m = 1: under-damped: it oscillates while it decays (c² < 4km). Change c to move between the three regimes."),
    //: 05a-damped-spring-c0.5.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Drag a seed anywhere: every start spirals in. Then type c = 2 and then c = 5 in the Parameters box (or open the next two lessons), and back to 0.5."),
    //: 05a-damped-spring-c0.5.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "c² = 0.25 < 4km = 4: the eigenvalues −0.25 ± 0.97i make a spiral, one turn every 2π/0.97 = 6.5 s, the amplitude shrinking to 0.2 of itself each turn (e^(−0.25 · 6.5)). Euler at h = 0.1 damps too little, |1 + hλ| = 0.980 a step against the true e^(−0.025) = 0.975, and lags outside the dashed exact curve; RK4 sits on it."),
    //: 05b-damped-spring-c2.json: title
    QT_TRANSLATE_NOOP("Gallery", "Damped spring, c = 2"),
    //: 05b-damped-spring-c2.json: description
    QT_TRANSLATE_NOOP("Gallery", "A mass on a spring with damping c = 2, k = m = 1: critically damped: the fastest return without overshoot (c² = 4km). Change c to move between the three regimes."),
    //: 05b-damped-spring-c2.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Type c = 1 and then c = 3 in the Parameters box and compare with c = 2; drag the seed at (−1, 1) to (−1, 2)."),
    //: 05b-damped-spring-c2.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "c² = 4km: the double eigenvalue −1 gives x(t) = (x0 + (v0 + x0) t) e^(−t), the fastest return without overshoot. From (1, 0) x stays positive and is down to 0.04 at t = 5. The seed (−1, 1) lies on the eigenvector v = −x and comes straight in along it; from (−1, 2) it crosses x = 0 once, at t = 1, and never again. At c = 1 the curve from (1, 0) overshoots to x = −0.16 and spirals in; at c = 3 it creeps in more slowly than at c = 2."),
    //: 05c-damped-spring-c5.json: title
    QT_TRANSLATE_NOOP("Gallery", "Damped spring, c = 5"),
    //: 05c-damped-spring-c5.json: description
    QT_TRANSLATE_NOOP("Gallery", "A mass on a spring with damping c = 5, k = m = 1: over-damped: it creeps back without oscillating (c² > 4km). Change c to move between the three regimes."),
    //: 05c-damped-spring-c5.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Then set Euler's h to 0.5 in the Integrators dock, and back to 0.1."),
    //: 05c-damped-spring-c5.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "c² = 25 > 4km = 4: two real eigenvalues, −0.21 and −4.79. Each trajectory first falls fast onto the slow line v = −0.21x, then creeps along it into the origin without oscillating. At h = 0.5 Euler is past 2/4.79 = 0.42 for the fast eigenvalue: its curve zig-zags and grows 1.4 times a step although the true motion is a creep. Strong damping makes the problem stiff."),
    //: 06-pendulum.json: title
    QT_TRANSLATE_NOOP("Gallery", "Pendulum: centres, saddles and the separatrix"),
    //: 06-pendulum.json: description
    QT_TRANSLATE_NOOP("Gallery", "Small swings are nearly harmonic; larger ones slow down; above the separatrix the pendulum goes over the top. Euler's swings grow until it goes over the top when it should not."),
    //: 06-pendulum.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Turn on View ▸ Equilibria and View ▸ Manifolds of saddles to draw the separatrix; drag the seed at (3.1, 0) toward the saddle at (π, 0); then set Euler's h to 0.002."),
    //: 06-pendulum.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "RK4's swing from θ = 0.5 takes 2.04 s, close to a spring's 2π/√(g/L) = 2.01 s; from θ = 2.5 it takes 3.30 s, and from θ = 3.1, just below the saddle, 6.72 s. The seed (−6.2, 7) is above the separatrix (ω = 2√(g/L) = 6.26 at the bottom) and goes over the top for ever. Euler at h = 0.02 gains energy every swing: from 0.5 its swing has grown to 1.2 by t = 10, and from 2.5 and 3.1 it goes over the top, which the pendulum never does. At h = 0.002 the swings grow only to 0.54 and 2.68."),
    //: 07-van-der-pol.json: title
    QT_TRANSLATE_NOOP("Gallery", "Van der Pol, μ = 1: a limit cycle"),
    //: 07-van-der-pol.json: description
    QT_TRANSLATE_NOOP("Gallery", "Every trajectory, from inside or outside, winds onto the same closed orbit, of period 6.663. Euler's cycle is visibly larger than the true one at h = 0.05."),
    //: 07-van-der-pol.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Drag either seed anywhere, inside the cycle or outside; turn on View ▸ Periods of closed orbits and View ▸ Nullclines. Then set Euler's h to 0.01."),
    //: 07-van-der-pol.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Every start winds onto one closed orbit, which crosses the x axis at x = ±2.01 and has the period T = 6.663 (the label beside a seed). The origin is an unstable focus: the seed at (0.1, 0) spirals out of it onto the cycle. Euler's cycle at h = 0.05 is larger, reaching x = 2.11; at h = 0.01 it reaches 2.03."),
    //: 08-van-der-pol-stiff.json: title
    QT_TRANSLATE_NOOP("Gallery", "Van der Pol, μ = 1000: stiff"),
    //: 08-van-der-pol-stiff.json: description
    QT_TRANSLATE_NOOP("Gallery", "Slow crawls along the cubic nullcline alternate with jumps. Explicit dopri5, even adaptive, needs hundreds of thousands of steps and stops at its step bound; radau5 needs a few hundred."),
    //: 08-van-der-pol-stiff.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and read the Steps and f evals columns of the Integrators dock. Then type mu = 10 in the Parameters box and read them again; open View ▸ Analysis ▸ Step size."),
    //: 08-van-der-pol-stiff.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "x creeps from 2 down to 1 close to y = 0, then jumps to −2 within a fraction of a time unit (y reaches ±1333 on the way), and back: one cycle takes about (3 − 2 ln 2) μ = 1614. radau5 reaches t = 3000 in 517 steps, its h growing to 191 on the slow parts, and implicit Euler in 3205. dopri5 stops at its 20,000-step bound at t = 22 (status max-steps): stability holds its h below 0.0044 even where nothing moves. At μ = 10 the same 20,000 steps take dopri5 to t = 1466."),
    //: 09-lotka-volterra.json: title
    QT_TRANSLATE_NOOP("Gallery", "Lotka–Volterra: predators and prey"),
    //: 09-lotka-volterra.json: description
    QT_TRANSLATE_NOOP("Gallery", "Prey grow, predators eat them, and both come back: the orbits are closed. Euler's orbits spiral outward, breaking the conserved quantity."),
    //: 09-lotka-volterra.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Turn on View ▸ Equilibria and drag a seed toward the centre at (1, 0.5), then far from it; then set Euler's h to 0.01."),
    //: 09-lotka-volterra.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Around the centre (γ/δ, α/β) = (1, 0.5) every orbit is closed: the prey x peak first and the predators y a quarter of a turn later, one turn every 8.0 for the seed (1, 1). RK4 at h = 0.1 closes every orbit: the conserved δx − γ ln x + βy − α ln y keeps 7 digits. Euler at h = 0.05 spirals outward and raises it from 2.33 to 2.60 by t = 25 from (1, 1); at h = 0.01 only to 2.37."),
    //: 10-arenstorf.json: title
    QT_TRANSLATE_NOOP("Gallery", "Arenstorf orbit: fixed steps versus adaptive"),
    //: 10-arenstorf.json: description
    QT_TRANSLATE_NOOP("Gallery", "A spacecraft's periodic orbit around the Earth and the Moon. Near the Earth it moves fast and needs tiny steps; far away large ones will do. RK4 at a fixed step that is fine elsewhere flies off; adaptive dopri5 closes the orbit with about 1400 evaluations."),
    //: 10-arenstorf.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and follow the craft from its start at (0.994, 0), 0.006 from the Moon at (0.988, 0), round the Earth at (−0.012, 0). Turn on View ▸ Step markers; then set RK4's h to 0.001 and compare its f evals with dopri5's."),
    //: 10-arenstorf.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "dopri5 closes the orbit at t = 17.065, one period, with 1443 f evaluations (216 accepted and 24 rejected steps; Hairer's own code takes 1430): its steps shrink to 0.0001 beside the Moon and grow to 0.18 far from it. RK4 at h = 0.01 spends 6828 evaluations and loses the orbit at its start beside the Moon, is flung round and round the Earth and leaves the picture, ending at (−14.7, −6.4); at h = 0.001 it closes the orbit to 0.005, for 68,264 evaluations, 47 times dopri5's."),
    //: 10-arenstorf.json: marks[0].label
    QT_TRANSLATE_NOOP("Gallery", "Earth"),
    //: 10-arenstorf.json: marks[1].label
    QT_TRANSLATE_NOOP("Gallery", "Moon"),
    //: 11-robertson.json: title
    QT_TRANSLATE_NOOP("Gallery", "Robertson kinetics: the classic stiff benchmark"),
    //: 11-robertson.json: description
    QT_TRANSLATE_NOOP("Gallery", "Three species react on time scales from 1e-5 to 1e11. On log axes y1 falls while y2 rises to its 1e-5 plateau then decays. radau5 needs a few hundred steps to reach t = 1e11."),
    //: 11-robertson.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space: the frames are geometric, 20 a decade from t = 1e-6, so every decade of t takes the same time on screen and Frame ▶ steps a twentieth of a decade. Open View ▸ Analysis ▸ Step size to see h grow over 16 decades, and compare the Steps columns of the two rows."),
    //: 11-robertson.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Along the curve y1 (horizontal) falls from 1 toward 2.08e-8 while y2 (vertical) rises to its plateau of 3.65e-5 and then decays, to 8.33e-14 at t = 1e11, the published values. radau5 gets there in 208 steps, h growing from 1e-6 to 3e10; implicit Euler at rtol 1e-3 needs 527 steps and 11,391 f evaluations, and ends 4 % off (y1 = 2.17e-8)."),
    //: 12-saddle.json: title
    QT_TRANSLATE_NOOP("Gallery", "Saddle"),
    //: 12-saddle.json: description
    QT_TRANSLATE_NOOP("Gallery", "One direction repels, the other attracts: trajectories come in along the y axis and leave along the x axis. Start a seed just off the stable axis and watch it leave along the unstable one."),
    //: 12-saddle.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Drag the seed at (0.01, 1.8) onto the y axis, then just across it; turn on View ▸ Manifolds of saddles. Then drag the lambda slider to 2."),
    //: 12-saddle.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "x grows as e^t and y falls as e^(−t), so xy stays constant: the orbits are hyperbolas. From (0.01, 1.8) RK4 ends at x = 0.55 (0.01 e^4) and y = 0.033; Euler lags at x = 0.45 (0.01 × 1.1^40). The seeds at x = ±0.01 leave in opposite directions, and a seed exactly on the y axis runs into the saddle. At lambda = 2 they leave twice as fast."),
    //: 13-spiral-sink.json: title
    QT_TRANSLATE_NOOP("Gallery", "Spiral sink (stable focus)"),
    //: 13-spiral-sink.json: description
    QT_TRANSLATE_NOOP("Gallery", "Complex eigenvalues with negative real part: every trajectory spirals into the origin. Euler at h = 0.2 spirals in too, but on a different curve than RK4."),
    //: 13-spiral-sink.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Set Euler's h to 0.4 and then 0.1; then drag the a slider to 0 (a centre) and type a = −0.1 in the Parameters box (a source)."),
    //: 13-spiral-sink.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The eigenvalues −0.2 ± i turn the state once every 2π = 6.3 while the radius falls as e^(−0.2t), to 0.018 of itself by t = 20. Euler at h = 0.2 shrinks the radius by |1 + hλ| = 0.981 a step against the true e^(−0.04) = 0.961: it spirals in half as fast. At h = 0.4, |1 + hλ| = 1.003 > 1: Euler spirals out of a sink."),
    //: 14-center.json: title
    QT_TRANSLATE_NOOP("Gallery", "Centre: closed ellipses"),
    //: 14-center.json: description
    QT_TRANSLATE_NOOP("Gallery", "Purely imaginary eigenvalues: the orbits x² + 2y² = c are closed. Euler opens them into spirals; the implicit midpoint keeps them closed."),
    //: 14-center.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Set the implicit midpoint's h to 0.5 and then 1; set Euler's h to 0.01; drag a seed."),
    //: 14-center.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The eigenvalues ±i√2 give the ellipses x² + 2y² = c, one turn every 2π/√2 = 4.44 (3.4 turns by t = 15). Euler multiplies x² + 2y² by 1 + 2h² a step: 4.5 times after 300 steps of 0.05, so the outer orbit leaves the picture. The implicit midpoint keeps x² + 2y² exactly at any h, even 1, where only its phase lags; RK4 at h = 0.1 loses 5 parts in a million a turn."),
    //: 15-drawn-field.json: title
    QT_TRANSLATE_NOOP("Gallery", "A field drawn by hand"),
    //: 15-drawn-field.json: description
    QT_TRANSLATE_NOOP("Gallery", "Two strokes: a loop and a straight current. Near a stroke the flow follows it; far from both it stops. Draw your own with the brush."),
    //: 15-drawn-field.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Drag a seed onto a stroke and then far from both; press D and paint a stroke of your own, E to erase one, S to place seeds again."),
    //: 15-drawn-field.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Within about the radius 0.6 of a stroke the flow runs along it at speed 1; far from both strokes the field is zero, and the seed at (0, 0) does not move. RK4 at h = 0.05 goes round the loop of radius 1.5 on it; Euler at h = 0.2 cuts outside at every turn and drifts off it, out to x = 2.2. The seed on the straight current is carried along it out of the picture, and slows to a stop at x = 5.1, past the stroke's end at x = 4."),
    //: 16-discontinuous.json: title
    QT_TRANSLATE_NOOP("Gallery", "A discontinuous field: the step size collapses"),
    //: 16-discontinuous.json: description
    QT_TRANSLATE_NOOP("Gallery", "y' = -sign(y): the flow pushes every point onto the line y = 0 and then chatters across it. An adaptive method asked for an accuracy it cannot reach at the jump shrinks its step to hmin and gives up; fixed steps zig-zag."),
    //: 16-discontinuous.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space with the step markers on and read dopri5's status in the Integrators dock. Then set dopri5's tolerance to 1e-3, and drag a seed up or down."),
    //: 16-discontinuous.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Each seed reaches y = 0 at t = |y0| (t = 1 and 0.7) and should then stay on the line, where the field jumps between −1 and +1. dopri5 at tolerance 1e-9 shrinks its step to hmin = 1e-6 at the jump and stops there: step-underflow at t = 0.999999 and 0.699999. At 1e-3 it accepts the error and reaches t = 3 (43 steps, 12 rejected), wobbling within 0.003 of the line. Euler at h = 0.07 jumps across the line every step, zig-zagging within 0.05 of it; RK4 hovers 0.02 off it."),
    //: 17-fitzhugh-nagumo.json: title
    QT_TRANSLATE_NOOP("Gallery", "FitzHugh–Nagumo: a neuron that fires"),
    //: 17-fitzhugh-nagumo.json: description
    QT_TRANSLATE_NOOP("Gallery", "A fast voltage and a slow recovery variable: with the input current I = 0.5 the neuron fires periodically on a relaxation cycle. Every start ends on the same cycle."),
    //: 17-fitzhugh-nagumo.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space; turn on View ▸ Nullclines and View ▸ Periods of closed orbits. Then drag the I slider (the input current) to 0, to 1 and to 1.5."),
    //: 17-fitzhugh-nagumo.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "At I = 0.5 both starts end on one relaxation cycle: v jumps between −1.97 and +1.85, riding the cubic nullcline w = v − v³/3 + I, one spike every T = 39.5. Below I = 0.33 the neuron rests at a stable equilibrium (v = −1.20 at I = 0); above I = 1.42 it is held excited (v = 1.03 at I = 1.5); in between it fires (T = 36.7 at I = 1). Euler at h = 0.1 keeps nearly the same cycle (T = 39.5)."),
    //: 18-brusselator.json: title
    QT_TRANSLATE_NOOP("Gallery", "Brusselator: a chemical clock"),
    //: 18-brusselator.json: description
    QT_TRANSLATE_NOOP("Gallery", "For b > 1 + a² the equilibrium (a, b/a) is unstable and the concentrations oscillate on a limit cycle. Every start ends on the same cycle, inside or outside it."),
    //: 18-brusselator.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space; turn on View ▸ Equilibria and View ▸ Periods of closed orbits. Drag the b slider below 2 (= 1 + a²) and back up to 3; drag a seed inside and outside the cycle."),
    //: 18-brusselator.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "At b = 3 the equilibrium (a, b/a) = (1, 3) is an unstable focus and both starts end on one cycle, x between 0.37 and 3.75, of period T = 7.16. Lower b and the cycle shrinks (T = 6.58 at b = 2.5); below b = 2 it is gone and every trajectory spirals into the equilibrium (1, b)."),
    //: 19-stiff-spring-chain.json: title
    QT_TRANSLATE_NOOP("Gallery", "A stiff spring chain: explicit methods explode"),
    //: 19-stiff-spring-chain.json: description
    QT_TRANSLATE_NOOP("Gallery", "Eight masses hang from a pinned end on springs of stiffness 100000 N/m, stepped at the animation rate h = 1/60 s. Every explicit method, even RK4, is far past its stability limit and explodes; implicit Euler in the reduced sparse form swings down and stays put, losing energy instead of gaining it."),
    //: 19-stiff-spring-chain.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Uncheck the first two rows to watch the implicit ones alone; then check RK4 again and set its h to 0.004, then 0.006; set Euler's h to 0.001."),
    //: 19-stiff-spring-chain.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The chain's fastest mode rings at about 2√(k/m) = 630 rad/s, so h = 1/60 s is 10 times past RK4's limit: Euler and RK4 end non-finite (RK4 at t = 1.02). RK4 is stable below 2.83/630 = 0.0045 (at 0.004 it swings like the implicit rows; at 0.006 it still explodes, at t = 1.39). Euler has no stable step on an undamped spring: even at h = 0.001 it explodes, at t = 2.34. Both implicit Euler rows, full Newton and the course's single linearised step (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f0 + h ∂f/∂x v0), swing the chain down like a pendulum in 180 steps each, and the swing dies away: they lose energy instead of gaining it."),
    //: 20-cloth.json: title
    QT_TRANSLATE_NOOP("Gallery", "A cloth of 400 particles"),
    //: 20-cloth.json: description
    QT_TRANSLATE_NOOP("Gallery", "A 20 × 20 sheet of masses and springs pinned at three points of its top edge falls under gravity. Implicit Euler in the reduced sparse form takes animation-sized steps, each costing about as much as the cloth has springs."),
    //: 20-cloth.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space. Click Add integrator in the Integrators dock: a second row, RK4 at h = 1/30, races the same cloth. Then set that row's h to 0.01."),
    //: 20-cloth.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The sheet falls from its three pins and sags between them. Implicit Euler takes 90 steps of 1/30 s, each one sparse solve of (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f0 + h ∂f/∂x v0) over the 1482 springs (90 factorisations). RK4 at the same h = 1/30 is past its stability limit: the cloth tears apart and the run ends non-finite at t = 2.9. At h = 0.01 RK4 is stable, 300 steps: these springs are soft; the stiff chain of lesson 19 would need h 20 times smaller."),
    //: 21-bouncing-ball.json: title
    QT_TRANSLATE_NOOP("Gallery", "A bouncing ball: impacts are events"),
    //: 21-bouncing-ball.json: description
    QT_TRANSLATE_NOOP("Gallery", "A ball dropped from 1 m bounces on the floor with restitution 0.8. Each impact is located on the step's interpolant, the velocity is reflected and the integration restarts there, so the bounce times match the closed form whatever the step."),
    //: 21-bouncing-ball.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and follow the three balls, one per integrator. Then set RK4's h to 0.2 and Euler's to 0.01."),
    //: 21-bouncing-ball.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The ball hits the floor at t = 0.452, 1.174, 1.752, 2.214 and 2.584 s, leaving each time with 0.8 of its speed, so each bounce rises 0.64 of the last: 0.64, 0.41, 0.26 m. RK4 and dopri5 land on these times at any step, even h = 0.2: each impact is found on the step's interpolant, the velocity reflected and the integration restarted, and a free flight under gravity is a parabola they integrate exactly (both end at the height 0.069 at t = 3). Euler lags each fall and bounces late and high: it ends at 0.49 with h = 0.05, at 0.12 with h = 0.01."),
    //: 22-leapfrog-energy.json: title
    QT_TRANSLATE_NOOP("Gallery", "Leapfrog keeps the energy"),
    //: 22-leapfrog-energy.json: description
    QT_TRANSLATE_NOOP("Gallery", "The pendulum from θ = 1 rad, at rest, for 100 s (48 swings) at one step h = 0.25 for all three methods, each drawn through its own steps, eight a swing. RK4 is the more accurate per step, yet it loses energy every swing and spirals in; Störmer–Verlet (leapfrog) and the Gauss–Legendre method are symplectic: their energy error stays bounded for ever."),
    //: 22-leapfrog-energy.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and let it run to t = 100; open View ▸ Analysis ▸ Invariant to see each method's energy against t. Then set Verlet's h to 0.0625, which costs as many f evaluations as RK4 at 0.25."),
    //: 22-leapfrog-energy.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "RK4's orbit shrinks inward: it loses 8 % of the swing energy E + g/L in its first 10 s and 61 % by t = 100, when it swings to only 0.61 rad. Verlet's energy error wobbles within 14 % of the swing energy, as large in the first ten seconds as in the last and never growing: its orbit is a slightly deformed closed curve. Gauss–Legendre, of order 4, stays within 0.04 %. At h = 0.0625 Verlet's error falls 16-fold, to 0.9 %: order 2, and still bounded."),
    //: 23-adams-start.json: title
    QT_TRANSLATE_NOOP("Gallery", "Adams needs a start and a small step"),
    //: 23-adams-start.json: description
    QT_TRANSLATE_NOOP("Gallery", "x' = 1, y' = −ky with k = 10: the horizontal axis is time, so each curve is y(t). Adams–Bashforth 4 reuses the slopes of its last four steps, one f evaluation a step, but it cannot start alone (its first three steps are RK4's) and it is stable only for hk below 0.3; the Adams–Bashforth–Moulton corrector widens that to 1.285 for a second evaluation."),
    //: 23-adams-start.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and watch the four curves leave y = 1; in the Integrators dock, hover over each Adams run's Steps to see how many of them were its RK4 start. Then set the first AB4's h to 0.03, at its limit 0.3/k."),
    //: 23-adams-start.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "At RK4's step h = 0.1 (hk = 1), AB4's error is multiplied by −2.53 a step, flipping and growing out of the picture: |y| = 1e17 at t = 5. ABM4 at the same step is stable (−7e-7 at t = 5) and RK4 decays to 5e-22 (the exact e^(−50) is 1.9e-22). AB4 at h = 0.025 decays too, for 209 f evaluations against RK4's 200: one a step instead of four, plus 9 for its three RK4 starting steps. At h = 0.03, exactly its limit 0.3/k, AB4 flips between ±9e-5 for ever: its root −1 neither grows nor decays."),
    //: 24-robertson-bdf.json: title
    QT_TRANSLATE_NOOP("Gallery", "BDF against radau5 on Robertson"),
    //: 24-robertson-bdf.json: description
    QT_TRANSLATE_NOOP("Gallery", "The Robertson kinetics of lesson 11, solved side by side at the same tolerance by the two stiff methods: bdf, the variable-order multistep method of Gear, LSODE and CVODE, and radau5, the implicit Runge–Kutta method. Both reach the published values at t = 1e11; bdf takes more steps, each much cheaper."),
    //: 24-robertson-bdf.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space: the frames are geometric, 20 a decade from t = 1e-6, as in lesson 11. Open View ▸ Analysis ▸ Step size on log axes to see how each method grows its step over 16 decades, and compare the Steps and f evals columns of the two rows."),
    //: 24-robertson-bdf.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The two curves lie on each other and end at the published y1 = 2.08e-8 and y2 = 8.33e-14. radau5 takes 208 steps and 1,495 f evaluations; bdf takes 1,596 steps and 1,904 f evaluations, fewer than 1.5 a step: one Newton iteration or two on a matrix it factors 189 times from 32 Jacobians. Its order changes 42 times between 1 and 5, and its step grows in plateaus: it changes h only when that gains 1.5 times, to keep its factorisation."),
    //: 25-arenstorf-dop853.json: title
    QT_TRANSLATE_NOOP("Gallery", "Arenstorf orbit at 1e-10: the 8th-order pair"),
    //: 25-arenstorf-dop853.json: description
    QT_TRANSLATE_NOOP("Gallery", "The Arenstorf orbit again, asked to a tolerance of 1e-10. dop853, Dormand and Prince's 8th-order pair as in Hairer's DOP853, pays 12 evaluations a step where dopri5 pays 6, and still needs fewer in all: its steps are nearly five times longer."),
    //: 25-arenstorf-dop853.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and follow the two craft round the Earth and the Moon; the step markers are on, one dot a step. Compare the two runs' f evals. Then set both tolerances to 1e-6 and compare again."),
    //: 25-arenstorf-dop853.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "dop853 closes the orbit with 3196 f evaluations: 176 accepted and 61 rejected steps of 12 evaluations (11 for a rejected one), and 3 more on each step that holds a frame, for its order-7 dense output. dopri5 takes 841 steps of 6 and 5060 evaluations, 1.6 times as many, and ends farther from its start (1.6e-8 against 5.5e-9). Its dots crowd along the curve while dop853's lie far apart. At 1e-6 the 8th order no longer pays: dopri5 needs 986 evaluations, dop853 1200."),
    //: 25-arenstorf-dop853.json: marks[0].label
    QT_TRANSLATE_NOOP("Gallery", "Earth"),
    //: 25-arenstorf-dop853.json: marks[1].label
    QT_TRANSLATE_NOOP("Gallery", "Moon"),
    //: 26-lorenz-3d.json: title
    QT_TRANSLATE_NOOP("Gallery", "Lorenz in 3-D: RK4 and dopri5 part ways"),
    //: 26-lorenz-3d.json: description
    QT_TRANSLATE_NOOP("Gallery", "The Lorenz system (σ = 10, ρ = 28, β = 8/3) in its own three dimensions: RK4 at h = 0.01 and dopri5 at a tolerance of 1e-9 start from the same seed (1, 1, 1). Both are accurate methods, and for 15 time units they draw one curve; then they part ways, each on its own wing of the butterfly."),
    //: 26-lorenz-3d.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space to play the race. Drag on the picture to turn the box, use the wheel to come nearer, and press 1, 2 or 3 to look along an axis (0 puts the camera back). Then halve RK4's h to 0.005 and play again."),
    //: 26-lorenz-3d.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "The two runs stay within 0.1 of each other up to t = 15 (they are 0.014 apart at t = 15), are 0.66 apart at t = 20 and 16 apart on average after t = 25, the size of the attractor: the gap grows about tenfold every 4 time units, the chaos of the field multiplying every small error. Halving h only moves the parting later. Past it both runs are still on the attractor, but their distance no longer measures either method: the error of a chaotic run means something only up to a finite horizon, before it has grown to the attractor's size."),
    //: 27-robertson-3d.json: title
    QT_TRANSLATE_NOOP("Gallery", "Robertson in 3-D: the slow manifold"),
    //: 27-robertson-3d.json: description
    QT_TRANSLATE_NOOP("Gallery", "Robertson's kinetics of lessons 11 and 24 drawn in its three dimensions: y1, u = 10⁴ y2 (y2 scaled so that the three axes share one scale) and y3, solved by bdf. From the seed (1, 0, 0) the run jumps in a fast transient onto a curve, the slow manifold where the fast reaction is balanced, and then slides along it for 11 decades of time to (0, 0, 1)."),
    //: 27-robertson-3d.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space: the frames are geometric, 20 a decade from t = 1e-6. Drag to turn the box, then press 2 to look along u's axis: the curve becomes a straight line, so it lies in one plane. Open View ▸ Analysis ▸ Step size on log axes to see bdf's step grow along the manifold."),
    //: 27-robertson-3d.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "By t = 0.0046 u has climbed to 0.365 (y2 = 3.65e-5); from t = 0.01 on the run stays on the surface 0.04 y1 = 10⁴ y2 y3 + 3·10⁷ y2² (where y2' = 0) to within 0.02 %, and y1 + y2 + y3 = 1 holds to 1e-13, so the curve lies in a plane. Off the manifold y2 relaxes in under 1e-3 time units while the run takes 1e11 to slide along it: that gap of 14 decades is the stiffness, and the reason an explicit method cannot follow the curve at a step its slow motion would allow."),
    //: 28-cloth-3d.json: title
    QT_TRANSLATE_NOOP("Gallery", "A cloth in 3-D, hanging from two corners"),
    //: 28-cloth-3d.json: description
    QT_TRANSLATE_NOOP("Gallery", "The 20 × 20 sheet of lesson 20 lies flat in space, in the x–z plane, held at the two corners of one edge, and falls in −y: the classic picture of Baraff and Witkin. The state has 2,400 components, six per particle; implicit Euler's reduced system is 1,200 × 1,200 with a 3 × 3 block per spring, and the canvas shows it in 3-D with y up: drag to turn it, press 2 for the front view, y against x."),
    //: 28-cloth-3d.json: what_to_do
    QT_TRANSLATE_NOOP("Gallery", "Press Space and watch the sheet swing down from its two pins and hang. Then click Add integrator in the Integrators dock, set the new row to RK4 at h = 1/30, and compare how the three rows end."),
    //: 28-cloth-3d.json: what_to_look_for
    QT_TRANSLATE_NOOP("Gallery", "Implicit Euler, the course's single linearised step at the frame step h = 1/30 s, takes 204 steps with one factorisation each and stays bounded: the sheet hangs with its lowest point at y = −2.84 m and its top edge sagging to y = 0.82 between the pins. Explicit Euler at the same h amplifies the fastest spring modes at every step and ends non-finite at t = 6.57. RK4, of higher order but past its stability limit too, ends non-finite sooner, at t = 2.93."),
};

} // namespace fieldlab
