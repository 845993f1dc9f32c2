<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR" sourcelanguage="en">
<context>
    <name>AnalysisDock</name>
    <message>
        <source>not checked: %1</source>
        <translation>non vérifié&#xa0;: %1</translation>
    </message>
    <message>
        <source>the problem itself grows here: λ = %1</source>
        <translation>le problème lui-même croît ici&#xa0;: λ = %1</translation>
    </message>
    <message>
        <source>t = %1: h = %2, λ = %3</source>
        <translation>t = %1&#xa0;: h = %2, λ = %3</translation>
    </message>
    <message>
        <source> (step doubling: (h/2)λ shown)</source>
        <translation> (pas doublé&#xa0;: (h/2)λ affiché)</translation>
    </message>
    <message>
        <source>
held at its limit by the error control: growth at most ×%1</source>
        <translation>
maintenu à sa limite par le contrôle de l’erreur&#xa0;: croissance d’au plus ×%1</translation>
    </message>
</context>
<context>
    <name>AnimationExport</name>
    <message>
        <source>no animation is being written</source>
        <translation>aucune animation n’est en cours d’écriture</translation>
    </message>
    <message>
        <source>this FFmpeg has no %1 encoder (%2); write %3 instead</source>
        <translation>ce FFmpeg n’a pas d’encodeur %1 (%2)&#xa0;; écrivez plutôt %3</translation>
    </message>
    <message>
        <source>unknown animation format &apos;.%1&apos; (gif, webm or mp4)</source>
        <translation>format d’animation inconnu «&#xa0;.%1&#xa0;» (gif, webm ou mp4)</translation>
    </message>
    <message>
        <source>size %1×%2: a video needs an even width and height</source>
        <translation>taille %1×%2&#xa0;: une vidéo demande une largeur et une hauteur paires</translation>
    </message>
    <message>
        <source>%1 frames per second: a whole number from 1 to %2 for this format</source>
        <translation>%1 images par seconde&#xa0;: un nombre entier de 1 à %2 pour ce format</translation>
    </message>
    <message>
        <source>%1 frames: an animation has from 2 to %2</source>
        <translation>%1 images&#xa0;: une animation en a de 2 à %2</translation>
    </message>
    <message>
        <source>%1 frames of %2×%3 are %4 pixels, more than the budget of %5: fewer frames or a smaller size</source>
        <translation>%1 images de %2×%3 font %4 pixels, plus que le budget de %5&#xa0;: moins d’images ou une taille plus petite</translation>
    </message>
    <message>
        <source>cannot write the animation: %1</source>
        <translation>impossible d’écrire l’animation&#xa0;: %1</translation>
    </message>
    <message>
        <source>the animation is closed</source>
        <translation>l’animation est fermée</translation>
    </message>
    <message>
        <source>a frame of %1×%2 in an animation of %3×%4</source>
        <translation>une image de %1×%2 dans une animation de %3×%4</translation>
    </message>
    <message>
        <source>out of memory for a GIF palette</source>
        <translation>mémoire insuffisante pour une palette GIF</translation>
    </message>
    <message>
        <source>this FFmpeg has no %1 encoder</source>
        <translation>ce FFmpeg n’a pas d’encodeur %1</translation>
    </message>
    <message>
        <source>out of memory for the encoder</source>
        <translation>mémoire insuffisante pour l’encodeur</translation>
    </message>
</context>
<context>
    <name>CostPlot</name>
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
        <source>current settings</source>
        <translation>réglages actuels</translation>
    </message>
    <message>
        <source>%1: current settings</source>
        <translation>%1&#xa0;: réglages actuels</translation>
    </message>
    <message>
        <source>%1: no asymptotic range in this sweep</source>
        <translation>%1&#xa0;: pas de régime asymptotique dans ce balayage</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>%1: %2 (order %3)</source>
        <translation>%1&#xa0;: %2 (ordre %3)</translation>
    </message>
    <message>
        <source>diverged or failed (at the edge)</source>
        <translation>divergé ou échoué (au bord)</translation>
    </message>
</context>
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
    <message>
        <source>BDF against radau5 on Robertson</source>
        <extracomment>24-robertson-bdf.json: title</extracomment>
        <translation>BDF contre radau5 sur Robertson</translation>
    </message>
    <message>
        <source>The Robertson kinetics of lesson 11, solved side by side at the same tolerance by the two stiff methods: bdf, the variable-order multistep method of Gear, LSODE and CVODE, and radau5, the implicit Runge–Kutta method. Both reach the published values at t = 1e11; bdf takes more steps, each much cheaper.</source>
        <extracomment>24-robertson-bdf.json: description</extracomment>
        <translation>La cinétique de Robertson de la leçon 11, résolue côte à côte à la même tolérance par les deux méthodes raides&#xa0;: bdf, la méthode multipas d’ordre variable de Gear, LSODE et CVODE, et radau5, la méthode de Runge–Kutta implicite. Toutes deux atteignent les valeurs publiées à t = 1e11&#xa0;; bdf fait plus de pas, chacun bien moins coûteux.</translation>
    </message>
    <message>
        <source>Press Space to play one turn (t = 2π). Then, in the Integrators dock, set Euler&apos;s h to 0.05 and then 0.01; drag the seed out to (2, 0).</source>
        <extracomment>01-euler-spiral.json: what_to_do</extracomment>
        <translation>Appuyez sur Space pour jouer un tour (t = 2π). Ensuite, dans le panneau Intégrateurs, réglez le pas h d&apos;Euler sur 0.05 puis sur 0.01&#xa0;; faites glisser le point initial jusqu&apos;en (2, 0).</translation>
    </message>
    <message>
        <source>Each Euler step multiplies the radius by √(1 + h²): after one turn at h = 0.1 Euler ends at radius 1.37, outside the dashed circle, and implicit Euler inside at 0.73 (= 1/1.37). RK4 and the implicit midpoint stay on the circle. Euler&apos;s gap r − 1 is 0.37, 0.17 and 0.03 at h = 0.1, 0.05 and 0.01: it shrinks with h but never closes, and it is the same in proportion for every seed.</source>
        <extracomment>01-euler-spiral.json: what_to_look_for</extracomment>
        <translation>Chaque pas d&apos;Euler multiplie le rayon par √(1 + h²)&#xa0;: après un tour avec h = 0.1, Euler explicite finit au rayon 1.37, à l&apos;extérieur du cercle en pointillés, et Euler implicite à l&apos;intérieur, à 0.73 (= 1/1.37). RK4 et le point milieu implicite restent sur le cercle. L&apos;écart r − 1 d&apos;Euler vaut 0.37, 0.17 et 0.03 pour h = 0.1, 0.05 et 0.01&#xa0;: il diminue avec h mais ne s&apos;annule jamais, et il est proportionnellement le même pour chaque point initial.</translation>
    </message>
    <message>
        <source>Press Space and watch the four curves leave y = 1. Then set the first Euler&apos;s h to 1 (= 1/k) and then to 2 (= 2/k); finally drag the k slider to 2.</source>
        <extracomment>02-decay-stability.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et regardez les quatre courbes quitter y = 1. Réglez ensuite le pas h du premier Euler sur 1 (= 1/k), puis sur 2 (= 2/k)&#xa0;; enfin, faites glisser le curseur k jusqu&apos;à 2.</translation>
    </message>
    <message>
        <source>Each Euler step multiplies y by 1 − kh: 0.5 at h = 0.5, a monotone decay; −0.5 at h = 1.5, past 1/k = 1, so the sign flips every step yet it decays; −1.5 at h = 2.5, past 2/k = 2, so it flips and grows (5.06 at t = 10, off the picture). At h = 1/k y drops to 0 in one step; at h = 2/k it flips between +1 and −1 for ever. Implicit Euler multiplies by 1/(1 + kh) = 0.29 at h = 2.5: stable at every h. At k = 2 the limits halve and h = 1.5 diverges too.</source>
        <extracomment>02-decay-stability.json: what_to_look_for</extracomment>
        <translation>Chaque pas d&apos;Euler multiplie y par 1 − kh&#xa0;: 0.5 pour h = 0.5, une décroissance monotone&#xa0;; −0.5 pour h = 1.5, au-delà de 1/k = 1, si bien que le signe change à chaque pas mais y décroît quand même&#xa0;; −1.5 pour h = 2.5, au-delà de 2/k = 2, si bien que le signe change et que y croît (5.06 à t = 10, hors de l&apos;image). Pour h = 1/k, y tombe à 0 en un seul pas&#xa0;; pour h = 2/k, il oscille indéfiniment entre +1 et −1. Euler implicite multiplie par 1/(1 + kh) = 0.29 pour h = 2.5&#xa0;: il est stable quel que soit h. Pour k = 2, les limites sont divisées par deux et h = 1.5 diverge lui aussi.</translation>
    </message>
    <message>
        <source>Press Space. Set the first Euler&apos;s h from 0.0019 to 0.002 (= 2/k) and then to 0.0025; open View ▸ Analysis ▸ Step size to see the steps dopri5 and radau5 choose; then drag the k slider down to 500.</source>
        <extracomment>03-stiff-drift.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Faites passer le pas h du premier Euler de 0.0019 à 0.002 (= 2/k), puis à 0.0025&#xa0;; ouvrez Affichage ▸ Analyse ▸ Taille du pas pour voir les pas que choisissent dopri5 et radau5&#xa0;; faites enfin descendre le curseur k jusqu&apos;à 500.</translation>
    </message>
    <message>
        <source>The exact y falls from 0.00001 to 0 within t = 0.005 and nothing happens after that. Euler multiplies y by 1 − kh: −0.9 at h = 0.0019, a zig-zag that dies out; −1.1 at h = 0.0021, 10 % growth a step that leaves the picture after 8 steps (t = 0.017). Implicit Euler strides to t = 1 in 10 steps of 0.1. Adaptive dopri5 survives but its h is held near its stability limit 3.3/k: 306 steps; radau5 needs 9. At k = 500 the limit 2/k is 0.004 and both Euler rows are stable.</source>
        <extracomment>03-stiff-drift.json: what_to_look_for</extracomment>
        <translation>La solution exacte y passe de 0.00001 à 0 en moins de t = 0.005, puis plus rien ne se passe. Euler multiplie y par 1 − kh&#xa0;: −0.9 pour h = 0.0019, un zigzag qui s&apos;amortit&#xa0;; −1.1 pour h = 0.0021, soit une croissance de 10&#xa0;% par pas, qui sort de l&apos;image au bout de 8 pas (t = 0.017). Euler implicite atteint t = 1 à grandes enjambées, en 10 pas de 0.1. L&apos;intégrateur adaptatif dopri5 s&apos;en sort, mais son pas h reste bloqué près de sa limite de stabilité 3.3/k&#xa0;: 306 pas&#xa0;; radau5 n&apos;en a besoin que de 9. Pour k = 500, la limite 2/k vaut 0.004 et les deux lignes Euler sont stables.</translation>
    </message>
    <message>
        <source>Press Space and let it run to t = 30; open View ▸ Analysis ▸ Invariant to see each method&apos;s energy against t. Then set Euler&apos;s h to 0.025 and the implicit midpoint&apos;s to 1.</source>
        <extracomment>04-harmonic-energy.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et laissez tourner jusqu&apos;à t = 30&#xa0;; ouvrez Affichage ▸ Analyse ▸ Invariant pour voir l&apos;énergie de chaque méthode en fonction de t. Réglez ensuite le pas h d&apos;Euler sur 0.025 et celui du point milieu implicite sur 1.</translation>
    </message>
    <message>
        <source>Each Euler step multiplies the energy by 1 + h²: after 600 steps of 0.05 it is 4.5 times larger (the amplitude 2.1 times); implicit Euler divides it by as much (amplitude 0.47). RK4 at h = 0.3 loses only 0.1 % in its 100 steps, and the implicit midpoint keeps the energy exactly, even at h = 1. At h = 0.025 Euler&apos;s energy grows 2.1 times instead of 4.5: the drift halves in the exponent.</source>
        <extracomment>04-harmonic-energy.json: what_to_look_for</extracomment>
        <translation>Chaque pas d&apos;Euler multiplie l&apos;énergie par 1 + h²&#xa0;: après 600 pas de 0.05, elle est 4.5 fois plus grande (l&apos;amplitude 2.1 fois)&#xa0;; Euler implicite la divise d&apos;autant (amplitude 0.47). RK4 avec h = 0.3 ne perd que 0.1&#xa0;% en 100 pas, et le point milieu implicite conserve exactement l&apos;énergie, même avec h = 1. Avec h = 0.025, l&apos;énergie d&apos;Euler est multipliée par 2.1 au lieu de 4.5&#xa0;: la dérive est divisée par deux dans l&apos;exposant.</translation>
    </message>
    <message>
        <source>Press Space. Drag a seed anywhere: every start spirals in. Then type c = 2 and then c = 5 in the Parameters box (or open the next two lessons), and back to 0.5.</source>
        <extracomment>05a-damped-spring-c0.5.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Déposez un point initial n&apos;importe où&#xa0;: tous les départs s&apos;enroulent en spirale vers l&apos;origine. Tapez ensuite c = 2, puis c = 5 dans le champ Paramètres (ou ouvrez les deux leçons suivantes), puis revenez à 0.5.</translation>
    </message>
    <message>
        <source>c² = 0.25 &lt; 4km = 4: the eigenvalues −0.25 ± 0.97i make a spiral, one turn every 2π/0.97 = 6.5 s, the amplitude shrinking to 0.2 of itself each turn (e^(−0.25 · 6.5)). Euler at h = 0.1 damps too little, |1 + hλ| = 0.980 a step against the true e^(−0.025) = 0.975, and lags outside the dashed exact curve; RK4 sits on it.</source>
        <extracomment>05a-damped-spring-c0.5.json: what_to_look_for</extracomment>
        <translation>c² = 0.25 &lt; 4km = 4&#xa0;: les valeurs propres −0.25 ± 0.97i donnent une spirale, à raison d&apos;un tour toutes les 2π/0.97 = 6.5 s, l&apos;amplitude étant réduite à 0.2 fois sa valeur à chaque tour (e^(−0.25 · 6.5)). Euler avec h = 0.1 n&apos;amortit pas assez, |1 + hλ| = 0.980 par pas contre la valeur exacte e^(−0.025) = 0.975, et reste à la traîne à l&apos;extérieur de la courbe exacte en pointillés&#xa0;; RK4 reste dessus.</translation>
    </message>
    <message>
        <source>Press Space. Type c = 1 and then c = 3 in the Parameters box and compare with c = 2; drag the seed at (−1, 1) to (−1, 2).</source>
        <extracomment>05b-damped-spring-c2.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Tapez c = 1, puis c = 3 dans le champ Paramètres et comparez avec c = 2&#xa0;; faites glisser le point initial situé en (−1, 1) jusqu&apos;en (−1, 2).</translation>
    </message>
    <message>
        <source>c² = 4km: the double eigenvalue −1 gives x(t) = (x0 + (v0 + x0) t) e^(−t), the fastest return without overshoot. From (1, 0) x stays positive and is down to 0.04 at t = 5. The seed (−1, 1) lies on the eigenvector v = −x and comes straight in along it; from (−1, 2) it crosses x = 0 once, at t = 1, and never again. At c = 1 the curve from (1, 0) overshoots to x = −0.16 and spirals in; at c = 3 it creeps in more slowly than at c = 2.</source>
        <extracomment>05b-damped-spring-c2.json: what_to_look_for</extracomment>
        <translation>c² = 4km&#xa0;: la valeur propre double −1 donne x(t) = (x0 + (v0 + x0) t) e^(−t), le retour le plus rapide sans dépassement. Depuis (1, 0), x reste positif et ne vaut plus que 0.04 à t = 5. Le point initial (−1, 1) se trouve sur le vecteur propre v = −x et arrive en ligne droite le long de celui-ci&#xa0;; depuis (−1, 2), elle traverse x = 0 une seule fois, à t = 1, et plus jamais ensuite. Pour c = 1, la courbe issue de (1, 0) dépasse jusqu&apos;à x = −0.16 et s&apos;enroule en spirale&#xa0;; pour c = 3, elle approche plus lentement que pour c = 2.</translation>
    </message>
    <message>
        <source>Press Space. Then set Euler&apos;s h to 0.5 in the Integrators dock, and back to 0.1.</source>
        <extracomment>05c-damped-spring-c5.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Réglez ensuite le pas h d&apos;Euler sur 0.5 dans le panneau Intégrateurs, puis revenez à 0.1.</translation>
    </message>
    <message>
        <source>c² = 25 &gt; 4km = 4: two real eigenvalues, −0.21 and −4.79. Each trajectory first falls fast onto the slow line v = −0.21x, then creeps along it into the origin without oscillating. At h = 0.5 Euler is past 2/4.79 = 0.42 for the fast eigenvalue: its curve zig-zags and grows 1.4 times a step although the true motion is a creep. Strong damping makes the problem stiff.</source>
        <extracomment>05c-damped-spring-c5.json: what_to_look_for</extracomment>
        <translation>c² = 25 &gt; 4km = 4&#xa0;: deux valeurs propres réelles, −0.21 et −4.79. Chaque trajectoire tombe d&apos;abord rapidement sur la droite lente v = −0.21x, puis glisse lentement le long de celle-ci jusqu&apos;à l&apos;origine, sans osciller. Avec h = 0.5, Euler dépasse 2/4.79 = 0.42 pour la valeur propre rapide&#xa0;: sa courbe zigzague et croît de 1.4 fois par pas, alors que le vrai mouvement est une lente approche. Un fort amortissement rend le problème raide.</translation>
    </message>
    <message>
        <source>Press Space. Turn on View ▸ Equilibria and View ▸ Manifolds of saddles to draw the separatrix; drag the seed at (3.1, 0) toward the saddle at (π, 0); then set Euler&apos;s h to 0.002.</source>
        <extracomment>06-pendulum.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Activez Affichage ▸ Points d&apos;équilibre et Affichage ▸ Variétés des cols pour tracer la séparatrice&#xa0;; faites glisser le point initial situé en (3.1, 0) vers le col en (π, 0)&#xa0;; réglez ensuite le pas h d&apos;Euler sur 0.002.</translation>
    </message>
    <message>
        <source>RK4&apos;s swing from θ = 0.5 takes 2.04 s, close to a spring&apos;s 2π/√(g/L) = 2.01 s; from θ = 2.5 it takes 3.30 s, and from θ = 3.1, just below the saddle, 6.72 s. The seed (−6.2, 7) is above the separatrix (ω = 2√(g/L) = 6.26 at the bottom) and goes over the top for ever. Euler at h = 0.02 gains energy every swing: from 0.5 its swing has grown to 1.2 by t = 10, and from 2.5 and 3.1 it goes over the top, which the pendulum never does. At h = 0.002 the swings grow only to 0.54 and 2.68.</source>
        <extracomment>06-pendulum.json: what_to_look_for</extracomment>
        <translation>L&apos;oscillation de RK4 depuis θ = 0.5 dure 2.04 s, proche des 2π/√(g/L) = 2.01 s d&apos;un ressort&#xa0;; depuis θ = 2.5 elle dure 3.30 s, et depuis θ = 3.1, juste sous le col, 6.72 s. Le point initial (−6.2, 7) est au-dessus de la séparatrice (ω = 2√(g/L) = 6.26 en bas) et passe par-dessus le sommet indéfiniment. Euler avec h = 0.02 gagne de l&apos;énergie à chaque oscillation&#xa0;: depuis 0.5, son amplitude atteint 1.2 à t = 10, et depuis 2.5 et 3.1 il passe par-dessus le sommet, ce que le pendule ne fait jamais. Avec h = 0.002, les amplitudes ne croissent que jusqu&apos;à 0.54 et 2.68.</translation>
    </message>
    <message>
        <source>Press Space. Drag either seed anywhere, inside the cycle or outside; turn on View ▸ Periods of closed orbits and View ▸ Nullclines. Then set Euler&apos;s h to 0.01.</source>
        <extracomment>07-van-der-pol.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Faites glisser l&apos;un ou l&apos;autre point initial n&apos;importe où, à l&apos;intérieur ou à l&apos;extérieur du cycle&#xa0;; activez Affichage ▸ Périodes des orbites fermées et Affichage ▸ Isoclines nulles. Réglez ensuite le pas h d&apos;Euler sur 0.01.</translation>
    </message>
    <message>
        <source>Every start winds onto one closed orbit, which crosses the x axis at x = ±2.01 and has the period T = 6.663 (the label beside a seed). The origin is an unstable focus: the seed at (0.1, 0) spirals out of it onto the cycle. Euler&apos;s cycle at h = 0.05 is larger, reaching x = 2.11; at h = 0.01 it reaches 2.03.</source>
        <extracomment>07-van-der-pol.json: what_to_look_for</extracomment>
        <translation>Tous les départs s&apos;enroulent sur une même orbite fermée, qui coupe l&apos;axe des x en x = ±2.01 et a pour période T = 6.663 (l&apos;étiquette à côté d&apos;un point initial). L&apos;origine est un foyer instable&#xa0;: le point initial en (0.1, 0) s&apos;en éloigne en spirale jusqu&apos;au cycle limite. Le cycle d&apos;Euler avec h = 0.05 est plus grand et atteint x = 2.11&#xa0;; avec h = 0.01, il atteint 2.03.</translation>
    </message>
    <message>
        <source>Press Space and read the Steps and f evals columns of the Integrators dock. Then type mu = 10 in the Parameters box and read them again; open View ▸ Analysis ▸ Step size.</source>
        <extracomment>08-van-der-pol-stiff.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et lisez les colonnes Pas et Évaluations de f du panneau Intégrateurs. Tapez ensuite mu = 10 dans le champ Paramètres et relisez-les&#xa0;; ouvrez Affichage ▸ Analyse ▸ Taille du pas.</translation>
    </message>
    <message>
        <source>x creeps from 2 down to 1 close to y = 0, then jumps to −2 within a fraction of a time unit (y reaches ±1333 on the way), and back: one cycle takes about (3 − 2 ln 2) μ = 1614. radau5 reaches t = 3000 in 517 steps, its h growing to 191 on the slow parts, and implicit Euler in 3205. dopri5 stops at its 20,000-step bound at t = 22 (status max-steps): stability holds its h below 0.0044 even where nothing moves. At μ = 10 the same 20,000 steps take dopri5 to t = 1466.</source>
        <extracomment>08-van-der-pol-stiff.json: what_to_look_for</extracomment>
        <translation>x descend lentement de 2 à 1 près de y = 0, puis saute à −2 en une fraction d&apos;unité de temps (y atteint ±1333 au passage), et revient&#xa0;: un cycle dure environ (3 − 2 ln 2) μ = 1614. radau5 atteint t = 3000 en 517 pas, son pas h montant jusqu&apos;à 191 sur les parties lentes, et Euler implicite en 3205. dopri5 s&apos;arrête à sa limite de 20 000 pas à t = 22 (statut max-steps)&#xa0;: la stabilité maintient son pas h sous 0.0044, même là où rien ne bouge. Pour μ = 10, les mêmes 20 000 pas mènent dopri5 jusqu&apos;à t = 1466.</translation>
    </message>
    <message>
        <source>Press Space. Turn on View ▸ Equilibria and drag a seed toward the centre at (1, 0.5), then far from it; then set Euler&apos;s h to 0.01.</source>
        <extracomment>09-lotka-volterra.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Activez Affichage ▸ Points d&apos;équilibre et faites glisser un point initial vers le centre en (1, 0.5), puis loin de lui&#xa0;; réglez ensuite le pas h d&apos;Euler sur 0.01.</translation>
    </message>
    <message>
        <source>Around the centre (γ/δ, α/β) = (1, 0.5) every orbit is closed: the prey x peak first and the predators y a quarter of a turn later, one turn every 8.0 for the seed (1, 1). RK4 at h = 0.1 closes every orbit: the conserved δx − γ ln x + βy − α ln y keeps 7 digits. Euler at h = 0.05 spirals outward and raises it from 2.33 to 2.60 by t = 25 from (1, 1); at h = 0.01 only to 2.37.</source>
        <extracomment>09-lotka-volterra.json: what_to_look_for</extracomment>
        <translation>Autour du centre (γ/δ, α/β) = (1, 0.5), toutes les orbites sont fermées&#xa0;: les proies x culminent d&apos;abord, puis les prédateurs y un quart de tour plus tard, à raison d&apos;un tour toutes les 8.0 pour le point initial (1, 1). RK4 avec h = 0.1 referme chaque orbite&#xa0;: la quantité conservée δx − γ ln x + βy − α ln y garde 7 chiffres. Euler avec h = 0.05 s&apos;éloigne en spirale et la fait passer de 2.33 à 2.60 à t = 25 depuis (1, 1)&#xa0;; avec h = 0.01, seulement à 2.37.</translation>
    </message>
    <message>
        <source>Press Space and follow the craft from its start at (0.994, 0), 0.006 from the Moon at (0.988, 0), round the Earth at (−0.012, 0). Turn on View ▸ Step markers; then set RK4&apos;s h to 0.001 and compare its f evals with dopri5&apos;s.</source>
        <extracomment>10-arenstorf.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et suivez le vaisseau depuis son départ en (0.994, 0), à 0.006 de la Lune située en (0.988, 0), autour de la Terre en (−0.012, 0). Activez Affichage ▸ Marqueurs de pas&#xa0;; réglez ensuite le pas h de RK4 sur 0.001 et comparez ses évaluations de f à celles de dopri5.</translation>
    </message>
    <message>
        <source>dopri5 closes the orbit at t = 17.065, one period, with 1443 f evaluations (216 accepted and 24 rejected steps; Hairer&apos;s own code takes 1430): its steps shrink to 0.0001 beside the Moon and grow to 0.18 far from it. RK4 at h = 0.01 spends 6828 evaluations and loses the orbit at its start beside the Moon, is flung round and round the Earth and leaves the picture, ending at (−14.7, −6.4); at h = 0.001 it closes the orbit to 0.005, for 68,264 evaluations, 47 times dopri5&apos;s.</source>
        <extracomment>10-arenstorf.json: what_to_look_for</extracomment>
        <translation>dopri5 referme l&apos;orbite à t = 17.065, soit une période, avec 1443 évaluations de f (216 pas acceptés et 24 rejetés&#xa0;; le code de Hairer lui-même en fait 1430)&#xa0;: ses pas se réduisent à 0.0001 près de la Lune et atteignent 0.18 loin d&apos;elle. RK4 avec h = 0.01 dépense 6828 évaluations et perd l&apos;orbite dès le départ, près de la Lune&#xa0;; il est projeté autour de la Terre encore et encore, puis sort de l&apos;image et finit en (−14.7, −6.4)&#xa0;; avec h = 0.001, il referme l&apos;orbite à 0.005 près, pour 68 264 évaluations, soit 47 fois celles de dopri5.</translation>
    </message>
    <message>
        <source>Press Space: the frames are geometric, 20 a decade from t = 1e-6, so every decade of t takes the same time on screen and Frame ▶ steps a twentieth of a decade. Open View ▸ Analysis ▸ Step size to see h grow over 16 decades, and compare the Steps columns of the two rows.</source>
        <extracomment>11-robertson.json: what_to_do</extracomment>
        <translation>Appuyez sur Space&#xa0;: les images sont géométriques, 20 par décade à partir de t = 1e-6, si bien que chaque décade de t dure le même temps à l&apos;écran et qu&apos;Image ▶ avance d&apos;un vingtième de décade. Ouvrez Affichage ▸ Analyse ▸ Taille du pas pour voir h croître sur 16 décades, et comparez les colonnes Pas des deux lignes.</translation>
    </message>
    <message>
        <source>Along the curve y1 (horizontal) falls from 1 toward 2.08e-8 while y2 (vertical) rises to its plateau of 3.65e-5 and then decays, to 8.33e-14 at t = 1e11, the published values. radau5 gets there in 208 steps, h growing from 1e-6 to 3e10; implicit Euler at rtol 1e-3 needs 527 steps and 11,391 f evaluations, and ends 4 % off (y1 = 2.17e-8).</source>
        <extracomment>11-robertson.json: what_to_look_for</extracomment>
        <translation>Le long de la courbe, y1 (horizontal) descend de 1 vers 2.08e-8 tandis que y2 (vertical) monte jusqu&apos;à son palier de 3.65e-5 puis décroît jusqu&apos;à 8.33e-14 à t = 1e11, les valeurs publiées. radau5 y parvient en 208 pas, h passant de 1e-6 à 3e10&#xa0;; Euler implicite avec rtol 1e-3 a besoin de 527 pas et de 11 391 évaluations de f, et finit avec 4&#xa0;% d&apos;erreur (y1 = 2.17e-8).</translation>
    </message>
    <message>
        <source>Drag the seed at (0.01, 1.8) onto the y axis, then just across it; turn on View ▸ Manifolds of saddles. Then drag the lambda slider to 2.</source>
        <extracomment>12-saddle.json: what_to_do</extracomment>
        <translation>Faites glisser le point initial situé en (0.01, 1.8) sur l&apos;axe des y, puis juste de l&apos;autre côté&#xa0;; activez Affichage ▸ Variétés des cols. Faites ensuite glisser le curseur lambda jusqu&apos;à 2.</translation>
    </message>
    <message>
        <source>x grows as e^t and y falls as e^(−t), so xy stays constant: the orbits are hyperbolas. From (0.01, 1.8) RK4 ends at x = 0.55 (0.01 e^4) and y = 0.033; Euler lags at x = 0.45 (0.01 × 1.1^40). The seeds at x = ±0.01 leave in opposite directions, and a seed exactly on the y axis runs into the saddle. At lambda = 2 they leave twice as fast.</source>
        <extracomment>12-saddle.json: what_to_look_for</extracomment>
        <translation>x croît comme e^t et y décroît comme e^(−t), donc xy reste constant&#xa0;: les orbites sont des hyperboles. Depuis (0.01, 1.8), RK4 finit en x = 0.55 (0.01 e^4) et y = 0.033&#xa0;; Euler reste en retard, à x = 0.45 (0.01 × 1.1^40). Les points initiaux en x = ±0.01 partent dans des directions opposées, et un point initial exactement sur l&apos;axe des y file droit vers le col. Pour lambda = 2, elles s&apos;éloignent deux fois plus vite.</translation>
    </message>
    <message>
        <source>Press Space. Set Euler&apos;s h to 0.4 and then 0.1; then drag the a slider to 0 (a centre) and type a = −0.1 in the Parameters box (a source).</source>
        <extracomment>13-spiral-sink.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Réglez le pas h d&apos;Euler sur 0.4, puis sur 0.1&#xa0;; faites ensuite glisser le curseur a jusqu&apos;à 0 (un centre) et tapez a = −0.1 dans le champ Paramètres (une source).</translation>
    </message>
    <message>
        <source>The eigenvalues −0.2 ± i turn the state once every 2π = 6.3 while the radius falls as e^(−0.2t), to 0.018 of itself by t = 20. Euler at h = 0.2 shrinks the radius by |1 + hλ| = 0.981 a step against the true e^(−0.04) = 0.961: it spirals in half as fast. At h = 0.4, |1 + hλ| = 1.003 &gt; 1: Euler spirals out of a sink.</source>
        <extracomment>13-spiral-sink.json: what_to_look_for</extracomment>
        <translation>Les valeurs propres −0.2 ± i font tourner l&apos;état d&apos;un tour toutes les 2π = 6.3, tandis que le rayon décroît comme e^(−0.2t), jusqu&apos;à 0.018 fois sa valeur à t = 20. Euler avec h = 0.2 réduit le rayon de |1 + hλ| = 0.981 par pas, contre la valeur exacte e^(−0.04) = 0.961&#xa0;: sa spirale se resserre deux fois moins vite. Avec h = 0.4, |1 + hλ| = 1.003 &gt; 1&#xa0;: Euler s&apos;éloigne en spirale d&apos;un puits.</translation>
    </message>
    <message>
        <source>Press Space. Set the implicit midpoint&apos;s h to 0.5 and then 1; set Euler&apos;s h to 0.01; drag a seed.</source>
        <extracomment>14-center.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Réglez le pas h du point milieu implicite sur 0.5, puis sur 1&#xa0;; réglez le pas h d&apos;Euler sur 0.01&#xa0;; faites glisser un point initial.</translation>
    </message>
    <message>
        <source>The eigenvalues ±i√2 give the ellipses x² + 2y² = c, one turn every 2π/√2 = 4.44 (3.4 turns by t = 15). Euler multiplies x² + 2y² by 1 + 2h² a step: 4.5 times after 300 steps of 0.05, so the outer orbit leaves the picture. The implicit midpoint keeps x² + 2y² exactly at any h, even 1, where only its phase lags; RK4 at h = 0.1 loses 5 parts in a million a turn.</source>
        <extracomment>14-center.json: what_to_look_for</extracomment>
        <translation>Les valeurs propres ±i√2 donnent les ellipses x² + 2y² = c, à raison d&apos;un tour toutes les 2π/√2 = 4.44 (3.4 tours à t = 15). Euler multiplie x² + 2y² par 1 + 2h² à chaque pas&#xa0;: 4.5 fois après 300 pas de 0.05, si bien que l&apos;orbite extérieure sort de l&apos;image. Le point milieu implicite conserve exactement x² + 2y² quel que soit h, même 1, où seule sa phase prend du retard&#xa0;; RK4 avec h = 0.1 perd 5 millionièmes par tour.</translation>
    </message>
    <message>
        <source>Press Space. Drag a seed onto a stroke and then far from both; press D and paint a stroke of your own, E to erase one, S to place seeds again.</source>
        <extracomment>15-drawn-field.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Faites glisser un point initial sur un tracé, puis loin des deux&#xa0;; appuyez sur D et peignez votre propre tracé, sur E pour en effacer un, sur S pour revenir au placement des points initiaux.</translation>
    </message>
    <message>
        <source>Within about the radius 0.6 of a stroke the flow runs along it at speed 1; far from both strokes the field is zero, and the seed at (0, 0) does not move. RK4 at h = 0.05 goes round the loop of radius 1.5 on it; Euler at h = 0.2 cuts outside at every turn and drifts off it, out to x = 2.2. The seed on the straight current is carried along it out of the picture, and slows to a stop at x = 5.1, past the stroke&apos;s end at x = 4.</source>
        <extracomment>15-drawn-field.json: what_to_look_for</extracomment>
        <translation>À moins d&apos;environ 0.6 d&apos;un tracé, le flot le suit à la vitesse 1&#xa0;; loin des deux tracés, le champ de vecteurs est nul et le point initial en (0, 0) ne bouge pas. RK4 avec h = 0.05 parcourt la boucle de rayon 1.5 en restant dessus&#xa0;; Euler avec h = 0.2 coupe vers l&apos;extérieur à chaque tour et s&apos;en écarte, jusqu&apos;à x = 2.2. Le point initial posé sur le courant rectiligne est emportée le long de celui-ci hors de l&apos;image, et ralentit jusqu&apos;à s&apos;arrêter en x = 5.1, au-delà de l&apos;extrémité du tracé en x = 4.</translation>
    </message>
    <message>
        <source>Press Space with the step markers on and read dopri5&apos;s status in the Integrators dock. Then set dopri5&apos;s tolerance to 1e-3, and drag a seed up or down.</source>
        <extracomment>16-discontinuous.json: what_to_do</extracomment>
        <translation>Appuyez sur Space avec les marqueurs de pas activés et lisez le statut de dopri5 dans le panneau Intégrateurs. Réglez ensuite la tolérance de dopri5 sur 1e-3, et faites glisser un point initial vers le haut ou vers le bas.</translation>
    </message>
    <message>
        <source>Each seed reaches y = 0 at t = |y0| (t = 1 and 0.7) and should then stay on the line, where the field jumps between −1 and +1. dopri5 at tolerance 1e-9 shrinks its step to hmin = 1e-6 at the jump and stops there: step-underflow at t = 0.999999 and 0.699999. At 1e-3 it accepts the error and reaches t = 3 (43 steps, 12 rejected), wobbling within 0.003 of the line. Euler at h = 0.07 jumps across the line every step, zig-zagging within 0.05 of it; RK4 hovers 0.02 off it.</source>
        <extracomment>16-discontinuous.json: what_to_look_for</extracomment>
        <translation>Chaque point initial atteint y = 0 à t = |y0| (t = 1 et 0.7) et devrait ensuite rester sur la droite, où le champ saute entre −1 et +1. dopri5 avec une tolérance de 1e-9 réduit son pas jusqu&apos;à hmin = 1e-6 au niveau du saut et s&apos;y arrête&#xa0;: step-underflow à t = 0.999999 et 0.699999. Avec 1e-3, il accepte l&apos;erreur et atteint t = 3 (43 pas, dont 12 rejetés), en oscillant à moins de 0.003 de la droite. Euler avec h = 0.07 saute par-dessus la droite à chaque pas, en zigzaguant à moins de 0.05 d&apos;elle&#xa0;; RK4 flotte à 0.02 de celle-ci.</translation>
    </message>
    <message>
        <source>Press Space; turn on View ▸ Nullclines and View ▸ Periods of closed orbits. Then drag the I slider (the input current) to 0, to 1 and to 1.5.</source>
        <extracomment>17-fitzhugh-nagumo.json: what_to_do</extracomment>
        <translation>Appuyez sur Space&#xa0;; activez Affichage ▸ Isoclines nulles et Affichage ▸ Périodes des orbites fermées. Faites ensuite glisser le curseur I (le courant d&apos;entrée) jusqu&apos;à 0, puis 1 et 1.5.</translation>
    </message>
    <message>
        <source>At I = 0.5 both starts end on one relaxation cycle: v jumps between −1.97 and +1.85, riding the cubic nullcline w = v − v³/3 + I, one spike every T = 39.5. Below I = 0.33 the neuron rests at a stable equilibrium (v = −1.20 at I = 0); above I = 1.42 it is held excited (v = 1.03 at I = 1.5); in between it fires (T = 36.7 at I = 1). Euler at h = 0.1 keeps nearly the same cycle (T = 39.5).</source>
        <extracomment>17-fitzhugh-nagumo.json: what_to_look_for</extracomment>
        <translation>Pour I = 0.5, les deux départs finissent sur un même cycle de relaxation&#xa0;: v saute entre −1.97 et +1.85 en suivant l&apos;isocline nulle cubique w = v − v³/3 + I, avec une impulsion toutes les T = 39.5. En dessous de I = 0.33, le neurone est au repos en un point d&apos;équilibre stable (v = −1.20 pour I = 0)&#xa0;; au-dessus de I = 1.42, il reste excité (v = 1.03 pour I = 1.5)&#xa0;; entre les deux, il émet des impulsions (T = 36.7 pour I = 1). Euler avec h = 0.1 conserve presque le même cycle (T = 39.5).</translation>
    </message>
    <message>
        <source>Press Space; turn on View ▸ Equilibria and View ▸ Periods of closed orbits. Drag the b slider below 2 (= 1 + a²) and back up to 3; drag a seed inside and outside the cycle.</source>
        <extracomment>18-brusselator.json: what_to_do</extracomment>
        <translation>Appuyez sur Space&#xa0;; activez Affichage ▸ Points d&apos;équilibre et Affichage ▸ Périodes des orbites fermées. Faites descendre le curseur b sous 2 (= 1 + a²), puis remontez-le à 3&#xa0;; faites glisser un point initial à l&apos;intérieur et à l&apos;extérieur du cycle.</translation>
    </message>
    <message>
        <source>At b = 3 the equilibrium (a, b/a) = (1, 3) is an unstable focus and both starts end on one cycle, x between 0.37 and 3.75, of period T = 7.16. Lower b and the cycle shrinks (T = 6.58 at b = 2.5); below b = 2 it is gone and every trajectory spirals into the equilibrium (1, b).</source>
        <extracomment>18-brusselator.json: what_to_look_for</extracomment>
        <translation>Pour b = 3, le point d&apos;équilibre (a, b/a) = (1, 3) est un foyer instable et les deux départs finissent sur un même cycle limite, avec x entre 0.37 et 3.75, de période T = 7.16. Si l&apos;on diminue b, le cycle rétrécit (T = 6.58 pour b = 2.5)&#xa0;; en dessous de b = 2, il disparaît et toutes les trajectoires s&apos;enroulent en spirale vers le point d&apos;équilibre (1, b).</translation>
    </message>
    <message>
        <source>Press Space. Uncheck the first two rows to watch the implicit ones alone; then check RK4 again and set its h to 0.004, then 0.006; set Euler&apos;s h to 0.001.</source>
        <extracomment>19-stiff-spring-chain.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Décochez les deux premières lignes pour observer les intégrateurs implicites seuls&#xa0;; recochez ensuite RK4 et réglez son pas h sur 0.004, puis sur 0.006&#xa0;; réglez le pas h d&apos;Euler sur 0.001.</translation>
    </message>
    <message>
        <source>The chain&apos;s fastest mode rings at about 2√(k/m) = 630 rad/s, so h = 1/60 s is 10 times past RK4&apos;s limit: Euler and RK4 end non-finite (RK4 at t = 1.02). RK4 is stable below 2.83/630 = 0.0045 (at 0.004 it swings like the implicit rows; at 0.006 it still explodes, at t = 1.39). Euler has no stable step on an undamped spring: even at h = 0.001 it explodes, at t = 2.34. Both implicit Euler rows, full Newton and the course&apos;s single linearised step (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f0 + h ∂f/∂x v0), swing the chain down like a pendulum in 180 steps each, and the swing dies away: they lose energy instead of gaining it.</source>
        <extracomment>19-stiff-spring-chain.json: what_to_look_for</extracomment>
        <translation>Le mode le plus rapide de la chaîne vibre à environ 2√(k/m) = 630 rad/s, si bien que h = 1/60 s dépasse 10 fois la limite de RK4&#xa0;: Euler et RK4 finissent avec des valeurs non finies (RK4 à t = 1.02). RK4 est stable en dessous de 2.83/630 = 0.0045 (à 0.004, il oscille comme les lignes implicites&#xa0;; à 0.006, il explose encore, à t = 1.39). Euler n&apos;a aucun pas stable sur un ressort non amorti&#xa0;: même avec h = 0.001, il explose, à t = 2.34. Les deux lignes Euler implicite, Newton complet et le pas linéarisé unique du cours (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f0 + h ∂f/∂x v0), font descendre la chaîne en la balançant comme un pendule, en 180 pas chacune, et l&apos;oscillation s&apos;éteint&#xa0;: elles perdent de l&apos;énergie au lieu d&apos;en gagner.</translation>
    </message>
    <message>
        <source>Press Space. Click Add integrator in the Integrators dock: a second row, RK4 at h = 1/30, races the same cloth. Then set that row&apos;s h to 0.01.</source>
        <extracomment>20-cloth.json: what_to_do</extracomment>
        <translation>Appuyez sur Space. Cliquez sur Ajouter un intégrateur dans le panneau Intégrateurs&#xa0;: une deuxième ligne, RK4 avec h = 1/30, fait la course sur le même tissu. Réglez ensuite le pas h de cette ligne sur 0.01.</translation>
    </message>
    <message>
        <source>The sheet falls from its three pins and sags between them. Implicit Euler takes 90 steps of 1/30 s, each one sparse solve of (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f0 + h ∂f/∂x v0) over the 1482 springs (90 factorisations). RK4 at the same h = 1/30 is past its stability limit: the cloth tears apart and the run ends non-finite at t = 2.9. At h = 0.01 RK4 is stable, 300 steps: these springs are soft; the stiff chain of lesson 19 would need h 20 times smaller.</source>
        <extracomment>20-cloth.json: what_to_look_for</extracomment>
        <translation>Le drap tombe depuis ses trois points d&apos;attache et s&apos;affaisse entre eux. Euler implicite effectue 90 pas de 1/30 s, chacun étant une résolution creuse de (I − h ∂f/∂v − h² ∂f/∂x) Δv = h (f0 + h ∂f/∂x v0) sur les 1482 ressorts (90 factorisations). RK4, avec le même h = 1/30, dépasse sa limite de stabilité&#xa0;: le tissu se déchire et le calcul finit avec des valeurs non finies à t = 2.9. Avec h = 0.01, RK4 est stable, en 300 pas&#xa0;: ces ressorts sont souples&#xa0;; la chaîne raide de la leçon 19 exigerait un pas h 20 fois plus petit.</translation>
    </message>
    <message>
        <source>Press Space and follow the three balls, one per integrator. Then set RK4&apos;s h to 0.2 and Euler&apos;s to 0.01.</source>
        <extracomment>21-bouncing-ball.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et suivez les trois balles, une par intégrateur. Réglez ensuite le pas h de RK4 sur 0.2 et celui d&apos;Euler sur 0.01.</translation>
    </message>
    <message>
        <source>The ball hits the floor at t = 0.452, 1.174, 1.752, 2.214 and 2.584 s, leaving each time with 0.8 of its speed, so each bounce rises 0.64 of the last: 0.64, 0.41, 0.26 m. RK4 and dopri5 land on these times at any step, even h = 0.2: each impact is found on the step&apos;s interpolant, the velocity reflected and the integration restarted, and a free flight under gravity is a parabola they integrate exactly (both end at the height 0.069 at t = 3). Euler lags each fall and bounces late and high: it ends at 0.49 with h = 0.05, at 0.12 with h = 0.01.</source>
        <extracomment>21-bouncing-ball.json: what_to_look_for</extracomment>
        <translation>La balle touche le sol à t = 0.452, 1.174, 1.752, 2.214 et 2.584 s, en repartant chaque fois avec 0.8 fois sa vitesse, si bien que chaque rebond monte à 0.64 fois la hauteur du précédent&#xa0;: 0.64, 0.41, 0.26 m. RK4 et dopri5 retrouvent ces instants quel que soit le pas, même h = 0.2&#xa0;: chaque impact est localisé sur l&apos;interpolant du pas, la vitesse est réfléchie et l&apos;intégration redémarre, et un vol libre sous l&apos;effet de la gravité est une parabole qu&apos;ils intègrent exactement (tous deux finissent à la hauteur 0.069 à t = 3). Euler prend du retard à chaque chute et rebondit trop tard et trop haut&#xa0;: il finit à 0.49 avec h = 0.05, et à 0.12 avec h = 0.01.</translation>
    </message>
    <message>
        <source>Press Space: the frames are geometric, 20 a decade from t = 1e-6, as in lesson 11. Open View ▸ Analysis ▸ Step size on log axes to see how each method grows its step over 16 decades, and compare the Steps and f evals columns of the two rows.</source>
        <extracomment>24-robertson-bdf.json: what_to_do</extracomment>
        <translation>Appuyez sur Space&#xa0;: les images sont géométriques, 20 par décade depuis t = 1e-6, comme dans la leçon 11. Ouvrez Affichage ▸ Analyse ▸ Taille du pas sur des axes logarithmiques pour voir comment chaque méthode agrandit son pas sur 16 décades, et comparez les colonnes Pas et Évals de f des deux lignes.</translation>
    </message>
    <message>
        <source>The two curves lie on each other and end at the published y1 = 2.08e-8 and y2 = 8.33e-14. radau5 takes 208 steps and 1,495 f evaluations; bdf takes 1,596 steps and 1,904 f evaluations, fewer than 1.5 a step: one Newton iteration or two on a matrix it factors 189 times from 32 Jacobians. Its order changes 42 times between 1 and 5, and its step grows in plateaus: it changes h only when that gains 1.5 times, to keep its factorisation.</source>
        <extracomment>24-robertson-bdf.json: what_to_look_for</extracomment>
        <translation>Les deux courbes se superposent et finissent aux valeurs publiées y1 = 2.08e-8 et y2 = 8.33e-14. radau5 fait 208 pas et 1&#xa0;495 évaluations de f&#xa0;; bdf fait 1&#xa0;596 pas et 1&#xa0;904 évaluations de f, moins de 1.5 par pas&#xa0;: une ou deux itérations de Newton sur une matrice qu’il ne factorise que 189 fois à partir de 32 jacobiennes. Son ordre change 42 fois entre 1 et 5, et son pas grandit par paliers&#xa0;: il ne change h que pour le multiplier par 1.5 au moins, afin de garder sa factorisation.</translation>
    </message>
    <message>
        <source>Earth</source>
        <extracomment>10-arenstorf.json: marks[0].label
----------
25-arenstorf-dop853.json: marks[0].label</extracomment>
        <translation>Terre</translation>
    </message>
    <message>
        <source>Moon</source>
        <extracomment>10-arenstorf.json: marks[1].label
----------
25-arenstorf-dop853.json: marks[1].label</extracomment>
        <translation>Lune</translation>
    </message>
    <message>
        <source>Leapfrog keeps the energy</source>
        <extracomment>22-leapfrog-energy.json: title</extracomment>
        <translation>Saute-mouton garde l&apos;énergie</translation>
    </message>
    <message>
        <source>Press Space and let it run to t = 100; open View ▸ Analysis ▸ Invariant to see each method&apos;s energy against t. Then set Verlet&apos;s h to 0.0625, which costs as many f evaluations as RK4 at 0.25.</source>
        <extracomment>22-leapfrog-energy.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et laissez aller jusqu&apos;à t = 100&#xa0;; ouvrez Affichage ▸ Analyse ▸ Invariant pour voir l&apos;énergie de chaque méthode en fonction de t. Puis réglez le h de Verlet à 0,0625, qui coûte autant d&apos;évaluations de f que RK4 à 0,25.</translation>
    </message>
    <message>
        <source>Adams needs a start and a small step</source>
        <extracomment>23-adams-start.json: title</extracomment>
        <translation>Adams a besoin d&apos;un démarrage et d&apos;un petit pas</translation>
    </message>
    <message>
        <source>x&apos; = 1, y&apos; = −ky with k = 10: the horizontal axis is time, so each curve is y(t). Adams–Bashforth 4 reuses the slopes of its last four steps, one f evaluation a step, but it cannot start alone (its first three steps are RK4&apos;s) and it is stable only for hk below 0.3; the Adams–Bashforth–Moulton corrector widens that to 1.285 for a second evaluation.</source>
        <extracomment>23-adams-start.json: description</extracomment>
        <translation>x&apos; = 1, y&apos; = −ky avec k = 10&#xa0;: l&apos;axe horizontal est le temps, chaque courbe est donc y(t). Adams–Bashforth 4 réutilise les pentes de ses quatre derniers pas, une évaluation de f par pas, mais il ne peut pas démarrer seul (ses trois premiers pas sont ceux de RK4) et il n&apos;est stable que pour hk inférieur à 0,3&#xa0;; le correcteur d&apos;Adams–Bashforth–Moulton élargit cette limite à 1,285 pour une deuxième évaluation.</translation>
    </message>
    <message>
        <source>Press Space and watch the four curves leave y = 1; in the Integrators dock, hover over each Adams run&apos;s Steps to see how many of them were its RK4 start. Then set the first AB4&apos;s h to 0.03, at its limit 0.3/k.</source>
        <extracomment>23-adams-start.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et regardez les quatre courbes quitter y = 1&#xa0;; dans le panneau Intégrateurs, survolez la colonne Pas de chaque méthode d&apos;Adams pour voir combien de ses pas ont été son démarrage par RK4. Puis réglez le h du premier AB4 à 0,03, à sa limite 0,3/k.</translation>
    </message>
    <message>
        <source>RK4&apos;s orbit shrinks inward: it loses 8 % of the swing energy E + g/L in its first 10 s and 61 % by t = 100, when it swings to only 0.61 rad. Verlet&apos;s energy error wobbles within 14 % of the swing energy, as large in the first ten seconds as in the last and never growing: its orbit is a slightly deformed closed curve. Gauss–Legendre, of order 4, stays within 0.04 %. At h = 0.0625 Verlet&apos;s error falls 16-fold, to 0.9 %: order 2, and still bounded.</source>
        <extracomment>22-leapfrog-energy.json: what_to_look_for</extracomment>
        <translation>L&apos;orbite de RK4 rétrécit vers l&apos;intérieur&#xa0;: il perd 8&#xa0;% de l&apos;énergie d&apos;oscillation E + g/L dans ses 10 premières secondes et 61&#xa0;% à t = 100, où il n&apos;oscille plus que jusqu&apos;à 0,61 rad. L&apos;erreur d&apos;énergie de Verlet oscille à moins de 14&#xa0;% de l&apos;énergie d&apos;oscillation, aussi grande dans les dix dernières secondes que dans les dix premières, sans jamais croître&#xa0;: son orbite est une courbe fermée un peu déformée, jamais une spirale. Gauss–Legendre, d&apos;ordre 4, reste à moins de 0,04&#xa0;%. À h = 0,0625 l&apos;erreur de Verlet est divisée par 16, à 0,9&#xa0;%&#xa0;: ordre 2, et toujours bornée.</translation>
    </message>
    <message>
        <source>At RK4&apos;s step h = 0.1 (hk = 1), AB4&apos;s error is multiplied by −2.53 a step, flipping and growing out of the picture: |y| = 1e17 at t = 5. ABM4 at the same step is stable (−7e-7 at t = 5) and RK4 decays to 5e-22 (the exact e^(−50) is 1.9e-22). AB4 at h = 0.025 decays too, for 209 f evaluations against RK4&apos;s 200: one a step instead of four, plus 9 for its three RK4 starting steps. At h = 0.03, exactly its limit 0.3/k, AB4 flips between ±9e-5 for ever: its root −1 neither grows nor decays.</source>
        <extracomment>23-adams-start.json: what_to_look_for</extracomment>
        <translation>Au pas de RK4 h = 0,1 (hk = 1), l&apos;erreur d&apos;AB4 est multipliée par −2,53 à chaque pas, changeant de signe et grandissant hors de l&apos;image&#xa0;: |y| = 1e17 à t = 5. ABM4 au même pas est stable (−7e-7 à t = 5) et RK4 décroît jusqu&apos;à 5e-22 (l&apos;exacte e^(−50) vaut 1,9e-22). AB4 à h = 0,025 décroît lui aussi, pour 209 évaluations de f contre 200 pour RK4&#xa0;: une par pas au lieu de quatre, plus 9 pour ses trois pas de démarrage par RK4. À h = 0,03, exactement sa limite 0,3/k, AB4 oscille entre ±9e-5 pour toujours&#xa0;: sa racine −1 ne croît ni ne décroît.</translation>
    </message>
    <message>
        <source>Arenstorf orbit at 1e-10: the 8th-order pair</source>
        <extracomment>25-arenstorf-dop853.json: title</extracomment>
        <translation>Orbite d’Arenstorf à 1e-10&#xa0;: la paire d’ordre 8</translation>
    </message>
    <message>
        <source>The Arenstorf orbit again, asked to a tolerance of 1e-10. dop853, Dormand and Prince&apos;s 8th-order pair as in Hairer&apos;s DOP853, pays 12 evaluations a step where dopri5 pays 6, and still needs fewer in all: its steps are nearly five times longer.</source>
        <extracomment>25-arenstorf-dop853.json: description</extracomment>
        <translation>De nouveau l’orbite d’Arenstorf, demandée à une tolérance de 1e-10. dop853, la paire d’ordre 8 de Dormand et Prince telle que la programme le DOP853 de Hairer, paie 12 évaluations par pas là où dopri5 en paie 6, et en demande pourtant moins au total&#xa0;: ses pas sont près de cinq fois plus longs.</translation>
    </message>
    <message>
        <source>Press Space and follow the two craft round the Earth and the Moon; the step markers are on, one dot a step. Compare the two runs&apos; f evals. Then set both tolerances to 1e-6 and compare again.</source>
        <extracomment>25-arenstorf-dop853.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et suivez les deux vaisseaux autour de la Terre et de la Lune&#xa0;; les marqueurs de pas sont affichés, un point par pas. Comparez les f evals des deux calculs. Réglez ensuite les deux tolérances sur 1e-6 et comparez de nouveau.</translation>
    </message>
    <message>
        <source>dop853 closes the orbit with 3196 f evaluations: 176 accepted and 61 rejected steps of 12 evaluations (11 for a rejected one), and 3 more on each step that holds a frame, for its order-7 dense output. dopri5 takes 841 steps of 6 and 5060 evaluations, 1.6 times as many, and ends farther from its start (1.6e-8 against 5.5e-9). Its dots crowd along the curve while dop853&apos;s lie far apart. At 1e-6 the 8th order no longer pays: dopri5 needs 986 evaluations, dop853 1200.</source>
        <extracomment>25-arenstorf-dop853.json: what_to_look_for</extracomment>
        <translation>dop853 referme l’orbite avec 3196 évaluations de f&#xa0;: 176 pas acceptés et 61 rejetés, de 12 évaluations (11 pour un pas rejeté), plus 3 sur chaque pas qui contient une image, pour sa sortie dense d’ordre 7. dopri5 fait 841 pas de 6 et 5060 évaluations, 1.6 fois plus, et finit plus loin de son départ (1.6e-8 contre 5.5e-9). Ses points se serrent le long de la courbe, ceux de dop853 sont très espacés. À 1e-6, l’ordre 8 ne paie plus&#xa0;: dopri5 demande 986 évaluations, dop853 1200.</translation>
    </message>
    <message>
        <source>The pendulum from θ = 1 rad, at rest, for 100 s (48 swings) at one step h = 0.25 for all three methods, each drawn through its own steps, eight a swing. RK4 is the more accurate per step, yet it loses energy every swing and spirals in; Störmer–Verlet (leapfrog) and the Gauss–Legendre method are symplectic: their energy error stays bounded for ever.</source>
        <extracomment>22-leapfrog-energy.json: description</extracomment>
        <translation>Le pendule lâché sans vitesse de θ = 1 rad, pendant 100 s (48 oscillations), au même pas h = 0,25 pour les trois méthodes, chacune tracée par ses propres pas, huit par oscillation. RK4 est le plus précis par pas, et pourtant il perd de l&apos;énergie à chaque oscillation et s&apos;enroule vers le centre&#xa0;; Störmer–Verlet (saute-mouton) et la méthode de Gauss–Legendre sont symplectiques&#xa0;: leur erreur d&apos;énergie reste bornée pour toujours.</translation>
    </message>
    <message>
        <source>Lorenz in 3-D: RK4 and dopri5 part ways</source>
        <extracomment>26-lorenz-3d.json: title</extracomment>
        <translation>Lorenz en 3D&#xa0;: RK4 et dopri5 se séparent</translation>
    </message>
    <message>
        <source>The Lorenz system (σ = 10, ρ = 28, β = 8/3) in its own three dimensions: RK4 at h = 0.01 and dopri5 at a tolerance of 1e-9 start from the same seed (1, 1, 1). Both are accurate methods, and for 15 time units they draw one curve; then they part ways, each on its own wing of the butterfly.</source>
        <extracomment>26-lorenz-3d.json: description</extracomment>
        <translation>Le système de Lorenz (σ = 10, ρ = 28, β = 8/3) dans ses trois dimensions&#xa0;: RK4 à h = 0,01 et dopri5 à une tolérance de 1e-9 partent de la même graine (1, 1, 1). Ce sont deux méthodes précises, et pendant 15 unités de temps elles tracent une seule courbe&#xa0;; puis elles se séparent, chacune sur sa propre aile du papillon.</translation>
    </message>
    <message>
        <source>Press Space to play the race. Drag on the picture to turn the box, use the wheel to come nearer, and press 1, 2 or 3 to look along an axis (0 puts the camera back). Then halve RK4&apos;s h to 0.005 and play again.</source>
        <extracomment>26-lorenz-3d.json: what_to_do</extracomment>
        <translation>Appuyez sur Space pour jouer la course. Faites glisser sur l’image pour tourner la boîte, utilisez la molette pour vous approcher, et appuyez sur 1, 2 ou 3 pour regarder le long d’un axe (0 remet la caméra en place). Divisez ensuite par deux le h de RK4, à 0,005, et rejouez.</translation>
    </message>
    <message>
        <source>The two runs stay within 0.1 of each other up to t = 15 (they are 0.014 apart at t = 15), are 0.66 apart at t = 20 and 16 apart on average after t = 25, the size of the attractor: the gap grows about tenfold every 4 time units, the chaos of the field multiplying every small error. Halving h only moves the parting later. Past it both runs are still on the attractor, but their distance no longer measures either method: the error of a chaotic run means something only up to a finite horizon, before it has grown to the attractor&apos;s size.</source>
        <extracomment>26-lorenz-3d.json: what_to_look_for</extracomment>
        <translation>Les deux calculs restent à moins de 0,1 l’un de l’autre jusqu’à t = 15 (ils sont à 0,014 l’un de l’autre à t = 15), à 0,66 à t = 20 et à 16 en moyenne après t = 25, la taille de l’attracteur&#xa0;: l’écart est multiplié par dix environ toutes les 4 unités de temps, le chaos du champ multipliant chaque petite erreur. Diviser h par deux ne fait que retarder la séparation. Au-delà, les deux calculs sont toujours sur l’attracteur, mais leur distance ne mesure plus aucune des deux méthodes&#xa0;: l’erreur d’un calcul chaotique n’a de sens que jusqu’à un horizon fini, avant qu’elle n’ait atteint la taille de l’attracteur.</translation>
    </message>
    <message>
        <source>Robertson in 3-D: the slow manifold</source>
        <extracomment>27-robertson-3d.json: title</extracomment>
        <translation>Robertson en 3D&#xa0;: la variété lente</translation>
    </message>
    <message>
        <source>Robertson&apos;s kinetics of lessons 11 and 24 drawn in its three dimensions: y1, u = 10⁴ y2 (y2 scaled so that the three axes share one scale) and y3, solved by bdf. From the seed (1, 0, 0) the run jumps in a fast transient onto a curve, the slow manifold where the fast reaction is balanced, and then slides along it for 11 decades of time to (0, 0, 1).</source>
        <extracomment>27-robertson-3d.json: description</extracomment>
        <translation>La cinétique de Robertson des leçons 11 et 24 tracée dans ses trois dimensions&#xa0;: y1, u = 10⁴ y2 (y2 mis à l’échelle pour que les trois axes partagent la même échelle) et y3, résolue par bdf. Depuis la graine (1, 0, 0), le calcul saute en un transitoire rapide sur une courbe, la variété lente où la réaction rapide est équilibrée, puis glisse le long d’elle pendant 11 décades de temps jusqu’à (0, 0, 1).</translation>
    </message>
    <message>
        <source>Press Space: the frames are geometric, 20 a decade from t = 1e-6. Drag to turn the box, then press 2 to look along u&apos;s axis: the curve becomes a straight line, so it lies in one plane. Open View ▸ Analysis ▸ Step size on log axes to see bdf&apos;s step grow along the manifold.</source>
        <extracomment>27-robertson-3d.json: what_to_do</extracomment>
        <translation>Appuyez sur Space&#xa0;: les images sont géométriques, 20 par décade à partir de t = 1e-6. Faites glisser pour tourner la boîte, puis appuyez sur 2 pour regarder le long de l’axe de u&#xa0;: la courbe devient une droite, elle est donc dans un plan. Ouvrez Affichage ▸ Analyse ▸ Taille du pas en axes logarithmiques pour voir le pas de bdf grandir le long de la variété.</translation>
    </message>
    <message>
        <source>By t = 0.0046 u has climbed to 0.365 (y2 = 3.65e-5); from t = 0.01 on the run stays on the surface 0.04 y1 = 10⁴ y2 y3 + 3·10⁷ y2² (where y2&apos; = 0) to within 0.02 %, and y1 + y2 + y3 = 1 holds to 1e-13, so the curve lies in a plane. Off the manifold y2 relaxes in under 1e-3 time units while the run takes 1e11 to slide along it: that gap of 14 decades is the stiffness, and the reason an explicit method cannot follow the curve at a step its slow motion would allow.</source>
        <extracomment>27-robertson-3d.json: what_to_look_for</extracomment>
        <translation>À t = 0,0046, u est monté à 0,365 (y2 = 3,65e-5)&#xa0;; à partir de t = 0,01, le calcul reste sur la surface 0,04 y1 = 10⁴ y2 y3 + 3·10⁷ y2² (où y2&apos; = 0) à 0,02 % près, et y1 + y2 + y3 = 1 tient à 1e-13 près&#xa0;: la courbe est dans un plan. Hors de la variété, y2 se relaxe en moins de 1e-3 unité de temps, alors que le calcul met 1e11 à glisser le long d’elle&#xa0;: cet écart de 14 décades est la raideur, et la raison pour laquelle une méthode explicite ne peut pas suivre la courbe au pas que permettrait son mouvement lent.</translation>
    </message>
    <message>
        <source>A cloth in 3-D, hanging from two corners</source>
        <extracomment>28-cloth-3d.json: title</extracomment>
        <translation>Un tissu en 3-D, suspendu par deux coins</translation>
    </message>
    <message>
        <source>The 20 × 20 sheet of lesson 20 lies flat in space, in the x–z plane, held at the two corners of one edge, and falls in −y: the classic picture of Baraff and Witkin. The state has 2,400 components, six per particle; implicit Euler&apos;s reduced system is 1,200 × 1,200 with a 3 × 3 block per spring, and the canvas shows it in 3-D with y up: drag to turn it, press 2 for the front view, y against x.</source>
        <extracomment>28-cloth-3d.json: description</extracomment>
        <translation>La nappe de 20 × 20 de la leçon 20 est posée à plat dans l’espace, dans le plan x–z, tenue par les deux coins d’un même bord, et tombe selon −y&#xa0;: l’image classique de Baraff et Witkin. L’état a 2 400 composantes, six par particule&#xa0;; le système réduit d’Euler implicite est de 1 200 × 1 200 avec un bloc 3 × 3 par ressort, et le canevas la montre en 3-D, y vers le haut&#xa0;: faites-la tourner en glissant, appuyez sur 2 pour la vue de face, y en fonction de x.</translation>
    </message>
    <message>
        <source>Press Space and watch the sheet swing down from its two pins and hang. Then click Add integrator in the Integrators dock, set the new row to RK4 at h = 1/30, and compare how the three rows end.</source>
        <extracomment>28-cloth-3d.json: what_to_do</extracomment>
        <translation>Appuyez sur Space et regardez la nappe descendre en se balançant depuis ses deux points d&apos;attache, puis pendre. Cliquez ensuite sur Ajouter un intégrateur dans le panneau Intégrateurs, réglez la nouvelle ligne sur RK4 à h = 1/30 et comparez la façon dont les trois lignes se terminent.</translation>
    </message>
    <message>
        <source>Implicit Euler, the course&apos;s single linearised step at the frame step h = 1/30 s, takes 204 steps with one factorisation each and stays bounded: the sheet hangs with its lowest point at y = −2.84 m and its top edge sagging to y = 0.82 between the pins. Explicit Euler at the same h amplifies the fastest spring modes at every step and ends non-finite at t = 6.57. RK4, of higher order but past its stability limit too, ends non-finite sooner, at t = 2.93.</source>
        <extracomment>28-cloth-3d.json: what_to_look_for</extracomment>
        <translation>Euler implicite, le pas unique linéarisé du cours au pas de l&apos;animation h = 1/30 s, fait 204 pas avec une factorisation chacun et reste borné&#xa0;: la nappe pend, son point le plus bas à y = −2,84 m et son bord supérieur creusé jusqu&apos;à y = 0,82 entre les attaches. Euler explicite au même h amplifie à chaque pas les modes les plus rapides des ressorts et finit non fini à t = 6,57. RK4, d&apos;ordre plus élevé mais lui aussi au-delà de sa limite de stabilité, finit non fini plus tôt, à t = 2,93.</translation>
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
    <name>QObject</name>
    <message>
        <source>Open Scene</source>
        <translation>Ouvrir une scène</translation>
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
        <source>unknown picture format &apos;.%1&apos; (png, svg or pdf)</source>
        <translation>format d’image inconnu «&#xa0;.%1&#xa0;» (png, svg ou pdf)</translation>
    </message>
    <message>
        <source>cannot write the picture: %1</source>
        <translation>impossible d’écrire l’image&#xa0;: %1</translation>
    </message>
    <message>
        <source>out of memory for a %1×%2 picture</source>
        <translation>mémoire insuffisante pour une image de %1×%2</translation>
    </message>
    <message>
        <source>cannot encode the PNG</source>
        <translation>impossible d’encoder le PNG</translation>
    </message>
    <message>
        <source>cannot draw the SVG</source>
        <translation>impossible de dessiner le SVG</translation>
    </message>
    <message>
        <source>cannot draw the PDF</source>
        <translation>impossible de dessiner le PDF</translation>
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
    <message>
        <source>curve of equilibria</source>
        <translation>courbe d’équilibres</translation>
    </message>
    <message>
        <source>≈ exact</source>
        <comment>legend: the run lies on the exact curve</comment>
        <translation>≈ exacte</translation>
    </message>
    <message>
        <source>≈ reference</source>
        <comment>legend: the run lies on the reference curve</comment>
        <translation>≈ référence</translation>
    </message>
    <message>
        <source>≈ %1</source>
        <comment>legend: the run lies on another integrator&apos;s run</comment>
        <translation>≈ %1</translation>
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
        <source>cannot draw &apos;%1&apos;</source>
        <translation>impossible de dessiner «&#xa0;%1&#xa0;»</translation>
    </message>
</context>
<context>
    <name>fieldlab::AnimationExportDialog</name>
    <message>
        <source>Export Animation</source>
        <translation>Exporter l’animation</translation>
    </message>
    <message>
        <source> frames/s</source>
        <translation>&#xa0;images/s</translation>
    </message>
    <message>
        <source> s</source>
        <translation>&#xa0;s</translation>
    </message>
    <message>
        <source>Every frame of the scene</source>
        <translation>Chaque image de la scène</translation>
    </message>
    <message>
        <source>File (.gif, .webm or .mp4)</source>
        <translation>Fichier (.gif, .webm ou .mp4)</translation>
    </message>
    <message>
        <source>Frames per second</source>
        <translation>Images par seconde</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Durée</translation>
    </message>
    <message>
        <source>Width × height</source>
        <translation>Largeur × hauteur</translation>
    </message>
    <message>
        <source>GIF keeps every method colour exactly; WebM and MP4 are smaller and need even sizes.</source>
        <translation>Le GIF garde exactement la couleur de chaque méthode&#xa0;; WebM et MP4 sont plus légers et demandent des tailles paires.</translation>
    </message>
    <message>
        <source>Writing %1…</source>
        <translation>Écriture de %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Waiting for the runs, reference curves and phase-plane layers still computing (%1 left)…</source>
        <translation>Attente des calculs, courbes de référence et couches du plan de phase encore en cours (%1 restants)…</translation>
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
        <source>off</source>
        <translation>désactivé</translation>
    </message>
    <message>
        <source>The colour of %1, the same in every lesson</source>
        <translation>La couleur de %1, la même dans toutes les leçons</translation>
    </message>
    <message>
        <source>This scene&apos;s colour for the row</source>
        <translation>La couleur choisie par cette scène pour la ligne</translation>
    </message>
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
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>Stability not checked: %1</source>
        <translation>Stabilité non vérifiée&#xa0;: %1</translation>
    </message>
    <message>
        <source>Unstable steps from t = %1: λ = %2, h = %3, |R(hλ)| = %4 &gt; 1, and the growth outside the stability region passed ×%5 despite the error control (see the Stability tab)</source>
        <translation>Pas instables depuis t = %1&#xa0;: λ = %2, h = %3, |R(hλ)| = %4 &gt; 1, et la croissance hors de la région de stabilité a dépassé ×%5 malgré le contrôle de l’erreur (voir l’onglet Stabilité)</translation>
    </message>
    <message>
        <source>Unstable steps from t = %1: λ = %2, h = %3, |R(hλ)| = %4 &gt; 1 while the exact solution does not grow: the step amplifies errors (see the Stability tab)</source>
        <translation>Pas instables depuis t = %1&#xa0;: λ = %2, h = %3, |R(hλ)| = %4 &gt; 1 alors que la solution exacte ne croît pas&#xa0;: le pas amplifie les erreurs (voir l’onglet Stabilité)</translation>
    </message>
    <message>
        <source>h held at the stability limit by the error control: %1 of %2 steps outside the region, their growth bounded (at most ×%3)</source>
        <translation>h maintenu à la limite de stabilité par le contrôle de l’erreur&#xa0;: %1 pas sur %2 hors de la région, leur croissance bornée (au plus ×%3)</translation>
    </message>
    <message>
        <source>The problem itself grows here: λ = %1 at t = %2 (|R(hλ)| = %3, the exact solution&apos;s e^(Re hλ) = %4): not an instability of the method</source>
        <translation>Le problème lui-même croît ici&#xa0;: λ = %1 à t = %2 (|R(hλ)| = %3, e^(Re hλ) = %4 pour la solution exacte)&#xa0;: ce n’est pas une instabilité de la méthode</translation>
    </message>
    <message>
        <source>(one step in %1 checked)</source>
        <translation>(un pas sur %1 vérifié)</translation>
    </message>
    <message>
        <source>Seed %1: %2</source>
        <translation>Graine %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>%1 (seed %2)</source>
        <comment>end error</comment>
        <translation>%1 (graine %2)</translation>
    </message>
    <message>
        <source>End error at seed %1: %2, the distance at the end from the exact or reference solution (the largest of the %3 seeds)</source>
        <translation>Erreur finale à la graine %1&#xa0;: %2, la distance à la fin à la solution exacte ou de référence (la plus grande des %3 graines)</translation>
    </message>
    <message>
        <source>End error: %1, the distance at the end from the exact or reference solution</source>
        <translation>Erreur finale&#xa0;: %1, la distance à la fin à la solution exacte ou de référence</translation>
    </message>
    <message>
        <source>%1 accepted steps, of which %2 by the RK4 starter (at the start, after each event and each change of step)</source>
        <translation>%1 pas acceptés, dont %2 par le démarreur RK4 (au début, après chaque événement et chaque changement de pas)</translation>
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
    <name>fieldlab::JacobianView</name>
    <message>
        <source>Jacobian</source>
        <translation>Jacobienne</translation>
    </message>
    <message>
        <source>Where J is evaluated: a seed, or an equilibrium shown in the view</source>
        <translation>Où J est évaluée&#xa0;: une graine, ou un équilibre affiché dans la vue</translation>
    </message>
    <message>
        <source>finite differences: %1</source>
        <translation>différences finies&#xa0;: %1</translation>
    </message>
    <message>
        <source>compiled analytically; the preset has no formula to show</source>
        <translation>calculée analytiquement ; le champ prédéfini n’a pas de formule à afficher</translation>
    </message>
    <message>
        <source>finite differences: a drawn field has no formula</source>
        <translation>différences finies&#xa0;: un champ dessiné n’a pas de formule</translation>
    </message>
    <message>
        <source>from the preset&apos;s formula</source>
        <translation>d’après la formule du champ prédéfini</translation>
    </message>
    <message>
        <source>Seed %1 (%2)</source>
        <translation>Graine %1 (%2)</translation>
    </message>
    <message>
        <source>Equilibrium (%1)</source>
        <translation>Équilibre (%1)</translation>
    </message>
    <message>
        <source>Add a seed or show the equilibria to evaluate J at a point.</source>
        <translation>Ajoutez une graine ou affichez les équilibres pour évaluer J en un point.</translation>
    </message>
    <message>
        <source>tr J = %1, det J = %2, λ = %3</source>
        <translation>tr J = %1, det J = %2, λ = %3</translation>
    </message>
    <message>
        <source>not finite</source>
        <translation>non finies</translation>
    </message>
</context>
<context>
    <name>fieldlab::LessonOverlay</name>
    <message>
        <source>What to do</source>
        <translation>À faire</translation>
    </message>
    <message>
        <source>What to look for</source>
        <translation>À observer</translation>
    </message>
    <message>
        <source>More (%1/%2) ▸</source>
        <comment>lesson panel: click to see the next page</comment>
        <translation>Suite (%1/%2) ▸</translation>
    </message>
    <message>
        <source>Press %1 to hide this panel.</source>
        <translation>Appuyez sur %1 pour masquer ce panneau.</translation>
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
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>Fit the view to the trajectories (F)</source>
        <translation>Ajuster la vue aux trajectoires (F)</translation>
    </message>
    <message>
        <source>Equal Scales</source>
        <translation>Échelles égales</translation>
    </message>
    <message>
        <source>One unit across is one unit up: a circle is drawn round (off: each range fills its side)</source>
        <translation>Une unité en largeur vaut une unité en hauteur&#xa0;: un cercle est dessiné rond (désactivé&#xa0;: chaque intervalle remplit son côté)</translation>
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
        <source>Flow</source>
        <translation>Flux</translation>
    </message>
    <message>
        <source>Thousands of tracers carried by the field with the scene&apos;s fixed-step methods, overlaid in their colours (show.flow)</source>
        <translation>Des milliers de traceurs emportés par le champ avec les méthodes à pas fixe de la scène, superposés dans leurs couleurs (show.flow)</translation>
    </message>
    <message>
        <source>Flow: the tracers need a plane field of 2 components</source>
        <translation>Flux&#xa0;: les traceurs demandent un champ plan à 2 composantes</translation>
    </message>
    <message>
        <source>Flow: %1</source>
        <translation>Flux&#xa0;: %1</translation>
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
    <message numerus="yes">
        <source>%n run(s) reached t = %1</source>
        <translation>
            <numerusform>%n calcul a atteint t = %1</numerusform>
            <numerusform>%n calculs ont atteint t = %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) reached t = %1 and t = %2</source>
        <translation>
            <numerusform>%n calcul a atteint t = %1 et t = %2</numerusform>
            <numerusform>%n calculs ont atteint t = %1 et t = %2</numerusform>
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
        <source>whole runs, t = %1 to %2</source>
        <translation>calculs entiers, t = %1 à %2</translation>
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
        <source>&amp;New</source>
        <translation>&amp;Nouveau</translation>
    </message>
    <message>
        <source>&amp;Recent Scenes</source>
        <translation>Scènes &amp;récentes</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation>Re&amp;venir à la version enregistrée</translation>
    </message>
    <message>
        <source>Reload the scene as it was last saved</source>
        <translation>Recharger la scène telle qu&apos;elle a été enregistrée pour la dernière fois</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>No recent scenes</source>
        <translation>Aucune scène récente</translation>
    </message>
    <message>
        <source>&amp;Clear Recent</source>
        <translation>&amp;Effacer la liste</translation>
    </message>
    <message>
        <source>Step Back</source>
        <translation>Image précédente</translation>
    </message>
    <message>
        <source>◀ Frame</source>
        <translation>◀ Image</translation>
    </message>
    <message>
        <source>One animation frame back (comma; Left while presenting)</source>
        <translation>Reculer d&apos;une image de l&apos;animation (virgule&#xa0;; Flèche gauche en mode présentation)</translation>
    </message>
    <message>
        <source>Step Forward</source>
        <translation>Image suivante</translation>
    </message>
    <message>
        <source>Frame ▶</source>
        <translation>Image ▶</translation>
    </message>
    <message>
        <source>One animation frame forward (full stop; Right while presenting)</source>
        <translation>Avancer d&apos;une image de l&apos;animation (point&#xa0;; Flèche droite en mode présentation)</translation>
    </message>
    <message>
        <source>Cancel the runs in progress, or leave presentation mode (Esc)</source>
        <translation>Annuler les calculs en cours ou quitter le mode présentation (Échap)</translation>
    </message>
    <message>
        <source>What to Look For</source>
        <translation>À observer</translation>
    </message>
    <message>
        <source>Presentation Mode</source>
        <translation>Mode présentation</translation>
    </message>
    <message>
        <source>Leave Presentation</source>
        <translation>Quitter le mode présentation</translation>
    </message>
    <message>
        <source>Full screen without the docks, with larger text and thicker curves (F11; Esc leaves)</source>
        <translation>Plein écran sans les panneaux, avec un texte plus grand et des courbes plus épaisses (F11&#xa0;; Échap pour quitter)</translation>
    </message>
    <message>
        <source>Next Lesson</source>
        <translation>Leçon suivante</translation>
    </message>
    <message>
        <source>Previous Lesson</source>
        <translation>Leçon précédente</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts…</source>
        <translation>&amp;Raccourcis clavier…</translation>
    </message>
    <message>
        <source>Show what to do and what to look for in this lesson over the canvas (%1)</source>
        <translation>Afficher par-dessus le canevas ce qu&apos;il faut faire et ce qu&apos;il faut observer dans cette leçon (%1)</translation>
    </message>
    <message>
        <source>This scene has no lesson texts to show.</source>
        <translation>Cette scène n&apos;a aucun texte de leçon à afficher.</translation>
    </message>
    <message>
        <source>This is the first lesson of the gallery.</source>
        <translation>C&apos;est la première leçon de la galerie.</translation>
    </message>
    <message>
        <source>This is the last lesson of the gallery.</source>
        <translation>C&apos;est la dernière leçon de la galerie.</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>%1[*] — FieldLab</source>
        <translation>%1[*] — FieldLab</translation>
    </message>
    <message>
        <source>Edit Field</source>
        <translation>Modifier le champ</translation>
    </message>
    <message>
        <source>Change Parameter %1</source>
        <translation>Changer le paramètre %1</translation>
    </message>
    <message>
        <source>Draw Stroke</source>
        <translation>Dessiner un tracé</translation>
    </message>
    <message>
        <source>Erase Stroke</source>
        <translation>Effacer le tracé</translation>
    </message>
    <message>
        <source>Untitled (from %1)</source>
        <translation>Sans titre (d’après %1)</translation>
    </message>
    <message>
        <source>Type Field</source>
        <translation>Saisir le champ</translation>
    </message>
    <message>
        <source>Export Ani&amp;mation…</source>
        <translation>Exporter l’&amp;animation…</translation>
    </message>
    <message>
        <source>Export Animation</source>
        <translation>Exporter l’animation</translation>
    </message>
    <message>
        <source>Animations (*.gif *.webm *.mp4)</source>
        <translation>Animations (*.gif *.webm *.mp4)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exporté</translation>
    </message>
    <message>
        <source>Export cancelled: nothing was written</source>
        <translation>Export annulé&#xa0;: rien n’a été écrit</translation>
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
    <name>fieldlab::RunsCsv</name>
    <message>
        <source>%1: %2</source>
        <translation>%1&#xa0;: %2</translation>
    </message>
</context>
<context>
    <name>fieldlab::SceneCommand</name>
    <message>
        <source>Add Seed</source>
        <translation>Ajouter un point initial</translation>
    </message>
    <message>
        <source>Move Seed</source>
        <translation>Déplacer le point initial</translation>
    </message>
    <message>
        <source>Remove Seed</source>
        <translation>Supprimer le point initial</translation>
    </message>
    <message>
        <source>Add Integrator</source>
        <translation>Ajouter un intégrateur</translation>
    </message>
    <message>
        <source>Remove Integrator</source>
        <translation>Supprimer l&apos;intégrateur</translation>
    </message>
    <message>
        <source>Enable Integrator</source>
        <translation>Activer l&apos;intégrateur</translation>
    </message>
    <message>
        <source>Disable Integrator</source>
        <translation>Désactiver l&apos;intégrateur</translation>
    </message>
    <message>
        <source>Change Method</source>
        <translation>Changer la méthode</translation>
    </message>
    <message>
        <source>Change Step Size</source>
        <translation>Changer le pas</translation>
    </message>
    <message>
        <source>Change Adaptivity</source>
        <translation>Changer l&apos;adaptativité</translation>
    </message>
    <message>
        <source>Change Tolerance</source>
        <translation>Changer la tolérance</translation>
    </message>
    <message>
        <source>Change Newton Mode</source>
        <translation>Changer le mode de Newton</translation>
    </message>
    <message>
        <source>Change Colour</source>
        <translation>Changer la couleur</translation>
    </message>
    <message>
        <source>Change Integrator</source>
        <translation>Changer l&apos;intégrateur</translation>
    </message>
    <message>
        <source>Change Direction of Time</source>
        <translation>Changer le sens du temps</translation>
    </message>
</context>
<context>
    <name>fieldlab::SceneDocument</name>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 refusé&#xa0;: %2</translation>
    </message>
    <message>
        <source>Edit Title</source>
        <translation>Modifier le titre</translation>
    </message>
    <message>
        <source>Edit Description</source>
        <translation>Modifier la description</translation>
    </message>
    <message>
        <source>Change Time Span</source>
        <translation>Modifier l’intervalle de temps</translation>
    </message>
    <message>
        <source>Add Variable %1</source>
        <translation>Ajouter la variable %1</translation>
    </message>
    <message>
        <source>Remove Variable %1</source>
        <translation>Supprimer la variable %1</translation>
    </message>
    <message>
        <source>Add Parameter %1</source>
        <translation>Ajouter le paramètre %1</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a name: a letter, then letters, digits or _</source>
        <translation>«&#xa0;%1&#xa0;» n’est pas un nom&#xa0;: une lettre, puis des lettres, des chiffres ou _</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is taken already</source>
        <translation>«&#xa0;%1&#xa0;» est déjà pris</translation>
    </message>
    <message>
        <source>Remove Parameter %1</source>
        <translation>Supprimer le paramètre %1</translation>
    </message>
    <message>
        <source>Change Slider Range %1</source>
        <translation>Modifier les bornes du curseur de %1</translation>
    </message>
    <message>
        <source>Rename Variable %1 to %2</source>
        <translation>Renommer la variable %1 en %2</translation>
    </message>
</context>
<context>
    <name>fieldlab::SceneFileController</name>
    <message>
        <source>FieldLab</source>
        <translation>FieldLab</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Impossible d’ouvrir %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>A new scene: click the canvas to drop seeds.</source>
        <translation>Nouvelle scène&#xa0;: cliquez sur le canevas pour déposer des points initiaux.</translation>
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
    <message>
        <source>Open Scene</source>
        <translation>Ouvrir une scène</translation>
    </message>
    <message>
        <source>FieldLab scenes (*.json)</source>
        <translation>Scènes FieldLab (*.json)</translation>
    </message>
    <message>
        <source>FieldLab scenes and XPPAUT files (*.json *.ode);;FieldLab scenes (*.json);;XPPAUT files (*.ode)</source>
        <translation>Scènes FieldLab et fichiers XPPAUT (*.json *.ode);;Scènes FieldLab (*.json);;Fichiers XPPAUT (*.ode)</translation>
    </message>
    <message>
        <source>Imported %1 from XPPAUT: save it as a scene to keep it. %2</source>
        <translation>%1 importé depuis XPPAUT&#xa0;: enregistrez-le comme scène pour le garder. %2</translation>
    </message>
    <message>
        <source>%1 no longer exists; it was removed from the recent scenes.</source>
        <translation>%1 n&apos;existe plus&#xa0;; elle a été retirée des scènes récentes.</translation>
    </message>
    <message>
        <source>Save Scene</source>
        <translation>Enregistrer la scène</translation>
    </message>
    <message>
        <source>%1 already exists. Replace it?</source>
        <translation>%1 existe déjà. Voulez-vous le remplacer&#xa0;?</translation>
    </message>
    <message>
        <source>Discard the changes to &apos;%1&apos; and reload it as it was last saved?</source>
        <translation>Abandonner les modifications de «&#xa0;%1&#xa0;» et la recharger telle qu&apos;elle a été enregistrée pour la dernière fois&#xa0;?</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Revenir à la version enregistrée</translation>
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
    <message>
        <source>name</source>
        <translation>nom</translation>
    </message>
    <message>
        <source>Add Parameter</source>
        <translation>Ajouter un paramètre</translation>
    </message>
    <message>
        <source>A new parameter needs a name</source>
        <translation>Un nouveau paramètre doit avoir un nom</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Scène</translation>
    </message>
    <message>
        <source>Every run ends at t1</source>
        <translation>Chaque calcul s’arrête à t1</translation>
    </message>
    <message>
        <source>t0: &apos;%1&apos; is not a number</source>
        <translation>t0 : « %1 » n’est pas un nombre</translation>
    </message>
    <message>
        <source>t1: &apos;%1&apos; is not a number</source>
        <translation>t1 : « %1 » n’est pas un nombre</translation>
    </message>
    <message>
        <source>Title</source>
        <translation>Titre</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Description</translation>
    </message>
    <message>
        <source>t0</source>
        <translation>t0</translation>
    </message>
    <message>
        <source>t1</source>
        <translation>t1</translation>
    </message>
    <message>
        <source>Type This Field</source>
        <translation>Saisir ce champ</translation>
    </message>
    <message>
        <source>Replace the preset by its formula as expressions you can edit</source>
        <translation>Remplacer le champ prédéfini par sa formule, en expressions modifiables</translation>
    </message>
    <message>
        <source>This preset has no formula to type</source>
        <translation>Ce champ prédéfini n’a pas de formule à saisir</translation>
    </message>
    <message>
        <source>Remove the variable %1</source>
        <translation>Supprimer la variable %1</translation>
    </message>
    <message>
        <source>Add Variable</source>
        <translation>Ajouter une variable</translation>
    </message>
    <message>
        <source>One more state component, with its own dX/dt line (0 until typed)</source>
        <translation>Une composante d’état de plus, avec sa propre ligne dX/dt (0 tant qu’elle n’est pas saisie)</translation>
    </message>
    <message>
        <source>The slider&apos;s left end</source>
        <translation>L’extrémité gauche du curseur</translation>
    </message>
    <message>
        <source>The slider&apos;s right end</source>
        <translation>L’extrémité droite du curseur</translation>
    </message>
    <message>
        <source>slider from</source>
        <translation>curseur de</translation>
    </message>
    <message>
        <source>to</source>
        <translation>à</translation>
    </message>
    <message>
        <source>Remove the parameter %1</source>
        <translation>Supprimer le paramètre %1</translation>
    </message>
    <message>
        <source>%1 = %2 is outside its slider&apos;s range, %3 to %4</source>
        <translation>%1 = %2 sort de l’étendue de son curseur, de %3 à %4</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation>%1 : « %2 » n’est pas un nombre</translation>
    </message>
    <message>
        <source>The slider of %1 needs from &lt; to</source>
        <translation>Le curseur de %1 demande de &lt; à</translation>
    </message>
    <message>
        <source>The name of the variable: Enter renames it in every formula</source>
        <translation>Le nom de la variable&#xa0;: Entrée la renomme dans toutes les formules</translation>
    </message>
</context>
<context>
    <name>fieldlab::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>Click</source>
        <translation>Clic</translation>
    </message>
    <message>
        <source>Drop a seed (drag it to move it)</source>
        <translation>Déposer un point initial (faites-le glisser pour le déplacer)</translation>
    </message>
    <message>
        <source>Right-click, Delete</source>
        <translation>Clic droit, Suppr</translation>
    </message>
    <message>
        <source>Remove the seed under the mouse</source>
        <translation>Supprimer le point initial sous la souris</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Molette</translation>
    </message>
    <message>
        <source>Zoom about the cursor</source>
        <translation>Zoomer autour du curseur</translation>
    </message>
    <message>
        <source>Middle-drag</source>
        <translation>Glisser avec le bouton du milieu</translation>
    </message>
    <message>
        <source>Pan the view</source>
        <translation>Déplacer la vue</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Touches</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <source>Drag (3-D view)</source>
        <translation>Glisser (vue 3D)</translation>
    </message>
    <message>
        <source>Rotate the camera about the box</source>
        <translation>Tourner la caméra autour de la boîte</translation>
    </message>
    <message>
        <source>Wheel (3-D view)</source>
        <translation>Molette (vue 3D)</translation>
    </message>
    <message>
        <source>Move the camera nearer or further</source>
        <translation>Approcher ou éloigner la caméra</translation>
    </message>
    <message>
        <source>0 (3-D view)</source>
        <translation>0 (vue 3D)</translation>
    </message>
    <message>
        <source>Reset the camera</source>
        <translation>Remettre la caméra en place</translation>
    </message>
    <message>
        <source>1, 2, 3 (3-D view)</source>
        <translation>1, 2, 3 (vue 3D)</translation>
    </message>
    <message>
        <source>Look at the i–j, i–k or j–k plane</source>
        <translation>Regarder le plan i–j, i–k ou j–k</translation>
    </message>
    <message>
        <source>O (3-D view)</source>
        <translation>O (vue 3-D)</translation>
    </message>
    <message>
        <source>Switch between perspective and orthographic projection</source>
        <translation>Passer de la perspective à la projection orthographique et inversement</translation>
    </message>
</context>
<context>
    <name>fieldlab::SizeRow</name>
    <message>
        <source> px</source>
        <translation>&#xa0;px</translation>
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
    <message>
        <source>
hλ outside, but the exact solution grows too</source>
        <translation>
hλ hors de la région, mais la solution exacte croît aussi</translation>
    </message>
    <message>
        <source>hλ along the run</source>
        <translation>hλ le long du calcul</translation>
    </message>
    <message>
        <source>hλ outside: the problem grows</source>
        <translation>hλ hors de la région&#xa0;: le problème croît</translation>
    </message>
    <message>
        <source>
hλ outside: this step amplifies errors</source>
        <translation>
hλ hors de la région&#xa0;: ce pas amplifie les erreurs</translation>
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
    <message>
        <source>Tolerance on a logarithmic scale: one decade per %1 notches</source>
        <translation>Tolérance sur une échelle logarithmique&#xa0;: une décade pour %1 crans</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>Tolérance</translation>
    </message>
    <message>
        <source>Tolerance exactly: a number (1e-6, 0.001)</source>
        <translation>Tolérance exactement&#xa0;: un nombre (1e-6, 0.001)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a tolerance: type a positive number such as 1e-6</source>
        <translation>«&#xa0;%1&#xa0;» n’est pas une tolérance&#xa0;: tapez un nombre positif comme 1e-6</translation>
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
        <source>%1: %2</source>
        <comment>integrator: component</comment>
        <translation>%1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Seed %1 against t</source>
        <translation>Point initial %1 en fonction de t</translation>
    </message>
    <message>
        <source>This scene has no particles to plot against t.</source>
        <translation>Cette scène n’a aucune particule à tracer en fonction de t.</translation>
    </message>
    <message>
        <source>Click a seed to plot it against t. This scene has none yet: click in the plane to place one.</source>
        <translation>Cliquez sur un point initial pour le tracer en fonction de t. Cette scène n’en a pas encore&#xa0;: cliquez dans le plan pour en placer un.</translation>
    </message>
    <message>
        <source>Particle %1 (pinned) against t</source>
        <translation>Particule %1 (fixée) en fonction de t</translation>
    </message>
    <message>
        <source>Particle %1 against t</source>
        <translation>Particule %1 en fonction de t</translation>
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
