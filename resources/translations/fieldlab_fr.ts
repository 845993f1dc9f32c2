<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR" sourcelanguage="en">
<context>
    <name>Gallery</name>
    <message>
        <source>Euler spirals out</source>
        <extracomment>01-euler-spiral.json: title</extracomment>
        <translation>Euler part en spirale vers l’extérieur</translation>
    </message>
    <message>
        <source>The rotation field&apos;s trajectories are circles. Euler leaves every circle outward, whatever h; implicit Euler falls inward; RK4 and the implicit midpoint stay on it.</source>
        <extracomment>01-euler-spiral.json: description</extracomment>
        <translation>Les trajectoires du champ de rotation sont des cercles. La méthode d’Euler explicite quitte chaque cercle vers l’extérieur, quel que soit le pas h&#xa0;; Euler implicite tombe vers l’intérieur&#xa0;; RK4 et le point milieu implicite y restent.</translation>
    </message>
    <message>
        <source>Decay: the limits 1/k and 2/k</source>
        <extracomment>02-decay-stability.json: title</extracomment>
        <translation>Décroissance&#xa0;: les limites 1/k et 2/k</translation>
    </message>
    <message>
        <source>x&apos; = 1, y&apos; = -ky with k = 1: the horizontal axis is time, so each curve is y(t). Euler is monotone for h below 1/k, flips sign between 1/k and 2/k, and diverges past 2/k; implicit Euler never does.</source>
        <extracomment>02-decay-stability.json: description</extracomment>
        <translation>x&apos; = 1, y&apos; = -ky avec k = 1&#xa0;: l’axe horizontal est le temps, chaque courbe est donc y(t). Euler explicite est monotone pour un pas h inférieur à 1/k, change de signe entre 1/k et 2/k et diverge au-delà de 2/k&#xa0;; Euler implicite, jamais.</translation>
    </message>
    <message>
        <source>Stiff drift: nothing happens, yet explicit steps must be tiny</source>
        <extracomment>03-stiff-drift.json: title</extracomment>
        <translation>Dérive raide&#xa0;: il ne se passe rien, et pourtant les pas explicites doivent être minuscules</translation>
    </message>
    <message>
        <source>x&apos; = 1, y&apos; = -ky with k = 1000 from y = 0.00001: y stays at zero. Euler is stable only for h below 2/k = 0.002: at h = 0.0021 it grows by 10 % a step and leaves the picture; implicit Euler takes h = 0.1 safely; adaptive dopri5 survives by crawling, radau5 strides.</source>
        <extracomment>03-stiff-drift.json: description</extracomment>
        <translation>x&apos; = 1, y&apos; = -ky avec k = 1000 depuis y = 0.00001&#xa0;: y reste à zéro. Euler explicite n’est stable que pour un pas h inférieur à 2/k = 0.002&#xa0;: à h = 0.0021, il croît de 10&#xa0;% à chaque pas et sort de l’image&#xa0;; Euler implicite prend h = 0.1 sans danger&#xa0;; dopri5 adaptatif survit en rampant, radau5 avance à grandes enjambées.</translation>
    </message>
    <message>
        <source>Harmonic oscillator: energy drift per method</source>
        <extracomment>04-harmonic-energy.json: title</extracomment>
        <translation>Oscillateur harmonique&#xa0;: la dérive de l’énergie selon la méthode</translation>
    </message>
    <message>
        <source>x&apos;&apos; = -x: the exact orbits are circles of constant energy. Euler gains energy, implicit Euler loses it, RK4 drifts slowly, and the implicit midpoint keeps it exactly.</source>
        <extracomment>04-harmonic-energy.json: description</extracomment>
        <translation>x&apos;&apos; = -x&#xa0;: les orbites exactes sont des cercles d’énergie constante. Euler explicite gagne de l’énergie, Euler implicite en perd, RK4 dérive lentement et le point milieu implicite la conserve exactement.</translation>
    </message>
    <message>
        <source>Damped spring, c = 0.5</source>
        <extracomment>05a-damped-spring-c0.5.json: title</extracomment>
        <translation>Ressort amorti, c = 0.5</translation>
    </message>
    <message>
        <source>A mass on a spring with damping c = 0.5, k = m = 1: under-damped: it oscillates while it decays (c² &lt; 4km). Change c to move between the three regimes.</source>
        <extracomment>05a-damped-spring-c0.5.json: description</extracomment>
        <translation>Une masse sur un ressort avec un amortissement c = 0.5, k = m = 1&#xa0;: régime sous-amorti, elle oscille en s’amortissant (c² &lt; 4km). Changez c pour passer d’un régime à l’autre parmi les trois.</translation>
    </message>
    <message>
        <source>Damped spring, c = 2</source>
        <extracomment>05b-damped-spring-c2.json: title</extracomment>
        <translation>Ressort amorti, c = 2</translation>
    </message>
    <message>
        <source>A mass on a spring with damping c = 2, k = m = 1: critically damped: the fastest return without overshoot (c² = 4km). Change c to move between the three regimes.</source>
        <extracomment>05b-damped-spring-c2.json: description</extracomment>
        <translation>Une masse sur un ressort avec un amortissement c = 2, k = m = 1&#xa0;: régime critique, le retour le plus rapide sans dépassement (c² = 4km). Changez c pour passer d’un régime à l’autre parmi les trois.</translation>
    </message>
    <message>
        <source>Damped spring, c = 5</source>
        <extracomment>05c-damped-spring-c5.json: title</extracomment>
        <translation>Ressort amorti, c = 5</translation>
    </message>
    <message>
        <source>A mass on a spring with damping c = 5, k = m = 1: over-damped: it creeps back without oscillating (c² &gt; 4km). Change c to move between the three regimes.</source>
        <extracomment>05c-damped-spring-c5.json: description</extracomment>
        <translation>Une masse sur un ressort avec un amortissement c = 5, k = m = 1&#xa0;: régime sur-amorti, elle revient lentement sans osciller (c² &gt; 4km). Changez c pour passer d’un régime à l’autre parmi les trois.</translation>
    </message>
    <message>
        <source>Pendulum: centres, saddles and the separatrix</source>
        <extracomment>06-pendulum.json: title</extracomment>
        <translation>Pendule&#xa0;: centres, cols et séparatrice</translation>
    </message>
    <message>
        <source>Small swings are nearly harmonic; larger ones slow down; above the separatrix the pendulum goes over the top. Euler&apos;s swings grow until it goes over the top when it should not.</source>
        <extracomment>06-pendulum.json: description</extracomment>
        <translation>Les petites oscillations sont presque harmoniques&#xa0;; les plus grandes ralentissent&#xa0;; au-dessus de la séparatrice, le pendule fait le tour complet. Avec Euler explicite, les oscillations grandissent jusqu’à ce qu’il fasse le tour alors qu’il ne le devrait pas.</translation>
    </message>
    <message>
        <source>Van der Pol, μ = 1: a limit cycle</source>
        <extracomment>07-van-der-pol.json: title</extracomment>
        <translation>Van der Pol, μ = 1&#xa0;: un cycle limite</translation>
    </message>
    <message>
        <source>Every trajectory, from inside or outside, winds onto the same closed orbit, of period 6.663. Euler&apos;s cycle is visibly larger than the true one at h = 0.05.</source>
        <extracomment>07-van-der-pol.json: description</extracomment>
        <translation>Chaque trajectoire, de l’intérieur comme de l’extérieur, s’enroule sur la même orbite fermée, de période 6.663. Le cycle d’Euler explicite est visiblement plus grand que le vrai avec un pas h = 0.05.</translation>
    </message>
    <message>
        <source>Van der Pol, μ = 1000: stiff</source>
        <extracomment>08-van-der-pol-stiff.json: title</extracomment>
        <translation>Van der Pol, μ = 1000&#xa0;: un problème raide</translation>
    </message>
    <message>
        <source>Slow crawls along the cubic nullcline alternate with jumps. Explicit dopri5, even adaptive, needs hundreds of thousands of steps and stops at its step bound; radau5 needs a few hundred.</source>
        <extracomment>08-van-der-pol-stiff.json: description</extracomment>
        <translation>De lentes reptations le long de l’isocline nulle cubique alternent avec des sauts. dopri5, explicite, même adaptatif, demande des centaines de milliers de pas et s’arrête à sa limite de pas&#xa0;; radau5 en demande quelques centaines.</translation>
    </message>
    <message>
        <source>Lotka–Volterra: predators and prey</source>
        <extracomment>09-lotka-volterra.json: title</extracomment>
        <translation>Lotka–Volterra&#xa0;: prédateurs et proies</translation>
    </message>
    <message>
        <source>Prey grow, predators eat them, and both come back: the orbits are closed. Euler&apos;s orbits spiral outward, breaking the conserved quantity.</source>
        <extracomment>09-lotka-volterra.json: description</extracomment>
        <translation>Les proies croissent, les prédateurs les mangent, et les deux reviennent&#xa0;: les orbites sont fermées. Les orbites d’Euler explicite partent en spirale vers l’extérieur et brisent la quantité conservée.</translation>
    </message>
    <message>
        <source>Arenstorf orbit: fixed steps versus adaptive</source>
        <extracomment>10-arenstorf.json: title</extracomment>
        <translation>Orbite d’Arenstorf&#xa0;: pas fixe contre pas adaptatif</translation>
    </message>
    <message>
        <source>A spacecraft&apos;s periodic orbit around the Earth and the Moon. Near the Earth it moves fast and needs tiny steps; far away large ones will do. RK4 at a fixed step that is fine elsewhere flies off; adaptive dopri5 closes the orbit with about 1400 evaluations.</source>
        <extracomment>10-arenstorf.json: description</extracomment>
        <translation>L’orbite périodique d’un vaisseau autour de la Terre et de la Lune. Près de la Terre, il va vite et demande des pas minuscules&#xa0;; au loin, de grands pas suffisent. RK4 à un pas fixe qui convient ailleurs s’envole&#xa0;; dopri5 adaptatif referme l’orbite avec environ 1400 évaluations.</translation>
    </message>
    <message>
        <source>Robertson kinetics: the classic stiff benchmark</source>
        <extracomment>11-robertson.json: title</extracomment>
        <translation>Cinétique de Robertson&#xa0;: le problème raide de référence</translation>
    </message>
    <message>
        <source>Three species react on time scales from 1e-5 to 1e11. On log axes y1 falls while y2 rises to its 1e-5 plateau then decays. radau5 needs a few hundred steps to reach t = 1e11.</source>
        <extracomment>11-robertson.json: description</extracomment>
        <translation>Trois espèces réagissent sur des échelles de temps de 1e-5 à 1e11. Sur des axes logarithmiques, y1 décroît tandis que y2 monte jusqu’à son plateau de 1e-5 puis décroît. radau5 atteint t = 1e11 en quelques centaines de pas.</translation>
    </message>
    <message>
        <source>Saddle</source>
        <extracomment>12-saddle.json: title</extracomment>
        <translation>Col</translation>
    </message>
    <message>
        <source>One direction repels, the other attracts: trajectories come in along the y axis and leave along the x axis. Start a seed just off the stable axis and watch it leave along the unstable one.</source>
        <extracomment>12-saddle.json: description</extracomment>
        <translation>Une direction repousse, l’autre attire&#xa0;: les trajectoires arrivent le long de l’axe y et repartent le long de l’axe x. Placez un point initial juste à côté de l’axe stable et regardez-le repartir le long de l’axe instable.</translation>
    </message>
    <message>
        <source>Spiral sink (stable focus)</source>
        <extracomment>13-spiral-sink.json: title</extracomment>
        <translation>Puits en spirale (foyer stable)</translation>
    </message>
    <message>
        <source>Complex eigenvalues with negative real part: every trajectory spirals into the origin. Euler at h = 0.2 spirals in too, but on a different curve than RK4.</source>
        <extracomment>13-spiral-sink.json: description</extracomment>
        <translation>Des valeurs propres complexes de partie réelle négative&#xa0;: chaque trajectoire s’enroule en spirale vers l’origine. Euler explicite avec un pas h = 0.2 s’y enroule aussi, mais sur une autre courbe que RK4.</translation>
    </message>
    <message>
        <source>Centre: closed ellipses</source>
        <extracomment>14-center.json: title</extracomment>
        <translation>Centre&#xa0;: des ellipses fermées</translation>
    </message>
    <message>
        <source>Purely imaginary eigenvalues: the orbits x² + 2y² = c are closed. Euler opens them into spirals; the implicit midpoint keeps them closed.</source>
        <extracomment>14-center.json: description</extracomment>
        <translation>Des valeurs propres imaginaires pures&#xa0;: les orbites x² + 2y² = c sont fermées. Euler explicite les ouvre en spirales&#xa0;; le point milieu implicite les garde fermées.</translation>
    </message>
    <message>
        <source>A field drawn by hand</source>
        <extracomment>15-drawn-field.json: title</extracomment>
        <translation>Un champ de vecteurs dessiné à la main</translation>
    </message>
    <message>
        <source>Two strokes: a loop and a straight current. Near a stroke the flow follows it; far from both it stops. Draw your own with the brush.</source>
        <extracomment>15-drawn-field.json: description</extracomment>
        <translation>Deux traits&#xa0;: une boucle et un courant rectiligne. Près d’un trait, le flot le suit&#xa0;; loin des deux, il s’arrête. Dessinez le vôtre au pinceau.</translation>
    </message>
    <message>
        <source>A discontinuous field: the step size collapses</source>
        <extracomment>16-discontinuous.json: title</extracomment>
        <translation>Un champ discontinu&#xa0;: le pas s’effondre</translation>
    </message>
    <message>
        <source>y&apos; = -sign(y): the flow pushes every point onto the line y = 0 and then chatters across it. An adaptive method asked for an accuracy it cannot reach at the jump shrinks its step to hmin and gives up; fixed steps zig-zag.</source>
        <extracomment>16-discontinuous.json: description</extracomment>
        <translation>y&apos; = -sign(y)&#xa0;: le flot pousse chaque point sur la droite y = 0 puis oscille de part et d’autre. Une méthode adaptative à qui l’on demande une tolérance qu’elle ne peut pas atteindre au saut réduit son pas jusqu’à hmin et abandonne&#xa0;; à pas fixe, la solution zigzague.</translation>
    </message>
    <message>
        <source>FitzHugh–Nagumo: a neuron that fires</source>
        <extracomment>17-fitzhugh-nagumo.json: title</extracomment>
        <translation>FitzHugh–Nagumo&#xa0;: un neurone qui décharge</translation>
    </message>
    <message>
        <source>A fast voltage and a slow recovery variable: with the input current I = 0.5 the neuron fires periodically on a relaxation cycle. Every start ends on the same cycle.</source>
        <extracomment>17-fitzhugh-nagumo.json: description</extracomment>
        <translation>Une tension rapide et une variable de récupération lente&#xa0;: avec le courant d’entrée I = 0.5, le neurone décharge périodiquement sur un cycle de relaxation. Tout point de départ finit sur le même cycle.</translation>
    </message>
    <message>
        <source>Brusselator: a chemical clock</source>
        <extracomment>18-brusselator.json: title</extracomment>
        <translation>Brusselator&#xa0;: une horloge chimique</translation>
    </message>
    <message>
        <source>For b &gt; 1 + a² the equilibrium (a, b/a) is unstable and the concentrations oscillate on a limit cycle. Every start ends on the same cycle, inside or outside it.</source>
        <extracomment>18-brusselator.json: description</extracomment>
        <translation>Pour b &gt; 1 + a², le point d’équilibre (a, b/a) est instable et les concentrations oscillent sur un cycle limite. Tout point de départ finit sur le même cycle, qu’il parte de l’intérieur ou de l’extérieur.</translation>
    </message>
    <message>
        <source>A stiff spring chain: explicit methods explode</source>
        <extracomment>19-stiff-spring-chain.json: title</extracomment>
        <translation>Une chaîne de ressorts raides&#xa0;: les méthodes explicites explosent</translation>
    </message>
    <message>
        <source>Eight masses hang from a pinned end on springs of stiffness 100000 N/m, stepped at the animation rate h = 1/60 s. Every explicit method, even RK4, is far past its stability limit and explodes; implicit Euler in the reduced sparse form swings down and stays put, losing energy instead of gaining it.</source>
        <extracomment>19-stiff-spring-chain.json: description</extracomment>
        <translation>Huit masses pendent d’une extrémité fixée par des ressorts de raideur 100000 N/m, intégrées au rythme de l’animation, h = 1/60 s. Chaque méthode explicite, même RK4, est bien au-delà de sa limite de stabilité et explose&#xa0;; Euler implicite sous la forme creuse réduite descend en se balançant puis s’immobilise, en perdant de l’énergie au lieu d’en gagner.</translation>
    </message>
    <message>
        <source>A cloth of 400 particles</source>
        <extracomment>20-cloth.json: title</extracomment>
        <translation>Un tissu de 400 particules</translation>
    </message>
    <message>
        <source>A 20 × 20 sheet of masses and springs pinned at three points of its top edge falls under gravity. Implicit Euler in the reduced sparse form takes animation-sized steps, each costing about as much as the cloth has springs.</source>
        <extracomment>20-cloth.json: description</extracomment>
        <translation>Une nappe de 20 × 20 masses et ressorts, fixée en trois points de son bord supérieur, tombe sous l’effet de la gravité. Euler implicite sous la forme creuse réduite fait des pas à la cadence de l’animation, chacun coûtant à peu près autant que le tissu a de ressorts.</translation>
    </message>
    <message>
        <source>A bouncing ball: impacts are events</source>
        <extracomment>21-bouncing-ball.json: title</extracomment>
        <translation>Une balle qui rebondit&#xa0;: les impacts sont des événements</translation>
    </message>
    <message>
        <source>A ball dropped from 1 m bounces on the floor with restitution 0.8. Each impact is located on the step&apos;s interpolant, the velocity is reflected and the integration restarts there, so the bounce times match the closed form whatever the step.</source>
        <extracomment>21-bouncing-ball.json: description</extracomment>
        <translation>Une balle lâchée d’un mètre rebondit sur le sol avec un coefficient de restitution de 0.8. Chaque impact est localisé sur l’interpolant du pas, la vitesse est réfléchie et l’intégration repart de là&#xa0;: les instants des rebonds coïncident avec la formule exacte, quel que soit le pas.</translation>
    </message>
</context>
<context>
    <name>Invariant</name>
    <message>
        <source>radius²</source>
        <translation>rayon²</translation>
    </message>
    <message>
        <source>energy</source>
        <translation>énergie</translation>
    </message>
    <message>
        <source>Jacobi constant</source>
        <translation>constante de Jacobi</translation>
    </message>
    <message>
        <source>first integral</source>
        <translation>intégrale première</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>Presets</name>
    <message>
        <source>rigid rotation (−ωy, ωx): circles; Euler spirals out, implicit Euler in</source>
        <extracomment>preset rotation</extracomment>
        <translation>rotation rigide (−ωy, ωx)&#xa0;: des cercles&#xa0;; Euler explicite part en spirale vers l’extérieur, Euler implicite vers l’intérieur</translation>
    </message>
    <message>
        <source>exponential decay −kx: Euler oscillates past h = 1/k and diverges past 2/k</source>
        <extracomment>preset decay</extracomment>
        <translation>décroissance exponentielle −kx&#xa0;: Euler explicite oscille au-delà de h = 1/k et diverge au-delà de 2/k</translation>
    </message>
    <message>
        <source>(1, −ky): nothing happens in y, yet explicit steps must stay below 2/k</source>
        <extracomment>preset stiff-drift</extracomment>
        <translation>(1, −ky)&#xa0;: il ne se passe rien en y, et pourtant les pas explicites doivent rester sous 2/k</translation>
    </message>
    <message>
        <source>harmonic oscillator (v, −ω²x): energy drift per method</source>
        <extracomment>preset harmonic</extracomment>
        <translation>oscillateur harmonique (v, −ω²x)&#xa0;: la dérive de l’énergie selon la méthode</translation>
    </message>
    <message>
        <source>mass on a damped spring (v, −(kx + cv)/m): regimes by c² − 4km</source>
        <extracomment>preset damped-spring</extracomment>
        <translation>masse sur un ressort amorti (v, −(kx + cv)/m)&#xa0;: le régime selon le signe de c² − 4km</translation>
    </message>
    <message>
        <source>pendulum (ω, −(g/L) sin θ): centres at θ = 2πk, saddles at θ = π + 2πk</source>
        <extracomment>preset pendulum</extracomment>
        <translation>pendule (ω, −(g/L) sin θ)&#xa0;: des centres en θ = 2πk, des cols en θ = π + 2πk</translation>
    </message>
    <message>
        <source>Van der Pol (y, μ(1 − x²)y − x): a limit cycle, stiff as μ grows</source>
        <extracomment>preset van-der-pol</extracomment>
        <translation>Van der Pol (y, μ(1 − x²)y − x)&#xa0;: un cycle limite, un problème raide quand μ grandit</translation>
    </message>
    <message>
        <source>Van der Pol of the Hairer–Wanner test set: y2&apos; = ((1 − y1²)y2 − y1)/ε</source>
        <extracomment>preset vdpol-testset</extracomment>
        <translation>Van der Pol du banc d’essai de Hairer–Wanner&#xa0;: y2&apos; = ((1 − y1²)y2 − y1)/ε</translation>
    </message>
    <message>
        <source>predator and prey (αx − βxy, δxy − γy): closed orbits around (γ/δ, α/β)</source>
        <extracomment>preset lotka-volterra</extracomment>
        <translation>prédateur et proie (αx − βxy, δxy − γy)&#xa0;: des orbites fermées autour de (γ/δ, α/β)</translation>
    </message>
    <message>
        <source>FitzHugh–Nagumo neuron (v − v³/3 − w + I, (v + a − bw)/τ)</source>
        <extracomment>preset fitzhugh-nagumo</extracomment>
        <translation>neurone de FitzHugh–Nagumo (v − v³/3 − w + I, (v + a − bw)/τ)</translation>
    </message>
    <message>
        <source>Arenstorf orbit of the restricted three-body problem: periodic, needs adaptive steps</source>
        <extracomment>preset arenstorf</extracomment>
        <translation>orbite d’Arenstorf du problème restreint des trois corps&#xa0;: périodique, elle demande des pas adaptatifs</translation>
    </message>
    <message>
        <source>Robertson&apos;s chemical kinetics: the classic stiff benchmark (log axes)</source>
        <extracomment>preset robertson</extracomment>
        <translation>cinétique chimique de Robertson&#xa0;: le problème raide de référence (axes logarithmiques)</translation>
    </message>
    <message>
        <source>Brusselator (a + x²y − (b + 1)x, bx − x²y): a limit cycle for b &gt; 1 + a²</source>
        <extracomment>preset brusselator</extracomment>
        <translation>Brusselator (a + x²y − (b + 1)x, bx − x²y)&#xa0;: un cycle limite pour b &gt; 1 + a²</translation>
    </message>
    <message>
        <source>saddle (λx, −μy): one stable and one unstable direction</source>
        <extracomment>preset saddle</extracomment>
        <translation>col (λx, −μy)&#xa0;: une direction stable et une instable</translation>
    </message>
    <message>
        <source>stable focus (−ax − ωy, ωx − ay): spirals into the origin</source>
        <extracomment>preset spiral-sink</extracomment>
        <translation>foyer stable (−ax − ωy, ωx − ay)&#xa0;: des spirales vers l’origine</translation>
    </message>
    <message>
        <source>centre (−2y, x): ellipses x² + 2y² = const</source>
        <extracomment>preset center</extracomment>
        <translation>centre (−2y, x)&#xa0;: des ellipses x² + 2y² = const</translation>
    </message>
</context>
<context>
    <name>RunStatus</name>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>non-finite</source>
        <translation>non fini</translation>
    </message>
    <message>
        <source>step-underflow</source>
        <translation>pas trop petit</translation>
    </message>
    <message>
        <source>max-steps</source>
        <translation>trop de pas</translation>
    </message>
    <message>
        <source>newton-failure</source>
        <translation>échec de Newton</translation>
    </message>
    <message>
        <source>singular-matrix</source>
        <translation>matrice singulière</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>invalid-input</source>
        <translation>entrée invalide</translation>
    </message>
</context>
<context>
    <name>SceneExport</name>
    <message>
        <source>size %1×%2 is outside 16…16384 pixels</source>
        <translation>la taille %1×%2 sort de l’intervalle 16…16384 pixels</translation>
    </message>
    <message>
        <source>cannot write the PNG (missing folder or no permission)</source>
        <translation>impossible d’écrire le PNG (dossier absent ou permission refusée)</translation>
    </message>
    <message>
        <source>cannot write the SVG (missing folder or no permission)</source>
        <translation>impossible d’écrire le SVG (dossier absent ou permission refusée)</translation>
    </message>
    <message>
        <source>cannot write the PDF (missing folder or no permission)</source>
        <translation>impossible d’écrire le PDF (dossier absent ou permission refusée)</translation>
    </message>
    <message>
        <source>unknown picture format &apos;.%1&apos; (png, svg or pdf)</source>
        <translation>format d’image inconnu «&#xa0;.%1&#xa0;» (png, svg ou pdf)</translation>
    </message>
</context>
<context>
    <name>SceneRenderer</name>
    <message>
        <source>linearized</source>
        <comment>Newton iteration</comment>
        <translation>linéarisée</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>référence</translation>
    </message>
    <message>
        <source>exact</source>
        <translation>exacte</translation>
    </message>
    <message>
        <source>unstable manifold</source>
        <translation>variété instable</translation>
    </message>
    <message>
        <source>stable manifold</source>
        <translation>variété stable</translation>
    </message>
</context>
<context>
    <name>fieldlab::AccuracyCostPlot</name>
    <message>
        <source>Accuracy against cost</source>
        <translation>Précision en fonction du coût</translation>
    </message>
    <message>
        <source>wall time, s</source>
        <translation>temps écoulé, s</translation>
    </message>
    <message>
        <source>f evaluations</source>
        <translation>évaluations de f</translation>
    </message>
    <message>
        <source>error at t1, ‖x − x_ref‖∞</source>
        <translation>erreur en t1, ‖x − x_ref‖∞</translation>
    </message>
    <message>
        <source>%1: current settings</source>
        <translation>%1&#xa0;: réglages actuels</translation>
    </message>
    <message>
        <source>current settings</source>
        <translation>réglages actuels</translation>
    </message>
</context>
<context>
    <name>fieldlab::AnalysisDock</name>
    <message>
        <source>Analysis</source>
        <translation>Analyse</translation>
    </message>
    <message>
        <source>Accuracy vs cost</source>
        <translation>Précision et coût</translation>
    </message>
    <message>
        <source>Convergence</source>
        <translation>Convergence</translation>
    </message>
    <message>
        <source>Error along t</source>
        <translation>Erreur selon t</translation>
    </message>
    <message>
        <source>Step size</source>
        <translation>Pas</translation>
    </message>
    <message>
        <source>Invariant</source>
        <translation>Invariant</translation>
    </message>
    <message>
        <source>Stability</source>
        <translation>Stabilité</translation>
    </message>
    <message>
        <source>against f evaluations</source>
        <translation>selon les évaluations de f</translation>
    </message>
    <message>
        <source>against wall time</source>
        <translation>selon le temps écoulé</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exporter…</translation>
    </message>
    <message>
        <source>Accuracy</source>
        <translation>Précision</translation>
    </message>
    <message>
        <source>Stability of</source>
        <translation>Stabilité de</translation>
    </message>
    <message>
        <source>Export the plot</source>
        <translation>Exporter le graphique</translation>
    </message>
    <message>
        <source>Pictures (*.png *.svg *.pdf)</source>
        <translation>Images (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exporter</translation>
    </message>
</context>
<context>
    <name>fieldlab::AnalysisPlot</name>
    <message>
        <source>the size must be positive</source>
        <translation>la taille doit être positive</translation>
    </message>
    <message>
        <source>&apos;%1&apos;: the extension must be .png, .svg or .pdf</source>
        <translation>«&#xa0;%1&#xa0;»&#xa0;: l’extension doit être .png, .svg ou .pdf</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;</source>
        <translation>impossible d’écrire «&#xa0;%1&#xa0;»</translation>
    </message>
</context>
<context>
    <name>fieldlab::CanvasWidget</name>
    <message>
        <source>%1
at (%2)</source>
        <comment>an equilibrium&apos;s kind and where it is</comment>
        <translation>%1
en (%2)</translation>
    </message>
</context>
<context>
    <name>fieldlab::ConvergencePlot</name>
    <message>
        <source>%1: slope %2</source>
        <translation>%1&#xa0;: pente %2</translation>
    </message>
    <message>
        <source>%1: slope n/a</source>
        <translation>%1&#xa0;: pente indéterminée</translation>
    </message>
    <message>
        <source>Convergence</source>
        <translation>Convergence</translation>
    </message>
    <message>
        <source>step size h</source>
        <translation>pas h</translation>
    </message>
    <message>
        <source>error at t1, ‖x − x_ref‖∞</source>
        <translation>erreur en t1, ‖x − x_ref‖∞</translation>
    </message>
    <message>
        <source>guide: slope %1</source>
        <translation>repère&#xa0;: pente %1</translation>
    </message>
</context>
<context>
    <name>fieldlab::ExportSizeDialog</name>
    <message>
        <source>Export Size</source>
        <translation>Taille de l’export</translation>
    </message>
    <message>
        <source>As the canvas (%1 × %2)</source>
        <translation>Comme le canevas (%1 × %2)</translation>
    </message>
    <message>
        <source>Slide, 1280 × 720</source>
        <translation>Diapositive, 1280 × 720</translation>
    </message>
    <message>
        <source>Full HD, 1920 × 1080</source>
        <translation>Full HD, 1920 × 1080</translation>
    </message>
    <message>
        <source>Projector, 1920 × 1200</source>
        <translation>Vidéoprojecteur, 1920 × 1200</translation>
    </message>
    <message>
        <source>4K, 3840 × 2160</source>
        <translation>4K, 3840 × 2160</translation>
    </message>
    <message>
        <source>A4 landscape at 300 dpi, 3508 × 2480</source>
        <translation>A4 paysage à 300 dpi, 3508 × 2480</translation>
    </message>
    <message>
        <source>Course-notes figure, 1200 × 900</source>
        <translation>Figure de polycopié, 1200 × 900</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personnalisée</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
    <message>
        <source>Width × height</source>
        <translation>Largeur × hauteur</translation>
    </message>
    <message>
        <source>Lines and text grow with the height, so a large export stays legible.</source>
        <translation>Les traits et le texte grandissent avec la hauteur&#xa0;: un grand export reste lisible.</translation>
    </message>
</context>
<context>
    <name>fieldlab::IntegratorsPanel</name>
    <message>
        <source>On</source>
        <translation>Actif</translation>
    </message>
    <message>
        <source>Colour</source>
        <translation>Couleur</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Méthode</translation>
    </message>
    <message>
        <source>h</source>
        <translation>h</translation>
    </message>
    <message>
        <source>Adaptive</source>
        <translation>Adaptatif</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>Tolérance</translation>
    </message>
    <message>
        <source>Newton</source>
        <translation>Newton</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Pas</translation>
    </message>
    <message>
        <source>Rejected</source>
        <translation>Rejetés</translation>
    </message>
    <message>
        <source>f evals</source>
        <translation>Évals de f</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Temps</translation>
    </message>
    <message>
        <source>End error</source>
        <translation>Erreur finale</translation>
    </message>
    <message>
        <source>Add integrator</source>
        <translation>Ajouter un intégrateur</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <source>Tolerance (%1)</source>
        <translation>Tolérance (%1)</translation>
    </message>
    <message>
        <source>full</source>
        <comment>Newton iteration</comment>
        <translation>complète</translation>
    </message>
    <message>
        <source>linearized</source>
        <comment>Newton iteration</comment>
        <translation>linéarisée</translation>
    </message>
    <message>
        <source>Tolerance: must be a positive number</source>
        <translation>Tolérance&#xa0;: doit être un nombre positif</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>h·λ lies outside the method&apos;s region of absolute stability at the animation point: the step amplifies errors (see the Stability tab)</source>
        <translation>h·λ sort de la région de stabilité absolue de la méthode à l’instant de l’animation&#xa0;: le pas amplifie les erreurs (voir l’onglet Stabilité)</translation>
    </message>
</context>
<context>
    <name>fieldlab::InvariantDriftPlot</name>
    <message>
        <source>Invariant drift: this scene defines no invariant</source>
        <translation>Dérive de l’invariant&#xa0;: cette scène n’en définit aucun</translation>
    </message>
    <message>
        <source>Drift of the %1</source>
        <translation>Dérive de l’invariant&#xa0;: %1</translation>
    </message>
    <message>
        <source>relative change, |I(t) − I(0)| / |I(0)|</source>
        <translation>variation relative, |I(t) − I(0)| / |I(0)|</translation>
    </message>
</context>
<context>
    <name>fieldlab::MainWindow</name>
    <message>
        <source>FieldLab</source>
        <translation>FieldLab</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Échec de la sauvegarde automatique&#xa0;: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <source>&amp;Export Image…</source>
        <translation>E&amp;xporter l’image…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Export &amp;Data (CSV)…</source>
        <translation>Exporter les &amp;données (CSV)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>Animation</source>
        <translation>Animation</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Lecture</translation>
    </message>
    <message>
        <source>Play or pause the animation (Space)</source>
        <translation>Lancer ou suspendre l’animation (Espace)</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Au début</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Temps</translation>
    </message>
    <message>
        <source>Animation speed</source>
        <translation>Vitesse de l’animation</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>Seeds</source>
        <translation>Points initiaux</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>Déplacer</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>Dessiner</translation>
    </message>
    <message>
        <source>Erase</source>
        <translation>Effacer</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Arrêter</translation>
    </message>
    <message>
        <source>Computation cancelled: the runs shown are those that had finished.</source>
        <translation>Calcul annulé&#xa0;: les calculs affichés sont ceux qui étaient terminés.</translation>
    </message>
    <message>
        <source>Cancel the runs in progress (Esc)</source>
        <translation>Annuler les calculs en cours (Échap)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>Fit the view to the trajectories (F)</source>
        <translation>Ajuster la vue aux trajectoires (F)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>Arrows</source>
        <translation>Flèches</translation>
    </message>
    <message>
        <source>Streamlines</source>
        <translation>Lignes de courant</translation>
    </message>
    <message>
        <source>Exact solution</source>
        <translation>Solution exacte</translation>
    </message>
    <message>
        <source>Step markers</source>
        <translation>Marques des pas</translation>
    </message>
    <message>
        <source>Nullclines</source>
        <translation>Isoclines nulles</translation>
    </message>
    <message>
        <source>Equilibria</source>
        <translation>Points d’équilibre</translation>
    </message>
    <message>
        <source>Manifolds of saddles</source>
        <translation>Variétés des cols</translation>
    </message>
    <message>
        <source>Periods of closed orbits</source>
        <translation>Périodes des orbites fermées</translation>
    </message>
    <message>
        <source>Direction of time</source>
        <translation>Sens du temps</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>Vers l’avant</translation>
    </message>
    <message>
        <source>Backward</source>
        <translation>Vers l’arrière</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>Dans les deux sens</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Scène</translation>
    </message>
    <message>
        <source>Integrators</source>
        <translation>Intégrateurs</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Impossible d’ouvrir %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>FieldLab — %1</source>
        <translation>FieldLab — %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <source>The scene &apos;%1&apos; has changes that are not saved. Save them?</source>
        <translation>La scène «&#xa0;%1&#xa0;» a des modifications non enregistrées. Les enregistrer&#xa0;?</translation>
    </message>
    <message>
        <source>Save Scene</source>
        <translation>Enregistrer la scène</translation>
    </message>
    <message>
        <source>The recovery file could not be read (%1); it was left at %2</source>
        <translation>Le fichier de récupération n’a pas pu être lu (%1)&#xa0;; il a été laissé en %2</translation>
    </message>
    <message>
        <source>FieldLab did not close properly last time. Restore the scene &apos;%1&apos; as it was at its last autosave?</source>
        <translation>FieldLab ne s’est pas fermé correctement la dernière fois. Restaurer la scène «&#xa0;%1&#xa0;» telle qu’elle était à sa dernière sauvegarde automatique&#xa0;?</translation>
    </message>
    <message>
        <source>Restored from %1</source>
        <translation>Restaurée depuis %1</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) reached t = %1</source>
        <translation>
            <numerusform>%n calcul a atteint t = %1</numerusform>
            <numerusform>%n calculs ont atteint t = %1</numerusform>
        </translation>
    </message>
    <message>
        <source>A particle scene starts from its particles: seeds do not apply.</source>
        <translation>Une scène de particules part de ses particules&#xa0;: les points initiaux ne s’appliquent pas.</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>t = %1</source>
        <translation>t = %1</translation>
    </message>
    <message>
        <source>Integrator %1: %2</source>
        <translation>Intégrateur %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Drawing makes a plane field: open a 2-D scene or the drawn-field lesson.</source>
        <translation>Le dessin crée un champ plan&#xa0;: ouvrez une scène en 2D ou la leçon du champ dessiné.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Open Scene</source>
        <translation>Ouvrir une scène</translation>
    </message>
    <message>
        <source>FieldLab scenes (*.json)</source>
        <translation>Scènes FieldLab (*.json)</translation>
    </message>
    <message>
        <source>Export Image</source>
        <translation>Exporter l’image</translation>
    </message>
    <message>
        <source>Pictures (*.png *.svg *.pdf)</source>
        <translation>Images (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <source>Exported %1 (%2 × %3)</source>
        <translation>%1 exporté (%2 × %3)</translation>
    </message>
    <message>
        <source>Export Data</source>
        <translation>Exporter les données</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
</context>
<context>
    <name>fieldlab::PhaseAnalysis</name>
    <message>
        <source>Nullclines, equilibria and periods are not computed for particle scenes.</source>
        <translation>Les isoclines nulles, les points d’équilibre et les périodes ne sont pas calculés pour les scènes de particules.</translation>
    </message>
    <message>
        <source>Phase plane: %1</source>
        <translation>Plan de phase&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>fieldlab::ScenePanel</name>
    <message>
        <source>Gallery</source>
        <translation>Galerie</translation>
    </message>
    <message>
        <source>&lt;b&gt;Gallery&lt;/b&gt;</source>
        <translation>&lt;b&gt;Galerie&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Champ de vecteurs</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vue</translation>
    </message>
    <message>
        <source>A field drawn by hand: paint strokes in the Draw mode.</source>
        <translation>Un champ dessiné à la main&#xa0;: tracez des traits en mode Dessiner.</translation>
    </message>
    <message>
        <source>Particles and the effects the scene names.</source>
        <translation>Des particules et les effets que la scène nomme.</translation>
    </message>
    <message>
        <source>d%1/dt: %2 at %3</source>
        <translation>d%1/dt&#xa0;: %2 à la position %3</translation>
    </message>
    <message>
        <source>d%1/dt: %2</source>
        <translation>d%1/dt&#xa0;: %2</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 à la position %2</translation>
    </message>
</context>
<context>
    <name>fieldlab::StabilityRegionPlot</name>
    <message>
        <source>Stability region</source>
        <translation>Région de stabilité</translation>
    </message>
    <message>
        <source>Stability region of %1: |R(hλ)| ≤ 1</source>
        <translation>Région de stabilité de %1&#xa0;: |R(hλ)| ≤ 1</translation>
    </message>
    <message>
        <source>
hλ outside: this step is unstable</source>
        <translation>
hλ à l’extérieur&#xa0;: ce pas est instable</translation>
    </message>
    <message>
        <source>Re(hλ)</source>
        <translation>Re(hλ)</translation>
    </message>
    <message>
        <source>Im(hλ)</source>
        <translation>Im(hλ)</translation>
    </message>
    <message>
        <source>stable: %1</source>
        <translation>stable&#xa0;: %1</translation>
    </message>
    <message>
        <source>hλ inside</source>
        <translation>hλ à l’intérieur</translation>
    </message>
    <message>
        <source>hλ outside</source>
        <translation>hλ à l’extérieur</translation>
    </message>
</context>
<context>
    <name>fieldlab::StepSizeEditor</name>
    <message>
        <source>h on a logarithmic scale: one decade per %1 notches</source>
        <translation>h sur une échelle logarithmique&#xa0;: une décade pour %1 crans</translation>
    </message>
    <message>
        <source>h exactly: a number (0.01, 2.5e-3) or a quotient (1/60)</source>
        <translation>h exactement&#xa0;: un nombre (0.01, 2.5e-3) ou un quotient (1/60)</translation>
    </message>
    <message>
        <source>Step size h</source>
        <translation>Pas h</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a step size: type a positive number or a quotient such as 1/60</source>
        <translation>«&#xa0;%1&#xa0;» n’est pas un pas&#xa0;: tapez un nombre positif ou un quotient comme 1/60</translation>
    </message>
</context>
<context>
    <name>fieldlab::StepSizePlot</name>
    <message>
        <source>Step size along the trajectory</source>
        <translation>Pas le long de la trajectoire</translation>
    </message>
    <message>
        <source>step size h</source>
        <translation>pas h</translation>
    </message>
    <message>
        <source>%1: rejected</source>
        <translation>%1&#xa0;: rejetés</translation>
    </message>
</context>
<context>
    <name>fieldlab::TimeSeriesDock</name>
    <message>
        <source>Time series</source>
        <translation>Séries temporelles</translation>
    </message>
    <message>
        <source>Time series: not shown for particle scenes</source>
        <translation>Séries temporelles&#xa0;: non affichées pour les scènes de particules</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <comment>integrator: component</comment>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Seed %1 against t</source>
        <translation>Point initial %1 en fonction de t</translation>
    </message>
</context>
<context>
    <name>fieldlab::TimeSeriesPlot</name>
    <message>
        <source>Time series</source>
        <translation>Séries temporelles</translation>
    </message>
    <message>
        <source>horizontal (solid), vertical (dashed)</source>
        <translation>horizontale (trait plein), verticale (tirets)</translation>
    </message>
</context>
<context>
    <name>fieldlab::TrajectoryErrorPlot</name>
    <message>
        <source>Error along the trajectory</source>
        <translation>Erreur le long de la trajectoire</translation>
    </message>
    <message>
        <source>error, ‖x(t) − x_ref(t)‖∞</source>
        <translation>erreur, ‖x(t) − x_ref(t)‖∞</translation>
    </message>
</context>
<context>
    <name>fieldlab::ViewRangeEditor</name>
    <message>
        <source>x from</source>
        <translation>x de</translation>
    </message>
    <message>
        <source>to</source>
        <translation>à</translation>
    </message>
    <message>
        <source>y from</source>
        <translation>y de</translation>
    </message>
    <message>
        <source>The state component drawn horizontally</source>
        <translation>La composante de l’état tracée horizontalement</translation>
    </message>
    <message>
        <source>The state component drawn vertically</source>
        <translation>La composante de l’état tracée verticalement</translation>
    </message>
    <message>
        <source>log</source>
        <translation>log</translation>
    </message>
    <message>
        <source>Logarithmic axis (the range must be positive)</source>
        <translation>Axe logarithmique (l’intervalle doit être positif)</translation>
    </message>
    <message>
        <source>horizontal</source>
        <translation>horizontal</translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>vertical</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation>%1&#xa0;: «&#xa0;%2&#xa0;» n’est pas un nombre</translation>
    </message>
    <message>
        <source>%1: the range must end above where it starts (%2 to %3)</source>
        <translation>%1&#xa0;: l’intervalle doit finir au-dessus de son début (%2 à %3)</translation>
    </message>
    <message>
        <source>%1: a logarithmic axis needs a positive range (it starts at %2)</source>
        <translation>%1&#xa0;: un axe logarithmique demande un intervalle positif (il commence à %2)</translation>
    </message>
    <message>
        <source>%1: component %2 does not exist (the state has %3)</source>
        <translation>%1&#xa0;: la composante %2 n’existe pas (l’état en a %3)</translation>
    </message>
    <message>
        <source>x to</source>
        <translation>x jusqu’à</translation>
    </message>
    <message>
        <source>y to</source>
        <translation>y jusqu’à</translation>
    </message>
</context>
</TS>
