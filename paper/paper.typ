// Reproduction report of Pednekar, Chun & Morris (2018), written for polysusp.
// Built by `snakemake -j2 paper` into results/paper/paper.pdf with Typst (the `typst` package
// from PyPI, its embedded fonts only): python -m polysusp.figures.typeset. Every number below
// comes from generated snippets (parameters.typ etc., written by polysusp.figures.snippets)
// and generated tables; where they are is given by sys.inputs (figures, tables, generated),
// paths from the project root, which is the workflow's working directory. Do not type results
// into this file.

#let figures = sys.inputs.figures
#let tables = sys.inputs.tables
#let generated = sys.inputs.generated
// as modules with a prefix: a bare name such as `mu` would shadow the symbol in math
#import generated + "/parameters.typ" as run
#import generated + "/highlights.typ" as res
#import generated + "/scorecard.typ" as score

#let fig(name, width) = image(figures + "/" + name + ".pdf", width: width)
// figure kind explicit: an included file is not recognised as a table
#let tab(name) = include tables + "/" + name + ".typ"
// a reference by number only ("Figures 1–10")
#let num(label) = ref(label, supplement: none)

#set document(
  title: "Bidisperse and polydisperse dense suspensions in simple shear: a reproduction of Pednekar, Chun & Morris (2018) with polysusp",
  author: "The polysusp developers",
  date: none,
)
#set page(paper: "a4", margin: 2.3cm, numbering: "1")
#set text(font: "New Computer Modern", size: 11pt, lang: "en")
#set par(justify: true)
#set heading(numbering: "1")
#show heading: set block(above: 1.4em, below: 0.8em)
#set figure(gap: 0.8em)
#show figure.where(kind: table): set figure.caption(position: top)
#show figure.caption: set text(size: 0.9em)
#show figure.caption: it => block(width: 100%)[
  #set align(left)
  #strong[#it.supplement #context it.counter.display(it.numbering)#it.separator]#it.body
]
#show figure: set block(breakable: false, above: 1.6em, below: 1.6em)
// a table longer than a page goes on over the next one, its header repeated
#show figure.where(kind: table): set block(breakable: true)
#show table: set text(size: 9pt)
#show table: set par(justify: false)

#align(center)[
  #text(size: 16pt)[Bidisperse and polydisperse dense suspensions in simple shear:\
    a reproduction of Pednekar, Chun & Morris (2018) with polysusp]
  #v(0.8em)
  #text(size: 12pt)[The polysusp developers]
  #v(0.4em)
  #text(size: 12pt)[Campaign tier: #run.tier]
  #v(1em)
]

#align(center)[#block(width: 85%)[
  #set align(left)
  #set text(size: 10pt)
  #align(center)[*Abstract*]
  We rerun the simulation study of Pednekar, Chun and Morris (J. Rheol. 62, 513, 2018) with
  polysusp, an independent implementation of the lubrication-flow plus discrete-element
  (LF-DEM) model, and regenerate every one of its figures and tables from our own runs. This
  document was produced by the workflow for the #run.tier tier: #run.n-runs simulations of
  #run.n-cases suspensions. Of the #score.claims-total quantitative statements of the paper
  that we test, #score.verdict-summary (@sec:scorecard).
]]

= What is reproduced
The original study asks how the width and the shape of the particle size distribution change
the shear viscosity, the normal stress differences and the particle pressure of a
non-Brownian suspension close to jamming. It first revisits bidisperse suspensions (size
ratio $delta = a_l \/ a_s$, large-particle volume share $zeta = phi_l \/ phi$), then compares
suspensions whose radii follow truncated normal or log-normal distributions of
polydispersity $alpha$ with bidisperse suspensions that share their first three moments. Its
central statement is that, once the volume fraction is scaled by the jamming fraction
$phi_m$, all these suspensions follow one viscosity curve, and that a polydisperse suspension
and its moment-matched bidisperse counterpart have the same rheology.

We rebuild this chain end to end: sampling of the size distributions and of their equivalent
bidisperse systems, LF-DEM runs, time averages with error bars, Maron–Pierce fits of
$phi_m$, and the figures. The correspondence with the paper is one to one: our
Figures #num(<fig:illustration>)–#num(<fig:particle_stress>) are its Figures 1–10 and our
Tables #num(<tab:distributions>) and #num(<tab:equivalent>) its Tables 1 and 2.

= Model and parameters actually used
Particles are rigid spheres in a Newtonian solvent of viscosity $eta_0$ sheared at rate
$dot(gamma)$ in a cubic Lees–Edwards cell, with $x$ the flow, $y$ the velocity-gradient and
$z$ the vorticity direction. Each particle is free of force and torque: the pairwise
leading-order lubrication forces between near neighbours (cut off beyond a gap of
#run.lub-max-gap mean radii and regularised by a roughness #run.roughness) balance
linear-spring contact forces with Coulomb friction of coefficient $mu = #run.mu$. Lengths are
in units of the number-mean radius $chevron.l a chevron.r$, stresses in $eta_0 dot(gamma)$,
and time is strain.
The contact stiffness is chosen per run so that overlaps stay small; its value is stored in
every run file.

In this tier the runs have #run.n-particles particles ($N$) and last a strain of #run.strain,
of which the first #run.transient strain units are discarded. Each suspension is simulated
with #run.n-seeds independent initial configuration(s) (seed numbers #run.seeds), at the
volume fractions $phi$ = #run.phi-values. The suspensions are: #run.cases-per-family. Every
error bar is one standard error, estimated as recorded in the datasets: #res.error-method.
The paper used $N = 1000$ (and $2000$ for a finite-size check), a strain of 30 with a
transient of 2, and $phi$ between 0.4
and 0.6; smaller tiers are cheaper versions of the same pipeline and their figures say which
data they lack.

= Size distributions
@tab:distributions lists the two distribution families and @tab:equivalent the skewness of
each and the bidisperse system with the same polydispersity $alpha$ and skewness $S$ at mean
radius one. @fig:psd_pdf shows the densities and @fig:psd_hist the sampled radii at one
polydispersity next to their equivalent bidisperse systems.

#figure(
  kind: table,
  tab("table1"),
  caption: [Parameters of the normal and log-normal radius distributions (our Table 1).],
) <tab:distributions>

#figure(
  kind: table,
  tab("table2"),
  caption: [Skewness and equivalent bidisperse systems of the normal and log-normal
    distributions (our Table 2).],
) <tab:equivalent>

#figure(
  fig("illustration", 80%),
  caption: [Slices through two simulated suspensions: #run.illustration-left (a) and its
    equivalent bidisperse suspension (b), cut by the mid-plane normal to the gradient
    direction. Discs are the sections of the spheres; the colour gives the radius of the
    sphere.],
) <fig:illustration>

= Bidisperse suspensions
@fig:eta_zeta shows how the relative viscosity depends on the composition at fixed $phi$ for
three size ratios; @fig:bidisperse_rheology adds the normal stress differences and the
particle pressure at several volume fractions. @fig:pair_distribution gives the pair
distribution functions of small and large particles in the flow-gradient plane.
@fig:collapse shows the viscosity against $phi$ and against $phi \/ phi_m$, with $phi_m$
from a weighted least-squares fit of $eta_r = (1 - phi \/ phi_m)^(-2)$ to each suspension
(@tab:phim). For the monodisperse suspension we find
$phi_m = #res.phi-m-mono plus.minus #res.phi-m-mono-err$; its viscosity at
$phi = #res.phi-mono-max$ is $eta_r = #res.eta-mono-max plus.minus #res.eta-mono-max-err$.

#figure(
  fig("eta_zeta", 55%),
  caption: [Relative viscosity of bidisperse suspensions against the large-particle volume
    share $zeta$ for each size ratio $delta$; the end points are the monodisperse suspension
    and the dashed line marks $zeta = 0.5$.],
) <fig:eta_zeta>

#figure(
  fig("bidisperse_rheology", 85%),
  caption: [Bidisperse rheology against $zeta$ at several volume fractions: (a) relative
    viscosity, (b) first and (c) second normal stress difference, (d) particle pressure.],
) <fig:bidisperse_rheology>

#figure(
  fig("pair_distribution", 100%),
  caption: [Pair distribution functions in the flow-gradient plane (rows: small-small,
    large-small, large-large pairs; columns: $zeta$), distances in small-particle radii, one
    colour scale; the compressional quadrants are the second and the fourth.],
) <fig:pair_distribution>

#figure(
  fig("collapse", 95%),
  caption: [Viscosity of bidisperse and monodisperse suspensions (a) against $phi$ with the
    fitted Maron–Pierce curves and (b) against $phi \/ phi_m$ with $(1 - phi \/ phi_m)^(-2)$.],
) <fig:collapse>

#figure(
  kind: table,
  tab("phi_m"),
  caption: [Jamming fractions from Maron–Pierce fits to each suspension of this tier.],
) <tab:phim>

= Polydisperse suspensions
@fig:collapse_poly adds the normal and log-normal suspensions to the collapse.
@fig:poly_rheology compares the rheology of each polydisperse suspension with that of its
equivalent bidisperse system, and @fig:particle_stress resolves the hydrodynamic stress by
particle size.

#figure(
  fig("psd_pdf", 45%),
  caption: [Probability densities of the normal and log-normal radius distributions for each
    polydispersity.],
) <fig:psd_pdf>

#figure(
  fig("collapse_poly", 62%),
  caption: [The collapse of panel (b) of @fig:collapse with the normal and log-normal
    suspensions added, each against its own $phi \/ phi_m$.],
) <fig:collapse_poly>

#figure(
  fig("psd_hist", 90%),
  caption: [Histograms of sampled radii with the equivalent bidisperse systems and the
    analytic density.],
) <fig:psd_hist>

#figure(
  fig("poly_rheology", 80%),
  caption: [Rheology against polydispersity $alpha$, normal (left) and log-normal (right)
    suspensions as solid lines, equivalent bidisperse systems dashed: (a, b) relative
    viscosity, (c, d) $N_1$, (e, f) $N_2$, (g, h) particle pressure.],
) <fig:poly_rheology>

#figure(
  fig("particle_stress", 95%),
  caption: [Time-averaged hydrodynamic shear stresslet of each particle against its radius
    for normal (a) and log-normal (b) suspensions, with bin means and the equivalent
    bidisperse systems (dashed).],
) <fig:particle_stress>

= Predicting $phi_m$ from a size distribution <sec:prediction>
The paper's conclusion, that a polydisperse suspension has the jamming fraction of its
equivalent bidisperse system, makes $phi_m$ a function of the size distribution alone. We
test it as a prediction. The bidisperse and monodisperse Maron–Pierce fits of this tier give
a map $phi_(m) (delta, zeta)$: piecewise linear on a triangulation of the fitted points in
$(ln delta, zeta)$, closed by the monodisperse value along $delta = 1$, $zeta = 0$ and
$zeta = 1$, with the fits' errors and a leave-one-out interpolation error. Each polydisperse
suspension's sampled radii give $alpha$, $S$ and its equivalent $(delta, zeta)$, hence a
predicted $phi_m$ with the map's error, which @fig:phi_m_predicted compares with the fit to
the suspension's own simulations. A prediction counts as reproduced when the difference is
zero within its interval (two standard errors, widened to the Student quantile of the fit's
degrees of freedom) and that interval stays inside $plus.minus 0.01$ (at
$phi \/ phi_m = 0.95$ an error of 0.01 in $phi_m$ moves $eta_r$ by about 40 %); the
verdicts are rows of @tab:claims. #score.prediction-summary
The same map is the command `polysusp predict`, which reads a measured size distribution.

#figure(
  fig("phi_m_predicted", 95%),
  caption: [Jamming fraction predicted from the size distribution: (a) the map of the
    bidisperse fits with the equivalent points of the polydisperse suspensions; (b) predicted
    against fitted $phi_m$.],
) <fig:phi_m_predicted>

= Reproduction scorecard <sec:scorecard>
@tab:claims confronts each quantitative statement of the paper with our value and its error,
and @tab:scorecard condenses the verdicts. A verdict takes our interval as the value plus or
minus $t$ standard errors, $t$ the Student quantile of the error's degrees of freedom at the
level of two normal standard deviations; an error whose run holds fewer than 8 independent
samples, or a point at $phi >= 0.58$ with fewer than 3 seeds, decides nothing. Of #score.claims-total statements,
#score.verdict-summary.
The criterion of each test is recorded in `results/tables/claims.csv`.

#figure(
  kind: table,
  tab("claims"),
  caption: [Statements of the paper, their values there and here.],
) <tab:claims>

#figure(
  kind: table,
  score.scorecard-table,
  caption: [Scorecard of the reproduction.],
) <tab:scorecard>

= Where we differ and why
Three differences are deliberate. (i) Smaller tiers use fewer particles, shorter runs, fewer
seeds and fewer volume fractions than the paper; their figures carry a note for every panel
that lacks data, and their scorecard marks what cannot be tested. (ii) The slices of
@fig:illustration replace the paper's three-dimensional renderings. (iii) In
@fig:particle_stress we add bin means with standard errors to the per-particle scatter so
that every simulated point has an error bar. #res.layered-sentence The model itself follows the
published LF-DEM formulation; differences in the numbers come from the statistics of our
runs and from details of the implementation documented with the code.
