# The exact linear Rayleigh-Taylor growth rate of bench/rt_linear.py against closed forms and
# published relations (Python: numpy, scipy).
add_test(NAME verification.rt_linear COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rt_linear.py)
set_tests_properties(verification.rt_linear PROPERTIES LABELS "verification" TIMEOUT 120)

# The cheap half of the stability matrix (bench/stability.py --cheap, docs/stability.md): every run
# finishes within its bounds or stops with a named reason, never NaN output, never a hang.
add_test(NAME stability.cheap
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/stability.py --cheap
                 --disph-run $<TARGET_FILE:disph-run> --out ${CMAKE_BINARY_DIR}/stability)
set_tests_properties(stability.cheap PROPERTIES LABELS "stability" TIMEOUT 900)

# Viscous Rayleigh-Taylor growth rate against the exact linear rate (docs/numerics-notes.md §4.4.2–§4.4.3, tolerance 10 %,
# reasons in test_rt_growth.py). bench/rt-scenes/viscous-rt-tait-2d.json at its 32 particles per wavelength
# (coarser runs miss by more than the tolerance: 16 and 20 per wavelength give -14.5 % and -9.8 % with the
# correction), 1.5-2 min of one core each, hence `long`.
#  - with the kernel-gradient correction: measured -2 % (docs/rti.md);
#  - with the default numerics (the correction is on by default for disph-smoothed with fixed h, shifting on):
#    measured -6.7 %; before the defaults changed the lattice's shear stiffness stopped the growth (-86 %).
add_test(NAME verification.rt_growth
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rt_growth.py $<TARGET_FILE:disph-run>
                 ${CMAKE_BINARY_DIR}/rt-growth/corrected --set /numerics/gradient_correction=true --set /numerics/shifting=false)
set_tests_properties(verification.rt_growth PROPERTIES LABELS "verification;long" TIMEOUT 900)
add_test(NAME verification.rt_growth_default_numerics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rt_growth.py $<TARGET_FILE:disph-run>
                 ${CMAKE_BINARY_DIR}/rt-growth/default)
set_tests_properties(verification.rt_growth_default_numerics PROPERTIES LABELS "verification;long" TIMEOUT 900)

# The accuracy sweep harness (bench/accuracy/run.sh --quick): one tiny case over every series, CSV columns,
# measured costs, the page and its plot.
add_test(NAME bench.accuracy_quick
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_accuracy_quick.py ${CMAKE_BINARY_DIR})
set_tests_properties(bench.accuracy_quick PROPERTIES LABELS "bench" TIMEOUT 120)

# Cheap versions of the verification flows of docs/verification-flows.md (bench/flows/; test_flows.py runs one
# case at one resolution with the default numerics and checks measures against the published reference).
function(disph_flow_test name case n)
  add_test(NAME verification.flows_${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_flows.py $<TARGET_FILE:disph-run>
                   ${CMAKE_BINARY_DIR}/flows/${name} ${case} ${n} ${ARGN})
  set_tests_properties(verification.flows_${name} PROPERTIES LABELS "verification;flows" TIMEOUT 600)
endfunction()
# Taylor-Green vortex under background pressure p_b = rho c0^2 (Mach 0.1), 64^2:
#  - the kinetic energy must decay at the viscous rate 16 pi^2 nu/L^2 within 5 % (least-squares rate over the
#    run), the target for a liquid with default numerics at Re <= 100. 64^2 because the target is reachable
#    there: the kernel-gradient correction measures -4.0 % (Re 10) and +4.6 % (Re 100) at 64^2, -10 % and +13 %
#    at 32^2 (Re 10 at 128^2: +2.4 %);
#  - E_kin may not rise by more than 1 % of E_kin(0) above its running minimum: an unforced viscous flow only
#    loses kinetic energy, and what the weakly compressible liquid can hand back from compression is of order
#    Mach^2 = 1 % of it.
# Measured with the default numerics (triangular lattice, gradient correction, shifting, the relative pressure force
# of a closed container: docs/physics.md) at 64^2: rate -0.63 % / rebound 0 (Re 10), -0.43 % / 0 (Re 100). Before
# the relative pressure force: -1.2 % / 0 and +0.4 % / 0.039; before shifting and the correction: -62 % / 0.34 and
# +106 % / 0.31 (the lattice under pressure stored the vortex's energy elastically and returned it).
disph_flow_test(tgv_re10 tgv-re10 64 --check error -0.05 0.05 --check rebound 0 0.01)
disph_flow_test(tgv_re100 tgv-re100 64 --check error -0.05 0.05 --check rebound 0 0.01)
# Poiseuille flow under p_b = 1e3 rho v_max^2/2, 20 across: the exact flow does not depend on p_b, so the error
# must be that of the same operators at low pressure, 2.6e-3 at 20 (docs/verification-viscous.md); 1e-2 admits
# four times that. No particle may cross a wall. Measured with the default numerics: 1.07e-3 (with the absolute
# pressure in the force 0.041, and 0.0997 with the walls on the cubic lattice under the triangular fluid).
disph_flow_test(poiseuille_pb1e3 poiseuille-pb1e3 20 --check error 0 0.01 --check penetration_dx 0 0)
# Lid-driven cavity at Re 100, 20^2, to t = 15 s: the run must finish with no particle beyond a wall, and the
# centreline velocities must be within 0.05 U (RMS over the 30 interior points of Ghia et al. 1982) — a sixth
# of what a fluid at rest scores (0.308), i.e. the lid must drive the vortex. Measured with the default numerics:
# 0.029 (with the absolute pressure in the force 0.26: the lid dragged the fluid next to it at 3 % of its speed).
disph_flow_test(cavity_re100 cavity-re100 20 --check error 0 0.05 --check penetration_dx 0 0)
# Standing gravity wave, k d = pi/2, k A = 0.031, 20 particles over the depth: the frequency must be within 3 % of
# linear theory (omega^2 = g k tanh(k d)). The nonlinear correction is of order (k A)^2 = 0.1 %; two other
# discretisations of the same scene converge to linear theory: SSPH -4.7 % / -1.6 % (10 / 20 over the depth,
# order 1.6), the kernel-gradient correction -2.6 % / +0.8 %. Measured with the default numerics: -1.6 % / -0.96 %
# at 10 / 20 (the old defaults +6.8 % / +8.6 % / +5.9 % at 10 / 20 / 40, not converging to linear theory).
disph_flow_test(standing_wave standing-wave 20 --check error -0.03 0.03)
# 2-D dam break, 20 particles across the column: the surge front, averaged over the Martin & Moyce (1952) points
# (T <= 3.35), must lie between 0.1 a behind and 0.5 a ahead of them. Behind: the experiment's front is slowed by
# the removal of the gate, an inviscid model's cannot lag it by more than the figure-reading accuracy; ahead:
# computations run ahead of it (Koshizuka & Oka's own MPS front is about 0.35 a ahead at T = 2), 0.5 a admits
# that. Measured: SSPH +0.23 (20); the numerics before today's defaults -0.29 (20) and -0.32 (40).
# The continuity schemes used to let the liquid along the back wall stretch without limit (the release's
# rarefaction reflected there asks for tension, and the pressure floor refuses it): the default numerics stopped
# with a negative density before the surge crossed the tank. With the density held at the floor's (docs/physics.md,
# "Free surface and p <= 0") the default numerics measure +0.175 (20), +0.127 (40) and +0.096 (80) (+0.114 and
# +0.099 at 20 and 40 with the walls on the cubic lattice under the triangular fluid).
disph_flow_test(dam_break dam-break 20 --check error -0.1 0.5)
# The measuring parts of bench/flows on synthetic data with known answers (reference tables, series solution,
# surface mode, interpolation, fits, the results table's keys); no disph-run, about a second.
add_test(NAME bench.flows_analysis COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_flows_analysis.py)
set_tests_properties(bench.flows_analysis PROPERTIES LABELS "bench;flows" TIMEOUT 120)
