# in.rake -- rake one powder layer over the build platform (stage 2 of
# ../shared/spec/process-study.md; issue 3, items 4 and 6)
#
# A powder supply is poured, without cohesion, onto a supply floor at the
# blade's height and over the run-in floor below it, between the blade and
# a gate at the platform's start, and packs densely; then the cohesion is
# switched on and the gate removed (issue 14, item 4). A blade (STL mesh,
# fix move/mesh linear) moves along +x at vblade = 150 mm/s with its
# bottom edge gap = 60 um above the platform, takes the whole supply off
# its floor, over the run-in and over the platform; the surplus is pushed
# past the end of the platform (x > xplat_hi: counted and deleted); the
# bed settles and is written, with a mass account.
# Why the heap covers the run-in from the start: a heap that starts on the
# supply floor, all of it above the blade's bottom edge, is carried by the
# blade over the run-in and the platform and never comes down into the
# gap. At this scale the cohesion holds the heap together as one solid
# body and its adhesion to the blade's face holds its weight (measured, the
# quick study's layer 1, E 1e7, with the supply behind a gate at the step
# and fix mesh/surface/stress: from 0.4 ms after the heap left the supply
# floor until it reached the platform's end the blade took a downward
# pull of 5.8-7.9e-7 N from it, its weight being 5.3e-7 N, the run-in
# floor < 7e-9 N and the platform 0; every
# particle in front of the blade, next to the floor too, moves at 0.150
# m/s; 45 of 1050 particles left, 1 in the raked region). So, too, with
# the walls' (floors' and blade's) friction 1.0 and rolling friction 0.5
# against the particles, the blade at 50 mm/s, twisting
# off, a cohesive pour, or the blade starting 30 um behind the heap (0-8
# particles in the raked region). A machine's heap, millimetres high,
# rests on the deck it is pushed over; here the heap rests on the run-in
# floor from the start, and the blade shears it at its bottom edge: mean
# x speed 0.02-0.12 m/s of the particles within 20 um of the floor, 0.15
# above 60 um; 163 of 1050 left, 73 in the raked region, coverage 0.239 (in
# the quick study's window) against 0.040. What it leaves is the powder that
# lay below the blade's edge: on a longer platform that is spent and the
# rest of the heap rides on the blade again (the default study, below).
# Contact: Hertz-Mindlin with JKR adhesion, the project's model jkr
# (contact-models/README.md), particle-particle and particle-wall, with
# rolling resistance cdt.
#
# Run (serial; the LIGGGHTS built by etc/build-liggghts, Debian's stock
# liggghts has no model jkr):
#     source etc/bashrc
#     cd liggghts-inputs
#     stdbuf -o0 liggghts-pbf -in in.rake -log none -var outdir /tmp/rake
# From another directory pass the mesh script:
#     liggghts-pbf -in /path/in.rake -log none -var outdir /tmp/rake \
#         -var meshtool /path/liggghts-inputs/meshes/make_meshes.py \
#         -var decks /path/liggghts-inputs
# Another floor (e.g. the solidified surface of the previous layer):
#     ... -var floor /path/floor.stl -var zplat <nominal platform z>
# Every parameter below is an index variable: "-var name value" overrides
# it. Read the deck with -in (the settling loops use "jump SELF"). outdir
# is created (its parent must exist); the deck logs to ${outdir}/log.liggghts.
# stdbuf -o0 keeps the last lines of an Error::one abort (design.md).
#
# Output (in ${outdir}):
#     particles.dump   text dump of the final state, header
#                      "ITEM: ATOMS id type x y z radius vx vy vz " (SI),
#                      sorted by id, type 1; what surface-bridge reads
#     heap.dump        the supply as raked (dense, cohesive), same columns
#     floor_flat.stl, supply.stl, step.stl, gate.stl, runin.stl, blade.stl
#                      the meshes as used (the blade at its start position);
#                      meshes_final_<step>.stl, all of them at the end
#                      (write_dump mesh/stl); ParaView opens STL
#     log.liggghts     with the lines "POURED: ...", "RAKED: ..." and
#                      "MASS: inserted N platform N runin N supply N past N
#                      lost N", the mass account, which adds up exactly
#   ParaView file of the particles: this LIGGGHTS build has no VTK
#   (design.md: built without VTK 6; dump custom/vtk left out), so the
#   bridge writes it from the dump:
#       surface-bridge particles-vtp --dump particles.dump --out particles.vtp
#   (point data radius, id, type, velocity; Point Gaussian representation
#   scaled by radius shows the spheres).
#
# Geometry (x raking direction, y across, periodic; z up; design.md):
#
#   z ^    blade (moves +x)
#     |   |###|                       | gate (while pouring)
#     |   |###| ::::::::::::::::::::: |
#     |   |###| ::supply::::::::::::: |
#     |   +---+-------------+:::::::::|  supply floor at zblade = zplat + gap
#     |                     |:::::::::|  step
#     +---------------------+---------+----------------------+.......> x
#   xlo  xblade0      xsup_lo    xsup_hi  xplat_lo (0)    xplat_hi    xhi
#                                 run-in floor    platform floor  past the
#                                 (flat, zplat)   (${floor})      end
#
#   - supply floor: flat mesh at zblade from xlo to xsup_hi = xplat_lo -
#     runin, with the step (a vertical wall) down to zplat at xsup_hi;
#     run-in floor: flat at zplat from xsup_hi to xplat_lo; the gate at
#     xplat_lo from zplat up while the supply is poured; all generated.
#     Platform floor: -var
#     floor FILE.stl (any STL surface over xplat_lo..xplat_hi x ylo..yhi),
#     default ${outdir}/floor_flat.stl, flat at zplat, which the deck
#     writes. All meshes are in ONE fix wall/gran (design.md). Where two
#     meshes meet a particle touching both edges gets an edge contact from
#     each: a small local stiffening, no leak.
#   - past the end: xplat_hi..xhi = xplat_hi + 4 dmax, no floor; the
#     particles there are counted and deleted every half a largest
#     diameter of blade travel.
#   - blade: a bar of thickness tblade and height hblade (up to just below
#     the box top), spanning y exactly ylo..yhi without end caps (the
#     periodic image continues it; caps on the periodic faces would be
#     duplicate elements, design.md). Its bottom edge is at
#     zblade = zplat + gap; with a custom floor, zplat is the nominal
#     platform level and the effective gap (zblade - local floor height) is
#     for the bridge's bed metrics.
#   - the blade starts just behind the supply (front at xsup_lo - 2 um) and
#     stops with its front 2 um before xplat_hi; then it stays there and
#     the bed settles. "Raked region" below: xplat_lo .. (blade back at its
#     stop).
#
# Defaults: platform 1.0 x 0.5 mm after a 0.2 mm run-in, 2610 particles
# (dosing 1.5 of the 1738 that fill run-in and platform up to the blade at
# packing 0.55), supply 0.5 mm long. Measured with the deck before issue
# 14 (platform 1.0 x 0.3 mm, no run-in, 1500 particles poured cohesive onto
# a supply floor at zplat; seed defaults, gamma 8e-3, E 1e9): 1.5e6 steps,
# 650 s wall on a shared core (340 s CPU), ~2-4e6 particle-steps/s; 1299
# pushed off the end, 84 in the raked region (coverage 0.16:
# cases/raking/powder-bed-raking/README.md). The present defaults are not
# measured. Measured with the supply poured over the run-in (one core,
# gamma 8e-3):
#   - the quick study's layer 1 (E 1e7, platform 0.4 x 0.48 mm, run-in 0.1
#     mm, 1050 particles): 24.9 s CPU; MASS: 102 on the platform, 61 on the
#     run-in, none on the supply, 887 past the end, none lost; 73 in the
#     raked region, coverage 0.239 (with the supply behind a gate at the
#     step: 21.0 s CPU, 24, 21, 0, 1005, 0; 1 in the raked region, 0.040);
#     on 2 ranks (study.quick's dem stage, another realisation): 118, 59,
#     0, 873, 0; 66 in the raked region, coverage 0.261;
#   - the default study's layer 1 (E 1e9, platform 0.9 x 0.5 mm, run-in 0.2
#     mm, supply 0.5 mm, 2400 particles): 599 s CPU; MASS: 76 on the
#     platform, 127 on the run-in, none on the supply, 2196 past the end, 1
#     lost; 62 in the raked region (8 with the gate at the step, 2 ranks),
#     coverage 0.081. Its bed thins along x: per 100 um of platform 21,
#     12, 10, 5, 6, 5, 0, 3 particles (and 14 under the blade at its stop).
#     The heap leaves what lay below the blade's edge (the run-in's fill)
#     over the run-in and the first 0.3 mm; the rest of it, poured onto the
#     supply floor above the edge, rides on the blade as before.
# The heap as raked (heap.dump, surface-bridge bed-metrics): packing
# fraction 0.59-0.62 inside it (four realisations with the gate at the
# step), 0.62 over the supply floor with the run-in filled (the quick
# study's seeds), 0.57 in its bottom 60 um there.
# Scaling: the cost is ~ (particles) x (steps); steps ~ (xsup + runin +
# platform length) / vblade / dt + pour + settle. The dosing check says
# how many particles a platform needs; xsup / zins_hi must hold them.
# Raising E by k multiplies the steps by sqrt(k) (dt ~ 1/sqrt(E)).
#
# Bad input (tests/liggghts/rake_bad_input.sh): an "ERROR: in.rake: ..."
# line naming the parameter or file, exit status 1, before LIGGGHTS' own
# commands meet the value: gamma <= 0; E <= 0; npart < 1; d50 <= 0;
# gsd < 1; a periodic width below 15 d50; curvature outside (0, 60] deg;
# runin <= 0; dosing < 1.5; npart below dosing x the particles the run-in
# and the platform take (the message gives both numbers); a PSD whose
# largest particles do not fit the supply block; zins_lo at or below the
# supply floor; a platform floor that does not exist, is empty, is not an
# STL file, has no or degenerate triangles, does not cover the platform
# (extent or holes) or is not between the box bottom and the blade
# (make_meshes.py check-floor); fewer particles inserted than the dosing
# needs (after the first step).
#
# Number of processes: insert/pack inserts a different realisation on a
# different number of MPI ranks; compare runs at equal rank counts. The
# ranks split the periodic width y (processors 1 * 1, below).

# ---------------------------------------------------------------- parameters
variable outdir     index out.rake
variable decks      index .           # directory of in.powder (included)
variable meshtool   index ${decks}/meshes/make_meshes.py   # STL writer (python3)
variable deck       string in.rake    # this deck's name, for the errors of in.powder
# platform floor: an STL surface; default the flat one the deck writes
variable floor      index ${outdir}/floor_flat.stl

# random seeds: primes > 10000, all different (as in in.pour_settle):
# seed moves the insertion positions, seed_psd the size classes
variable seed       index 32452843
variable seed_psd   index 15485867

# domain [m]
variable xplat_lo   index 0.0         # platform start (the run-in ends here)
variable xplat_hi   index 1.0e-3      # platform end = box end (x fixed)
variable ylo        index 0.0
variable yhi        index 0.5e-3      # periodic width: >= 15 d50 (checked)
variable zplat      index 0.0         # platform (and run-in floor) z
variable zlo        index -0.05e-3    # box bottom: below the lowest floor point
variable zhi        index 1.16e-3     # box top: twice the pour's height above the supply floor (the blade heaps the powder up its face)
variable xsup       index 0.5e-3      # length of the powder supply (x)
variable runin      index 0.2e-3      # blade travel over a flat floor before the platform

# blade
variable vblade     index 0.15        # [m/s] spec: 150 mm/s
variable gap        index 60.0e-6     # [m] spec: 60 um above zplat
variable tblade     index 0.1e-3      # [m] thickness (x)
# blade top: 5 um below the box top (hblade computed below)

# pouring the supply: npart particles placed at random without overlap in
# the block xsup_lo..xplat_lo x ylo..yhi x zins_lo..zins_hi (above the
# supply floor at the blade's height and over the run-in), with initial
# vertical velocity vz0 (downwards, to shorten the fall: from 0.55 mm at
# -0.1 m/s the fall takes ~4 ms instead of 10 ms), into the box of blade,
# supply floor, run-in floor and gate, without cohesion (see "1: pour the
# supply").
variable npart      index 2610        # dosing 1.5 needs 2607 (below)
variable zins_lo    index 0.065e-3
variable zins_hi    index 0.61e-3
variable vz0        index -0.1
variable gravity    index 9.81
# dosing: npart must be at least dosing x the particles that fill the
# run-in and the platform up to the blade at the packing fraction packing
# (checked before the first step; see "dosing" below)
variable dosing     index 1.5
variable packing    index 0.55

# material: Ti-15Mo-5Zr-3Al. PLACEHOLDERS as in in.pour_settle (see the
# reasons there) until the material file exists:
#   dens 5000 kg/m^3 (rule of mixtures 4.90, quoted 5.0-5.1 g/cm^3),
#   nu 0.33, restitution 0.5, sliding 0.5, rolling 0.05 (range of DEM
#   studies of gas-atomised Ti-6Al-4V spreading). Walls (type 2: floors
#   and blade) get the same values (they are metal too).
variable dens       index 5000.0
variable nu         index 0.33
variable rest       index 0.5
variable fric       index 0.5
variable rfric      index 0.05
# gamma: JKR surface energy [J/m^2] in the spec's convention (pull-off
# 3 pi gamma R*, contact-models/README.md), particle-particle and
# particle-wall. DEFAULT 8e-3 J/m^2 IS NOT CALIBRATED: it is the middle of
# the study's sweep (7-10 mJ/m^2) until cases/calibration/angle-of-repose gives the
# fitted value; pass it with -var gamma (> 0, checked).
variable gamma      index 8.0e-3
# Young's modulus, REDUCED for speed (item 6 of issue 3). Bulk alloy
# 44-80 GPa; here E = 1e9 Pa for particles and walls (dt ~ E^(-1/2): the
# bulk value would take 7-9x the steps). Why it is allowed:
#   - model jkr's pull-off force 3 pi gamma R* does not depend on E
#     (tested by tests/liggghts/jkr_*pulloff.sh with E / 100), so the
#     strength of the adhesion is the physical one;
#   - the overlaps stay small: the JKR equilibrium overlap at zero load is
#     delta_0 = a_0^2/(3R*) with a_0^3 = 6 pi gamma R*^2/E*; for two
#     smallest particles (R* = 4.1 um) at E = 1e9, E* = 5.6e8 Pa:
#     a_0 = 0.16 um, delta_0 = 0.002 um, 0.03 % of their radius; a 0.15 m/s
#     impact of the smallest particle on the blade, 0.03 um (0.4 %);
#   - what does change with E is the work of separation (~ E^(-2/3)): at
#     E = 1e7 and 1e8 poured powder builds a column instead of a cone
#     (cases/calibration/angle-of-repose/README.md), at 1e9 a cone. The raked bed of
#     this deck (seed defaults, gamma 8e-3, one run each; coverage and
#     packing fraction of the raked region by surface-bridge bed-metrics):
#     E 1e7: 0.063, 0.018; E 1e9: 0.157, 0.049; E 1e10: 0.148, 0.043
#     (1e10 with "hard_particles yes", 880 s against 650 s). Between 1e9
#     and 1e10 the bed no longer changes beyond the seed-to-seed spread
#     (cases/raking/powder-bed-raking/README.md), 1e7 halves it: 1e9 is the
#     smallest E that gives the bed of the stiffer powder. The angle of
#     repose at two values of E (item 6) is still owed.
#   E outside 5e6..1e9 Pa needs soft_particles/hard_particles (README).
variable E          index 1.0e9

# contact model: normal jkr with no cohesion model (this deck's physics),
# or, for the speed benchmark benchmarks/rake-jkr-vs-stock only,
# LIGGGHTS' stock "-var normal hertz -var cohesion sjkr". Tangential
# history and rolling cdt in both. sjkr adds k A (A the overlap circle,
# ~2 pi R* delta) while particles overlap; it has no gamma, so its energy
# density k [J/m^3] (cohesionEnergyDensity, unused by jkr) is, unless
# -var sjkr_k is given, the value for which the largest net attraction of
# hertz + sjkr between two median spheres (R* = d50/4) equals model jkr's
# pull-off 3 pi gamma R*: F(delta) = 2 pi k R* delta - (4/3) E* R*^(1/2)
# delta^(3/2) peaks at (2 pi k)^3 R*^2 / (12 E*^2), hence
# k = (9 gamma E*^2 / (2 pi^2 R*))^(1/3) (5.2e6 J/m^3 at gamma 8e-3, E 1e9).
variable normal     index jkr
variable cohesion   index off
# the contact model's settings: model jkr with Marshall's twisting
# resistance (contact-models/README.md), as in.repose, where gamma is
# calibrated. Without it a particle can spin about its contact normal for
# good: seen here, one of the 43 left behind the blade still at 45 mm/s
# 10 ms after the blade stopped. A setting is a keyword and its value; the
# stock benchmark passes one that model hertz has, at its default:
# -var contact_setting tangential_damping -var contact_value on.
variable contact_setting index twisting
variable contact_value   index on

# particle size distribution: log-normal by mass, d50 = 31.9 um (spec),
# geometric standard deviation gsd = 1.35 (typical gas-atomised 1.3-1.4,
# not published for this powder), discretised into 7 classes
# d_k = d50 * gsd^(0.75 k), k = -3..3, with the standard-normal mass
# fractions of bins of width 0.75 ln gsd (the outer classes take the
# tails); the table, the derivation and the defaults of d50 and gsd are in
# in.powder:
#   class   1      2      3      4      5      6      7
#   d/um  16.24  20.34  25.47  31.90  39.95  50.04  62.67   (gsd 1.35)
#   mass  .03040 .09990 .22353 .29234 .22353 .09990 .03040

# integration: dt = dtfrac x the Rayleigh time of the smallest class
# (in.powder). Defaults (E 1e9): T_R = 1.00e-7 s, dt = 2.0e-8 s, and
# the Hertz contact of the smallest particle with the blade at 0.15 m/s
# lasts ~5.7e-7 s = 29 steps. dt on the command line overrides.
variable dtfrac     index 0.2
variable skin       index 10.0e-6      # neighbour skin [m] (~0.3 d50)
# contact curvature of the platform floor [deg], fix mesh/surface's
# curvature (LIGGGHTS 3.8 doc/fix_mesh_surface.txt, surface_mesh_I.h):
# neighbouring facets whose normals differ by less than this are one
# surface: the contact history goes on from facet to facet and their shared
# edge gives no contact of its own; across a steeper fold the edge is a
# contact and the history starts anew. LIGGGHTS' default is 0.26 deg
# (cos = 1 - 1e-5), made for CAD meshes. On a sampled rough floor (the
# 10 um lattice of tests/tools/make_sampled_floor.sh, 0.4 x 0.48 mm) the
# folds between neighbouring facets are (quantiles 10/25/50/75/90 %)
# 0.2/2.7/10/23/36 deg: below ~5 deg the noise of the iso-surface on flat
# ground, above ~10 deg the caps' curvature (spacing / cap radius
# 10/25 um = 23 deg). 5 deg joins the first (35 % of the folds, against
# 10 % at the default) and keeps the second as edges; over a fold below
# 5 deg with no edge contact a sphere sinks at most R (1 - cos 2.5 deg) =
# 0.03 um for the largest (R = 31 um), below its contact overlaps.
# curvature_tolerant stays "no": a sliver triangle with an angle above
# 180 - 5 deg stops LIGGGHTS ("Bad mesh"); the lattice's largest is 128 deg.
variable curvature  index 5.0

# run control
variable tpour_min  index 4.0e-3       # [s] pour at least this long
variable tpour_max  index 10.0e-3      # [s] then until at rest, at most this
variable tsettle_max index 10.0e-3     # [s] after the blade stopped
variable tchunk     index 0.5e-3       # [s] check interval of the loops
variable vtol       index 1.0e-3       # [m/s] "at rest": max speed below
                                       # (1 mm/s: 1/150 of the blade speed,
                                       # a displacement < 0.5 um per chunk)
variable thermo_every index 2000       # steps

# ------------------------------------------------------- derived quantities
# input checks, before LIGGGHTS' own commands meet the values (their
# errors name no parameter). "quit 1": LIGGGHTS 3.8's quit takes no
# argument, so this stops the run with "ERROR: Illegal quit command" and
# exit status 1, after the deck's own ERROR line.
# The powder: in.powder checks that the PSD gives particles.
# The contact parameters: the pour runs without model jkr, so its own
# check of gamma would come only after it.
if "${gamma} <= 0.0" then &
    "print 'ERROR: in.rake: gamma = ${gamma} J/m^2: the JKR surface energy must be > 0'" "quit 1"
if "${E} <= 0.0" then &
    "print 'ERROR: in.rake: E = ${E} Pa: the Young modulus must be > 0'" "quit 1"
if "${npart} < 1" then &
    "print 'ERROR: in.rake: npart = ${npart}: the number of particles to insert must be at least 1'" "quit 1"
include ${decks}/in.powder
# regions' default volume_limit is 1e-10 m^3
variable vlim_r equal 1.0e-22

# The periodic width: at least 15 median diameters, so that a particle's
# periodic image is not among its neighbours' neighbours and the bed across
# y holds enough particles for its coverage and packing (issue 14).
variable width     equal ${yhi}-${ylo}
variable widthmin  equal 15.0*${d50}
if "${width} < ${widthmin}" then &
    "print 'ERROR: in.rake: the periodic width yhi - ylo = ${width} m is less than 15 d50 = ${widthmin} m (d50 = ${d50} m): make yhi - ylo at least ${widthmin} m'" "quit 1"
if "${curvature} <= 0.0 || ${curvature} > 60.0" then &
    "print 'ERROR: in.rake: curvature = ${curvature} deg: the contact curvature of the platform floor must be in (0, 60] deg (fix mesh/surface)'" "quit 1"
if "${runin} <= 0.0" then &
    "print 'ERROR: in.rake: runin = ${runin} m: the blade travel over the run-in floor before the platform must be > 0'" "quit 1"
# Dosing: the particles that fill the run-in and the platform up to the
# blade at the packing fraction packing, (xplat_hi - xplat_lo + runin)
# (yhi - ylo) gap packing / (mean particle volume), the mean over the PSD's
# number distribution (in.powder). npart must be dosing times that,
# dosing >= 1.5: the surplus the blade pushes past the platform end.
variable nfill     equal ceil((${xplat_hi}-${xplat_lo}+${runin})*v_width*${gap}*${packing}/v_vmean)
variable nrequired equal ceil(${dosing}*v_nfill)
if "${dosing} < 1.5" then &
    "print 'ERROR: in.rake: dosing = ${dosing}: the supply must hold at least 1.5 times the powder the run-in and the platform take (dosing >= 1.5)'" "quit 1"
if "${npart} < ${nrequired}" then &
    "print 'ERROR: in.rake: npart = ${npart} particles are too few for the run-in and the platform: filling x ${xplat_lo}-${runin}..${xplat_hi} m, y ${ylo}..${yhi} m up to the blade gap ${gap} m at packing ${packing} takes ${nfill} particles (mean volume ${vmean} m^3); with dosing = ${dosing} the supply needs npart >= ${nrequired}'" "quit 1"

# sjkr's energy density (see "contact model" above)
variable Estar        equal ${E}/(2.0*(1.0-${nu}*${nu}))
variable sjkr_pulloff equal (9.0*${gamma}*v_Estar^2/(2.0*PI^2*0.25*${d50}))^(1.0/3.0)
variable sjkr_k       index ${sjkr_pulloff}

variable xsup_hi  equal ${xplat_lo}-${runin}           # supply end: gate, step
variable xsup_lo  equal v_xsup_hi-${xsup}
variable xblade0  equal v_xsup_lo-2.0e-6              # blade front, start
variable xstop    equal ${xplat_hi}-2.0e-6            # blade front, stop
variable xlo      equal v_xblade0-${tblade}-5.0e-6    # box start
# past the platform end: a strip of four largest diameters where the
# particles the blade pushes off are counted and deleted every rake chunk
# (half a largest diameter of blade travel, below), before they can leave
# the box: it holds particles up to 8 times the blade speed. Seen at E 1e7:
# pieces of the cohesive heap breaking off the platform edge at up to
# 0.55 m/s, which left a strip of two diameters within a chunk.
variable xhi      equal ${xplat_hi}+4.0*v_dmax
variable zblade   equal ${zplat}+${gap}
variable hblade   equal ${zhi}-5.0e-6-v_zblade
variable xraked   equal v_xstop-${tblade}             # blade back at stop
variable tmove    equal (v_xstop-v_xblade0)/${vblade}

variable nchunk equal ceil(${tchunk}/${dt})
variable npour  equal ceil(${tpour_min}/${dt})
variable nmove  equal ceil(v_tmove/${dt})

# ------------------------------------------------------------------- set-up
shell mkdir ${outdir}
log ${outdir}/log.liggghts
print "in.rake: gamma = ${gamma} J/m^2, E = ${E} Pa, dt = ${dt} s (${dtfrac} T_R, T_R = ${tR} s)"
print "in.rake: contact model ${normal}, cohesion ${cohesion} (sjkr_k = ${sjkr_k} J/m^3, used by sjkr only)"
print "in.rake: box x ${xlo} .. ${xhi}, blade front ${xblade0} -> ${xstop} m in ${tmove} s (${nmove} steps), blade bottom z = ${zblade} m"
print "in.rake: supply x ${xsup_lo}..${xsup_hi} m on its floor at the blade bottom z = ${zblade} m, run-in floor x ${xsup_hi}..${xplat_lo} m at z = ${zplat} m, platform x ${xplat_lo}..${xplat_hi} m"
print "in.rake: dosing: npart = ${npart}, the run-in and the platform take ${nfill} particles at packing ${packing}, dosing ${dosing} needs ${nrequired}"
# the window in which the bed is measured (surface-bridge bed-metrics):
# the raked region (below) over the full width, nominal floor, blade bottom
print "in.rake: bed window x ${xplat_lo} ${xraked} y ${ylo} ${yhi} floor ${zplat} blade ${zblade}"

# The supply block must hold the largest particles (insert/pack's all_in
# yes needs the largest class inside it, or it fails with "Unable to
# calculate region volume").
variable ysupply equal ${yhi}-${ylo}
variable zsupply equal ${zins_hi}-${zins_lo}
if "${xsup} <= ${dmax} || ${ysupply} <= ${dmax} || ${zsupply} <= ${dmax}" then &
    "print 'ERROR: in.rake: the PSD (d50 = ${d50} m, gsd = ${gsd}) has particles of diameter ${dmax} m, too large for the supply block they are inserted into: xsup = ${xsup} m, yhi - ylo = ${ysupply} m, zins_hi - zins_lo = ${zsupply} m; make d50 or gsd smaller or the block larger'" "quit 1"
if "${zins_lo} <= ${zblade}" then &
    "print 'ERROR: in.rake: zins_lo = ${zins_lo} m: the supply is poured from above its floor at the blade bottom zplat + gap = ${zblade} m; make zins_lo larger'" "quit 1"

# meshes: written for this box by the python3 script
# The supply floor is at the blade bottom (zblade), so the blade takes
# the whole supply with it; the step at its end goes down to the run-in
# floor at zplat; the gate closes the supply while it is poured.
shell python3 ${meshtool} floor ${outdir}/supply.stl ${xlo} ${xsup_hi} ${ylo} ${yhi} ${zblade}
shell python3 ${meshtool} wall ${outdir}/step.stl ${xsup_hi} ${ylo} ${yhi} ${zplat} ${zblade}
shell python3 ${meshtool} wall ${outdir}/gate.stl ${xplat_lo} ${ylo} ${yhi} ${zplat} $(v_zblade+v_hblade)
shell python3 ${meshtool} floor ${outdir}/runin.stl ${xsup_hi} ${xplat_lo} ${ylo} ${yhi} ${zplat}
shell python3 ${meshtool} blade ${outdir}/blade.stl ${xblade0} ${tblade} ${ylo} ${yhi} ${zblade} ${hblade}
shell python3 ${meshtool} floor ${outdir}/floor_flat.stl ${xplat_lo} ${xplat_hi} ${ylo} ${yhi} ${zplat}
print "in.rake: platform floor ${floor}"
# the platform floor must be a surface over the platform, between the box
# bottom and the blade (make_meshes.py check-floor writes the verdict as
# LIGGGHTS commands: a print, or an ERROR print and quit 1)
shell rm -f ${outdir}/floor_check.in
shell python3 ${meshtool} check-floor ${floor} ${outdir}/floor_check.in ${xplat_lo} ${xplat_hi} ${ylo} ${yhi} ${zlo} ${zblade}
include ${outdir}/floor_check.in

atom_style      granular
atom_modify     map array
boundary        f p f
newton          off
communicate     single vel yes
units           si
# MPI ranks split the periodic width y only: every slab across y holds an
# equal share of the heap wherever the blade has pushed it, while slabs
# along x (LIGGGHTS' choice for this long box) leave the supply's rank with
# all the work during the pour and most of it during the stroke
processors      1 * 1

region          domain block ${xlo} ${xhi} ${ylo} ${yhi} ${zlo} ${zhi} units box volume_limit ${vlim_r}
create_box      2 domain

neighbor        ${skin} bin
neigh_modify    delay 0

# type 1 particles, type 2 walls (floors, blade)
fix m1 all property/global youngsModulus peratomtype ${E} ${E}
fix m2 all property/global poissonsRatio peratomtype ${nu} ${nu}
fix m3 all property/global coefficientRestitution peratomtypepair 2 ${rest} ${rest} ${rest} ${rest}
fix m4 all property/global coefficientFriction peratomtypepair 2 ${fric} ${fric} ${fric} ${fric}
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 ${rfric} ${rfric} ${rfric} ${rfric}
fix m6 all property/global jkrSurfaceEnergy peratomtypepair 2 ${gamma} ${gamma} ${gamma} ${gamma}
fix m7 all property/global cohesionEnergyDensity peratomtypepair 2 ${sjkr_k} ${sjkr_k} ${sjkr_k} ${sjkr_k}

# the pour: Hertz-Mindlin without cohesion (see "1: pour the supply")
pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *

timestep ${dt}

fix supply all mesh/surface file ${outdir}/supply.stl type 2
fix step   all mesh/surface file ${outdir}/step.stl type 2
fix gate   all mesh/surface file ${outdir}/gate.stl type 2
fix runin  all mesh/surface file ${outdir}/runin.stl type 2
# curvature: see "contact curvature of the platform floor" above
fix floor  all mesh/surface file ${floor} type 2 curvature ${curvature}
fix blade  all mesh/surface file ${outdir}/blade.stl type 2
fix walls  all wall/gran model hertz tangential history rolling_friction cdt &
    mesh n_meshes 6 meshes supply step gate runin floor blade

fix gravi all gravity ${gravity} vector 0.0 0.0 -1.0

include ${decks}/in.powder_templates

region insreg block ${xsup_lo} ${xplat_lo} ${ylo} ${yhi} ${zins_lo} ${zins_hi} units box volume_limit ${vlim_r}

# general keywords first, then the pack keywords (design.md)
fix ins all insert/pack seed ${seed} distributiontemplate pdd verbose no &
    maxattempt 500 insert_every once overlapcheck yes all_in yes &
    vel constant 0.0 0.0 ${vz0} &
    region insreg particles_in_region ${npart} ntry_mc 10000

fix integr all nve/sphere

fix ts_check all check/timestep/gran 20000 0.21 0.1

# ---------------------------------------------------------------- diagnostics
compute rad    all property/atom radius
variable speed atom sqrt(vx*vx+vy*vy+vz*vz)
variable zbot  atom z-c_rad
variable ztop  atom z+c_rad
variable vol   atom 4.0/3.0*PI*c_rad^3
compute vmaxc  all reduce max v_speed
compute zbotc  all reduce min v_zbot
compute ztopc  all reduce max v_ztop
variable vmax  equal c_vmaxc
variable insup atom x<${xsup_hi}
variable vsup  atom v_insup*v_vol
compute vsupc  all reduce sum v_vsup
variable tsim  equal time

variable moving atom v_speed>${vtol}
compute movc    all reduce sum v_moving
thermo_style custom step v_tsim atoms ke c_vmaxc c_zbotc c_ztopc c_vsupc c_movc
thermo_modify lost ignore norm no
thermo ${thermo_every}

# ------------------------------------------------------- 1: pour the supply
# Without cohesion (Hertz-Mindlin, the pair style above) into the box of
# blade, supply floor, run-in floor and gate, so that the powder packs
# densely (a cohesive powder poured stays where it lands, a loose cake) and
# fills the run-in up to the supply floor (the header says why); once at
# rest the cohesion is switched on and the gate removed. Switching gives
# the heap no push (measured, quick study, layer 1: kinetic energy 6.3e-14
# J at the switch, 1.8e-14 J 0.5 ms after; faster than vtol 108, then 11
# of 1050 particles; 7 when the blade starts).
# insertion happens in the first step
run 1
variable natoms equal atoms
variable ninserted equal ${natoms}
print "in.rake: inserted ${ninserted} of npart = ${npart} particles"
if "${ninserted} < ${nrequired}" then &
    "print 'ERROR: in.rake: only ${ninserted} of npart = ${npart} particles fit the supply block (x ${xsup_lo}..${xplat_lo}, z ${zins_lo}..${zins_hi} m), fewer than the ${nrequired} the dosing needs: raise zins_hi or xsup'" &
    "quit 1"

# Twice: without cohesion until at rest (at least tpour_min, at most
# tpour_max), then with it, the gate removed, until at rest again (at most
# tsettle_max more: switched on, the cohesion pulls the contacts tighter;
# seen at E 1e7: at rest after the first chunk). At rest: 99 % of the
# particles slower than vtol; the last ones are a few on the top of the
# heap, rolling without cohesion (seen: 50 of 1050 at up to 14 mm/s after
# 10 ms at E 1e7), which the cohesion stops.
# Switching: pair_style again makes a new pair style with a new contact
# history (LIGGGHTS 3.8 builds the pair anew on every pair_style command;
# model jkr keeps a contact's a_c from its first touch, so the history of
# the Hertz contacts must not carry over); the walls likewise, without the
# gate.
run ${npour}
variable tpour_end equal ${tpour_max}
variable pour_phase loop 2
label pour
if "$(c_movc) <= $(0.01*atoms)" then "jump SELF poured"
if "${tsim} >= ${tpour_end}" then "print 'WARNING: in.rake: pour phase ${pour_phase} (1 without, 2 with cohesion): at its time limit before 99 % of the particles were slower than vtol'" "jump SELF poured"
run ${nchunk}
jump SELF pour
label poured
if "${pour_phase} == 1" then &
    "print 'POURED: without cohesion, t = $(time) s, $(c_movc) of $(atoms) particles faster than vtol, max speed $(c_vmaxc) m/s'" &
    "pair_style gran model ${normal} tangential history cohesion ${cohesion} rolling_friction cdt ${contact_setting} ${contact_value}" &
    "pair_coeff * *" &
    "unfix walls" &
    "unfix gate" &
    "fix walls all wall/gran model ${normal} tangential history cohesion ${cohesion} rolling_friction cdt mesh n_meshes 5 meshes supply step runin floor blade ${contact_setting} ${contact_value}" &
    "variable tpour_end equal $(time+v_tsettle_max)" &
    "run ${nchunk}"
next pour_phase
jump SELF pour
variable tpoured equal ${tsim}
variable npoured equal ${natoms}
variable solidsupply equal c_vsupc/(${xsup}*v_width)
print "POURED: t = ${tpoured} s, particles = ${npoured}, max speed = ${vmax} m/s, max(z+r) = $(c_ztopc) m, solid-equivalent height of the supply ${solidsupply} m above its floor ${zblade} m"
# the heap as raked, for its packing fraction (surface-bridge bed-metrics
# on a box inside it, README)
write_dump all custom ${outdir}/heap.dump id type x y z radius vx vy vz &
    modify sort id format "%d %d %.10g %.10g %.10g %.10g %.6g %.6g %.6g"

# ----------------------------------------------------- 2: rake, 3: settle
# In chunks of half a largest diameter of blade travel: after each the
# particles past the platform end (x > xplat_hi), which the blade pushed
# off, are counted and deleted, before they could leave the box (4 dmax
# further, see xhi); a particle that leaves the box otherwise is "lost".
# After the blade's stop the bed settles in the same chunks.
variable nrake_chunk equal ceil(0.5*v_dmax/${vblade}/${dt})
variable rake_end    equal $(step+v_nmove)
variable blade_moving equal 1
variable npast       equal 0
variable tsettle_end equal 1.0e30
variable ispast atom x>${xplat_hi}
fix moveblade all move/mesh mesh blade linear ${vblade} 0.0 0.0
label rake
variable nnext equal $(step+v_nrake_chunk)
if "${blade_moving} == 1 && ${nnext} > ${rake_end}" then "variable nnext equal ${rake_end}"
run ${nnext} upto
group past variable ispast
variable npast equal $(v_npast+count(past))
delete_atoms group past compress no
if "${blade_moving} == 1 && $(step) >= ${rake_end}" then &
    "unfix moveblade" "variable blade_moving equal 0" &
    "variable tsettle_end equal $(time+v_tsettle_max)" &
    "print 'RAKED: blade stopped at t = $(time) s, particles = $(atoms), pushed past the end so far ${npast}'"
if "${blade_moving} == 0 && ${vmax} < ${vtol}" then "jump SELF settled"
if "${blade_moving} == 0 && ${tsim} >= ${tsettle_end}" then "print 'WARNING: in.rake: tsettle_max reached before vmax < vtol'" "jump SELF settled"
jump SELF rake
label settled

# ------------------------------------------------------------------ output
# figures of the raked region xplat_lo .. xraked (the platform behind the
# blade at its stop), full y
variable inr    atom (x>=${xplat_lo})*(x<=${xraked})
variable vinr   atom v_inr*v_vol
variable tinr   atom v_inr*v_ztop
variable above  atom v_inr*(v_ztop>(${zblade}+${dmax}))
compute nrc     all reduce sum v_inr
compute vrc     all reduce sum v_vinr
compute trc     all reduce max v_tinr
compute tmc     all reduce sum v_tinr
compute abc     all reduce sum v_above
# the mass account: every inserted particle is on the platform (the
# window, x xplat_lo..xplat_hi), on the run-in, left on the supply (x <
# xsup_hi), pushed past the end (counted above) or lost
variable inwin  atom (x>=${xplat_lo})*(x<=${xplat_hi})
variable inrun  atom (x>=${xsup_hi})*(x<${xplat_lo})
compute winc    all reduce sum v_inwin
compute runc    all reduce sum v_inrun
compute supc    all reduce sum v_insup
thermo_style custom step v_tsim atoms c_vmaxc c_zbotc c_ztopc c_nrc c_vrc c_trc c_tmc c_abc c_movc c_winc c_runc c_supc
run 0
variable tend    equal ${tsim}
variable nfinal  equal ${natoms}
variable nlost   equal ${ninserted}-${nfinal}-${npast}
variable area    equal (${xraked}-${xplat_lo})*(${yhi}-${ylo})
variable nreg    equal c_nrc
variable hsolid  equal c_vrc/${area}
variable ztopmax equal c_trc
variable ztopmean equal c_tmc/(c_nrc+1.0e-300)
print "RAKED: t = ${tend} s, particles = ${nfinal} (inserted ${ninserted}, pushed past the platform end x = ${xplat_hi} ${npast}, lost otherwise ${nlost}), max speed = $(c_vmaxc) m/s, $(c_movc) particles faster than vtol = ${vtol} m/s"
print "RAKED: min(z-r) = $(c_zbotc) m (platform ${zplat}), blade bottom ${zblade} m"
print "RAKED: raked region x ${xplat_lo}..${xraked} m: ${nreg} particles, solid-equivalent thickness ${hsolid} m, max(z+r) ${ztopmax} m, mean(z+r) ${ztopmean} m, $(c_abc) particles with z+r > zblade + dmax (${dmax} m)"
print "MASS: inserted ${ninserted} platform $(c_winc) runin $(c_runc) supply $(c_supc) past ${npast} lost ${nlost}"

write_dump all custom ${outdir}/particles.dump id type x y z radius vx vy vz &
    modify sort id format "%d %d %.10g %.10g %.10g %.10g %.6g %.6g %.6g"
# all meshes at their final position (the step number replaces the *)
write_dump all mesh/stl ${outdir}/meshes_final_*.stl
