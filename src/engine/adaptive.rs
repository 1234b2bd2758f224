//! Error control of rapier's Gauss–Seidel sweeps: each step is solved with
//! as many sweeps per substep (`num_internal_pgs_iterations`) as the last
//! steps' residuals asked for, and why that, of everything tried, is what
//! the engine model does about its error off the smooth spiral.
//!
//! # Where the error comes from (measured, December 2026, rapier2d-f64 0.36.1)
//!
//! Off the spiral the engine's error is **along the path and grows link by
//! link towards the tail**: on question 4 at t = 13 s (120 Hz, 4 substeps,
//! 32 sweeps) handle 1 is 4.9e-5 m ahead of the analytic model, handle 20
//! 2.9e-4 m, handle 99 1.4e-3 m, handle 219 2.45e-3 m, while every handle is
//! within 2.2e-7 m of the path and the speeds behind the head are 1.3 % (handles
//! 2–6) to 13 % (the tail) high. The chain is *stretched*, about 1.1e-5 m per
//! hinge: the hinge rows are not converged. Each hinge carries the force that
//! the boards behind it need, and projected Gauss–Seidel carries a change of
//! that force about one link per sweep (rapier colours the joints, so one
//! sweep solves every other hinge, then the rest, then the path slots). The
//! unconverged rows act as springs, and the chain rings: on the serpentine's
//! lead-in the tail's error swings between 2e-3 and 1.4e-2 m every half
//! second, and on question 1 with 1 substep × 8 sweeps it swings ±1e-4 m with
//! a period of about 4 s from the first second on.
//!
//! Why the force is rebuilt from nothing at every substep: **rapier 0.36
//! applies each joint's warm-start impulse immediately before solving that
//! same joint** (`staged_island_solver/worker.rs`, "joint warm-starting is
//! fused into the first biased pass"). For an equality row that solve is an
//! exact projection along M⁻¹Jᵀ, the very direction in which the warm impulse
//! moved the velocities, so the row's own solve undoes its warm start.
//! Measured: `warmstart_joints` on or off, `warmstart_coefficient` 1, 0.5 or
//! 0, the stored impulses multiplied by 1000 before each step: the serpentine's
//! first 10 s give 5.458e-3 m in every case, to every printed digit; a chain of
//! 20 boxes hanging under gravity ends at the same point to 1e-14 m
//! (`tests/engine_probe.rs`). (Made to act, with rapier patched, it makes
//! the chain fly apart: see the leads measured below.)
//!
//! What else was measured (serpentine, first 10 or 30 s, 120 Hz, 4 substeps,
//! 1 sweep unless said; largest handle error against the analytic model):
//!
//! | change | error (m) |
//! |---|---|
//! | none (10 s / 30 s) | 5.46e-3 / 1.43e-2 |
//! | joint softness 1e4 Hz, ζ = 1 / 1e3 Hz, ζ = 1 / 1e6 Hz, ζ = 0.2 or 5 (10 s) | 5.56e-3 / 8.02e-3 / 5.46e-3 |
//! | stabilisation sweeps 0 / 2 (10 s) | 5.54e-3 / 5.37e-3 |
//! | boards 2 % / 5 % / 10 % lighter than the one ahead (30 s) | 3.7e-3 / 7.1e-3 / 6.7e-2 |
//! | the same with 8 sweeps (30 s; uniform boards: 6.8e-4) | 1.9e-4 / 1.3e-4 / 1.8e-4, speed errors 1.8e-3 / 7.2e-3 / 4.2e-2 m/s |
//! | boards 20 % lighter than the one ahead (30 s) | the chain flies apart (3.8 m) |
//! | each board pushed by the force that repeats its last acceleration | flies apart (any gain 0.02–1) |
//! | a spring (1–20 Hz) along each slot towards the predicted point | 0.26 m, or flies apart |
//! | the prediction's acceleration term seeded at the start (question 1) | identical to every digit |
//!
//! **Carrying the constraint forces across steps outside rapier** (a warm
//! start done by hand: the feed-forward of the table above, measured again
//! in more variants, December 2026): each
//! board given, as an external force for the next step, the total force its
//! velocity change over the last step showed, `m Δv / Δt` (and the torque
//! `I Δω / Δt`), so that rapier's rows would only have to add the change.
//! The chain flies apart in every variant (error after 10 s, or when it blew
//! up):
//!
//! | scene, span | sweeps | carried force | error (m) |
//! |---|---|---|---|
//! | serpentine, 10 s | 1 | none | 5.46e-3 |
//! | serpentine, 10 s | 1 | whole / half / a tenth / a hundredth of the change each step | 176 / 162 / 87 / 0.56 |
//! | serpentine, 10 s | 1 | a tenth or a fiftieth, plus 1 or 3 × the change of the change | flies apart / 0.23 |
//! | serpentine, 10 s | 1 | whole, joints softened to 100 Hz ζ 1, 30 Hz ζ 5, 100 Hz ζ 10 | 275 / 260 / 240 |
//! | serpentine, 10 s | 32 | whole / a tenth | 12 / 34 |
//! | question 1, 10 s | 1 | none / whole | 8.2e-7 / 27 |
//! | question 1, 10 s | 1 | whole, with 0 / 8 / 32 stabilisation sweeps | 23 / 30 / 32 |
//! | question 1, 2 s | 200 | none / whole | 2.8e-5 / 6.0 |
//!
//! Why: a carried force is a warm start only if the solver corrects what it
//! carries wrongly, and the chain's slowest mode (the tension along it) is
//! corrected by a factor of only about 1 − O(1/N²) per sweep at N = 223
//! links, so an error of the carried force in that mode passes through almost
//! whole, stretches the chain, and rapier's position correction hands it
//! back as a force of the other sign, which is carried in turn: an integral
//! loop around an undamped spring (x″ = (F − kx)/m, F′ = −gkx has the
//! characteristic s³ + (k/m)s + gk/m, with no s² term, unstable for every
//! gain g). The signal is also mostly noise: on question 1 with 200 sweeps
//! and nothing carried, board 100's total force swings by 0.5 N from step to
//! step around its 1.2 N centripetal force, the position corrections' share.
//!
//! **Graded board masses with the error control** (serpentine 0–30 s,
//! question 4 −3–16 s, defaults otherwise; position / speed error):
//!
//! | each board lighter than the one ahead by | serpentine (m, m/s) | question 4 (m, m/s) |
//! |---|---|---|
//! | 0 (uniform, the default) | 2.51e-4 / 4.4e-3 | 2.71e-3 / 0.137 |
//! | 1 % | 1.02e-4 / 6.2e-4 | 5.07e-3 / 0.042 |
//! | 2 % | 7.4e-5 / 1.13e-3 | 1.10e-3 / 0.187 |
//!
//! It helps the serpentine and moves question 4 either way, so it is not a
//! preset for every scene, and the tail boards at 2 % weigh 1 % of the head's.
//! Grading the other way round and far more strongly (each board 5–100 %
//! heavier than the one behind) is measured in its own section below.
//!
//! The forces fed forward from the chain's own motion close a loop through
//! rapier's position correction (a closed gap shows as a velocity jump, i.e. as
//! a large acceleration) and it is unstable; the prediction only places each
//! slot along the path, where a slot is free anyway. Board masses only change
//! the solver's conditioning (the chain is fully constrained), but grading them
//! enough to help makes the light tail boards' speeds noisy. So the one
//! remedy that works is more sweeps, and sweeps are cheaper than substeps or a
//! higher step rate (question 4, −5 to 20 s, 120 Hz × 4 substeps, wall time on
//! the loaded 2-core machine):
//!
//! | sweeps per substep | error (m) | wall (s) |
//! |---|---|---|
//! | 1 | 1.44e-1 | 0.57 |
//! | 8 | 3.64e-2 | 1.08 |
//! | 32 | 2.71e-3 | 1.82 |
//! | 128 | 7.05e-4 | 6.13 |
//! | 16, at 240 Hz | 4.61e-3 | 3.21 |
//!
//! The error falls only about as 1/sweeps, so 1e-4 m on question 4 would take
//! some thousand sweeps per substep, far outside the speed budget; where the
//! motion is smooth more sweeps do not help at all (question 1, 30 s: 8.2e-7 m
//! with 4 substeps × 1 sweep, 3.6e-5 m with 2 × 4, 1.25e-4 m with 1 × 8).
//!
//! # The leads of issue 11, measured again (15 December 2026)
//!
//! Four remedies were proposed after the measurements above, and a fifth
//! was tried; each was built and measured on the dragon (120 Hz, 4
//! substeps, the error control on unless "1 sweep" is said; CPU time while
//! 2–6 other builds shared the two cores, load average 2–3). None of them is kept: the default is unchanged.
//!
//! | lead | scene, span | error before → after (m) | CPU |
//! |---|---|---|---|
//! | slot on its own kinematic body, moved by `set_next_kinematic_position` instead of re-anchoring the joint | question 1, 0–30 s | 8.2e-7 → 1.5e-5 (at t = 1 s, handle 222) | 0.52 → 0.62 s |
//! | the same | serpentine 0–10 s / question 4 −3–16 s | 2.07e-4 → 2.04e-4 / 2.71e-3 → 3.26e-3 | about the same |
//! | rapier patched to warm-start every joint before solving any, coefficient 1 / 0.8 | serpentine 0–10 s, 1 sweep | 5.46e-3 → flies apart (144 m / 61 m) | |
//! | the same, coefficient 0.7 / 0.5 / 0.3 | serpentine 0–10 s, 1 sweep | 5.46e-3 → 8.1e-2 / 4.3e-3 / 1.9e-2 | |
//! | the same, coefficient 0.5 | serpentine 0–10 s / question 4 −3–16 s | 2.07e-4 → 1.06e-4 / 2.71e-3 → 5.08e-3 | |
//! | the same, coefficient 1, 4 or 16 stabilisation sweeps | serpentine 0–10 s, 1 sweep | flies apart (54 m, 7.7 m) | |
//! | rapier patched to solve every joint serially in insertion order (hinges head to tail, then the slots) | serpentine 0–10 s, 1 sweep / with the control | 5.46e-3 → 5.43e-3 / 2.07e-4 → 2.05e-4 | |
//! | the same | question 4 −3–16 s / question 1 0–30 s | 2.71e-3 → 2.70e-3 / 8.2e-7 → 2.1e-6 | q1 0.52 → 0.79 s |
//! | a motor on each slot's free axis, damping the handle's speed towards its own extrapolated speed v + aΔt, rate 1 / 10 / 100 s⁻¹ | serpentine 0–10 s, 1 sweep | 5.46e-3 → 5.43e-3 / 5.21e-3 / flies apart (39 m) | |
//! | the same, rate 10 / 30 s⁻¹ | question 4 −3–16 s | 2.71e-3 → 2.16e-3 / 3.08e-3 | |
//!
//! **Kinematic slot bodies** do not stop rapier rebuilding its joint layout:
//! `JointConstraintBuilderSimd::generate` (3.9 %) and the re-colouring in
//! `group_interactions` (2.6 %) stay in the profile (perf, question 1), so a
//! moved kinematic body invalidates the layout as a modified joint does,
//! while the 223 extra solver bodies and an `atan2` per slot cost 17 %. The
//! moving slot line (interpolated over the substeps from the last anchor
//! pose) is also less accurate than a fixed one at the step's end.
//!
//! **Where rapier loses the warm start** (rapier2d-f64 0.36.1, read and
//! measured): the warm impulse is applied right before the row's own solve
//! (`staged_island_solver/solve.rs`), and that solve, an exact projection
//! along the direction the warm impulse moved the velocities, undoes it. A
//! chain of boxes hanging at rest under gravity (120 Hz, 4 substeps, 1
//! sweep, 2 s) sags the same with the warm start off and on, to every
//! printed digit, for 10, 20, 100 and 300 boxes (2.1e-3, 8.5e-3, 0.35 and
//! 1.27 m), as the dragon does (`tests/engine_warm_start.rs`). A patched
//! rapier that applies every joint's warm impulse in a stage of its own
//! before the first sweep (a 30-line change to that file) makes it act:
//! at coefficient 0.5 the sag halves for every length (1.1e-3, 4.2e-3,
//! 0.17, 0.28 m), at 0.9 and 1 every one of the chains flies apart, and on
//! the dragon it gave the results in the table. The cause is what rapier
//! stores: two 1 kg boxes hanging one under the other from a fixed body
//! (Δt = 0.01 s, g = 10 m/s², 1 substep, patched, warm start on) store joint
//! impulses of 0.25 and 0.15 N·s in the step after their first, at rest,
//! where holding them needs 0.2 and 0.1: the stored impulse carries the
//! position correction of the step before (rapier's joints close a gap in
//! one substep, 1e6 Hz), and warm-starting it applies that correction
//! again, the integral loop described above for the warm start done by hand
//! (`tests/engine_probe.rs`: `rapier_hanging_chain_settles`,
//! `rapier_stored_joint_impulse_of_a_hanging_box`, the latter two run
//! against the patched copy, unpatched they show no effect).
//! So the patch was not kept: fixing the lost warm start does not fix the error.
//!
//! **Solve order** cannot help the slow mode either: for a chain's
//! (consistently ordered, tridiagonal) system, Gauss–Seidel in the natural
//! order and in red–black colours have the same spectral radius (Young's
//! theorem, Young 1971, *Iterative Solution of Large Linear Systems*, ch. 5),
//! and the serial head-to-tail solve measured the same to 1 %, for 50 % more
//! CPU (no SIMD).
//!
//! **Re-tuning the error control** (largest sweep count; the residual target
//! 1e-6 m, or 1e-7 m): it saturates off the spiral, so the target changes
//! nothing and only the ceiling matters. Question 4 −3–16 s raised 2,230 of
//! 2,280 steps (the control never retakes a step; see below), the
//! serpentine's first 30 s 3,597 of 3,600:
//!
//! | most sweeps | question 4 −3–16 s: position (m) / speed (m/s) / engine wall (s) | serpentine 0–30 s: position / speed / wall |
//! |---|---|---|
//! | 32 (the default) | 2.71e-3 / 0.137 / 1.2 | 2.51e-4 / 4.4e-3 / 3.9 |
//! | 32, target 1e-7 m | 2.71e-3 / 0.137 / 1.4 | 2.51e-4 / 4.4e-3 / 3.8 |
//! | 64 | 4.22e-3 / 0.030 / 2.1 | 9.6e-5 / 9.6e-4 / 7.5 |
//! | 128 | 7.05e-4 / 0.075 / 4.0 | 5.7e-5 / 9.6e-4 / 14.0 |
//!
//! Question 4's error does not even fall steadily with the sweeps. Sampled
//! every 0.25 s (the tables above sample whole seconds) it stays below
//! 2.4e-4 m until t = 9.5 s, then jumps to 2.4e-3 m at 9.75 s and swings
//! between 5e-4 and 4.9e-3 m (at 12.75 s) to the end of the turnaround, at
//! the tail, with every handle within 2.2e-7 m of the path and the tail's
//! speed 13 % high at t = 13 s: a longitudinal ringing of the chain set off
//! just after the head passes from the S-curve's first arc into the second
//! (t = 9.08 s, two thirds of its 13.62 m, where the curvature reverses and
//! doubles), which the unconverged rows (springs without
//! damping) do not let die out.
//!
//! # Multibody chunks: the last lead of issue 11, measured and not made the default (15 December 2026)
//!
//! The chain cut into runs of k boards, each run one rapier multibody
//! (internal hinges multibody revolute joints, reduced coordinates, exact by
//! construction), the runs joined to each other and to the head by impulse
//! revolute joints, every slot still an impulse pin-slot joint
//! (`chunks.rs`, the setting `chunk_boards`). The hope: Gauss–Seidel then
//! crosses N/k impulse hinges instead of N, so the lengthwise mode would
//! converge about (N/k)² times faster, while each multibody's dense mass
//! matrix stays (k + 2)² small. Measured with `tests/engine_probe.rs`
//! (`PROBE_CHUNK`) at 120 Hz × 4 substeps; "control" is the default error
//! control (1–32 sweeps), "fixed n" n sweeps per substep; CPU is the engine
//! run's alone (from `/proc/self/stat`), measured with two to four other
//! builds on the two cores (load average 3–8):
//!
//! | scene, span | sweeps | k = 1 (today) | k = 2 | k = 4 | k = 8 | k = 16 |
//! |---|---|---|---|---|---|---|
//! | question 4, −3–16 s: position (m) / speed (m/s) / CPU (s) | control | 2.71e-3 / 0.137 / 1.22 | 3.16e-3 / 0.039 / 2.98 | 1.11e-3 / 0.058 / 3.09 | 1.03e-3 / 0.013 / 3.54 | 8.25e-4 / 0.011 / 5.19 |
//! | the same | fixed 1 | 8.61e-2 / 0.51 / 0.36 | 1.92e-1 / 0.93 / 1.75 | 6.91e-2 / 0.27 / 1.87 | 4.02e-2 / 0.35 / 2.44 | 2.51e-2 / 0.088 / 3.85 |
//! | the same | fixed 8 | 3.64e-2 / 0.40 / 0.65 | 1.20e-2 / 0.18 / 2.05 | 4.27e-3 / 0.11 / 2.19 | 3.55e-3 / 0.073 / 2.71 | 3.23e-3 / 0.020 / 4.10 |
//! | serpentine, 0–30 s | control | 2.51e-4 / 4.4e-3 / 3.71 | 7.66e-5 / 1.5e-3 / 4.56 | 3.38e-5 / 7.0e-4 / 5.25 | 2.66e-5 / 8.6e-4 / 5.70 | 2.45e-5 / 9.7e-4 / 8.52 |
//! | the same | fixed 1 | 1.43e-2 / 4.3e-2 / 0.72 | 1.84e-3 / 6.7e-3 / 2.52 | 4.86e-4 / 3.4e-3 / 2.90 | 2.67e-4 / 3.0e-3 / 4.13 | 1.34e-4 / 2.5e-3 / 6.36 |
//! | the same | fixed 8 | 6.84e-4 / 7.4e-3 / 1.57 | 2.60e-4 / 2.8e-3 / 3.02 | 8.27e-5 / 8.4e-4 / 3.46 | 4.71e-5 / 8.4e-4 / 4.36 | 3.62e-5 / 9.3e-4 / 6.51 |
//! | question 1, 0–30 s | control | 8.23e-7 / 1.0e-4 / 0.51 | 4.06e-6 / 1.8e-4 / 2.58 | 1.24e-5 / 2.8e-4 / 2.82 | 2.61e-5 / 1.1e-3 / 5.90 | 2.59e-5 / 1.3e-3 / 8.11 |
//!
//! Question 5 from the engine (`scenes/q5_speed_limit.ron`, the whole
//! passage, control on; analytic 1.2462664 m/s; CPU of the whole run):
//! 1.19622 m/s at k = 1 (0.050 off, the peak ratio 1.672 at the tail,
//! 27.8 s), 1.23848 m/s at k = 4 (7.8e-3 off, peak at handle 4, 74.2 s) and
//! 1.24084 m/s at k = 16 (5.4e-3 off, peak at handle 6, 119.5 s): chunks
//! take the tail's ringing out of the peak, but not to the 1e-3 m/s goal.
//!
//! With the whole chain one multibody (k = 223) one step took 280 ms (33.6 s
//! wall for question 1's first second, as `ENGINE.md` found) and even there
//! the error was 2.4e-5 m after 1 s (k = 56: 2.4e-5 m, 2.7 s wall).
//!
//! What the table shows:
//! - **Chunks do shorten the slow mode.** At a fixed sweep count the
//!   serpentine's error falls steadily with k (one sweep: 1.43e-2 m at k = 1
//!   to 1.34e-4 m at k = 16, a hundredfold), and question 4's speed error
//!   falls twelvefold under the control (0.137 → 0.011 m/s at k = 16).
//! - **But the rows that are left end each step further from closed.**
//!   The joint gaps and path distances after a step (the control's
//!   residual) are *larger* with chunks (question 1 at one sweep: 5.0e-7 /
//!   2.2e-7 m at k = 4 against 4.8e-7 / 3.1e-8 m; question 4 under the
//!   control 2.35e-4 / 2.35e-4 m at k = 16 against 1.9e-4 / 1.4e-4 m). A
//!   slot row on a multibody link acts on the whole chunk through its dense
//!   inverse mass, so a chunk's slot rows and end hinges form one strongly
//!   coupled block; that this is why is our reading, not a measurement.
//! - **And the chunks carry an error of their own that sweeps do not
//!   touch.** On question 1 each chunk's end-of-step handle speeds rise
//!   along the chunk, by about 7.5e-5 m/s per board at 120 Hz (k = 4,
//!   t = 1 s: 0.99999, 1.00007, 1.00015, 1.00022 m/s on handles 1–4, the
//!   analytic speed 0.99997 on all four), while the speeds from the
//!   positions' change over a step do not rise; each chunk boundary's
//!   impulse hinge then stretches a little every step and the tail drifts
//!   (1.2e-5 m after 1 s, where the impulse chain stays at 8.2e-7 m). The
//!   rise is the same with 1, 8 or 64 sweeps per substep (the tail error
//!   1.2e-5 / 3.2e-5 / 2.5e-5 m) and with 4 or 16 substeps, and it falls
//!   with the step: 3.4e-5 and 1.4e-5 m/s per board at 240 and 480 Hz (tail
//!   error 2.1e-6 and 7.1e-7 m after 1 s). So it is a per-step effect of the
//!   chunked layout, not the solver's convergence. What scales the same
//!   way is rapier's integration of a free multibody: four of the dragon's
//!   boards spinning at 0.11 rad/s about their centre of mass with no other
//!   force (`tests/engine_probe.rs`, `rapier_free_multibody_spin_drifts_with_the_step`)
//!   keep their shape as a multibody to 1e-15 rad, but the chain drifts
//!   3.1e-5 / 1.6e-5 / 7.8e-6 m in 1 s at 120 / 240 / 480 Hz × 4 substeps,
//!   where the same boards joined by impulse joints drift 7.1e-7 / 3.2e-7 /
//!   1.6e-7 m: the multibody's free motion (its Coriolis and centripetal
//!   terms, which rapier takes semi-implicitly; the rigid bodies have none
//!   in 2D) is first order in the step and about 45 times less accurate.
//!   We take that to be the cause of the speed rise (not proven: the
//!   dragon's slots change the motion the chunks would drift in). At k ≥ 8 question 1's residual passes the
//!   control's 1e-6 m target, so the control raises the sweeps on every
//!   step (3,599 of 3,600), which does not help (2.6e-5 m after 30 s).
//! - **And each step costs more.** A multibody link's rows are rapier's
//!   generic joint constraints, solved serially without SIMD over the chunk's
//!   (k + 2)-long Jacobians, and each multibody rebuilds and factorises its
//!   mass matrix (with its Coriolis terms) every substep: at one sweep the
//!   chunked chain costs 5–11× the impulse chain (question 4: 0.36 s at
//!   k = 1, 1.75–3.85 s at k = 2–16).
//!
//! So no k reaches question 4's goal (best 8.3e-4 m at k = 16, for 4.3× the
//! CPU; the goal is 1e-4 m within 1.5×), and every k makes question 1 worse
//! than its 1e-6 m bound: the default stays `chunk_boards` = 1. The setting
//! is kept, off by default, for what it does buy: on a formation such as
//! the serpentine it cuts the error sevenfold (k = 4: 2.5e-4 → 3.4e-5 m
//! over 30 s) for 1.4× the CPU, question 4's speed error twelvefold and
//! question 5's ninefold (k = 16, for 4.3× the CPU). Loads studies refuse
//! it (`loads.rs`): the force reading and its ringing window were measured
//! on the all-impulse chain.
//!
//! Two rapier 0.36.1 defects had to be worked around before the layout ran
//! at all (`chunks.rs`): a dynamic multibody root in 2D loses its angle in
//! the first step (its free joint's angle coordinate is never set from the
//! body), and the link bodies' velocities are left one substep old after a
//! step (the staged solver writes multibody velocities into the multibody
//! only).
//!
//! # Strongly graded solver masses: a one-way (shock-propagation) chain, measured and not made the default (15 December 2026)
//!
//! The chain has no degree of freedom left, so the board masses change only
//! the solver's conditioning. With each board r times heavier than the one
//! behind it (`mass_grading` = r: board k gets r^(−k) of its real mass and
//! inertia, board 0 its real ones), a hinge's impulse moves mostly the
//! lighter board behind it, the rows become nearly lower-triangular from the
//! kinematic head and Gauss–Seidel nearly a forward substitution: in a
//! scalar model of the hinge rows the Jacobi iteration's spectral radius
//! falls from about 1 − O(1/N²) to 2√r / (1 + r) (0.9989 at r = 1.1, 0.980
//! at 1.5, 0.943 at 2), the residual carried out through the tail instead of
//! ringing (a reading of a scalar model, one row per hinge, not a
//! measurement). The 1–2 % grading of the table above was far from that regime.
//! Measured with `tests/engine_probe.rs` (`PROBE_GRADE`) at 120 Hz × 4
//! substeps; "control" is the default error control (1–32 sweeps), "fixed
//! n" n sweeps per substep; position / speed error against the analytic
//! model (whole seconds), then the largest joint gap, and the engine's CPU
//! (s, from `/proc/self/stat`) with three other helpers' builds on the two
//! cores (load average 4–6):
//!
//! | scene, span | sweeps | r = 1 (today) | 1.05 | 1.1 | 1.2 | 1.5 | 2 |
//! |---|---|---|---|---|---|---|---|
//! | question 4, −3–16 s (m / m/s / gap m / CPU s) | control | 2.71e-3 / 0.137 / 1.9e-4 / 1.17 | 6.72e-3 / 0.223 / 2.0e-4 / 1.32 | 1.80e-2 / 0.200 / 8.4e-4 / 1.46 | 1.11e-2 / 0.627 / 2.6e-3 / 1.40 | 6.13e-2 / 20.8 / 1.6e-2 / 1.38 | 4.45e-2 / 30.4 / 4.3e-3 / 1.42 |
//! | the same | fixed 1 | 8.61e-2 / 0.51 / 4.0e-3 / 0.36 | 0.222 / 4.1 / 1.6e-2 / 0.39 | 3.52 / 70 / 0.37 / 0.43 | 12.2 / 425 / 1.9 / 0.42 | 8.3 / 433 / 1.6 / 0.45 | 4.6 / 460 / 1.4 / 0.43 |
//! | the same | fixed 4 | 9.34e-2 / 0.166 / 1.6e-3 / 0.46 | 5.20e-2 / 0.437 / 3.8e-3 / 0.47 | 0.589 / 11.5 / 6.7e-2 / 0.51 | 4.86 / 402 / 0.88 / 0.49 | 4.3 / 443 / 0.86 / 0.48 | 3.2 / 440 / 0.83 / 0.52 |
//! | the same | fixed 8 | 3.64e-2 / 0.400 / 1.2e-3 / 0.59 | 1.81e-2 / 0.485 / 1.6e-3 / 0.59 | 3.33e-2 / 8.2 / 2.1e-2 / 0.61 | 0.454 / 149 / 0.59 / 0.59 | 3.1 / 438 / 0.63 / 0.59 | 1.75 / 410 / 0.61 / 0.71 |
//! | serpentine, 0–30 s | control | 2.51e-4 / 4.4e-3 / 4.8e-6 / 3.73 | 4.00e-5 / 6.3e-4 / 5.8e-6 / 3.56 | **3.14e-5** / 8.3e-4 / 5.4e-5 / 3.91 | 2.97e-5 / 1.7e-3 / 6.0e-4 / 5.11 | 3.18e-3 / 1.0 / 9.7e-4 / 4.08 | 1.71e-3 / 0.89 / 6.9e-4 / 3.79 |
//! | the same | fixed 1 | 1.43e-2 / 4.3e-2 / 2.1e-4 / 0.72 | 7.06e-3 / 6.3e-2 / 2.8e-4 / 0.86 | 6.69e-2 / 0.77 / 5.4e-3 / 0.76 | 3.75 / 250 / 0.96 / 0.59 | 5.3 / 399 / 1.4 / 0.58 | 3.3 / 399 / 1.2 / 0.56 |
//! | the same | fixed 4 | 2.10e-3 / 9.4e-3 / 3.5e-5 / 1.12 | 4.47e-4 / 2.1e-2 / 5.9e-5 / 1.18 | 7.25e-3 / 6.0e-2 / 9.4e-4 / 1.58 | 7.92e-2 / 15.8 / 8.2e-2 / 1.51 | 1.95 / 343 / 0.71 / 0.99 | 1.06 / 399 / 0.67 / 1.04 |
//! | the same | fixed 8 | 6.84e-4 / 7.4e-3 / 1.9e-5 / 1.50 | 1.28e-4 / 7.2e-3 / 2.5e-5 / 1.45 | 1.76e-4 / 4.2e-2 / 2.8e-4 / 2.02 | 2.32e-3 / 0.155 / 1.3e-2 / 2.82 | 1.29e-2 / 2.0 / 0.45 / 1.63 | 0.428 / 211 / 0.46 / 1.13 |
//! | question 1, 0–30 s | control | **8.23e-7** / 1.0e-4 / 4.8e-7 / 0.54 | 9.62e-6 / 1.0e-4 / 7.1e-7 / 0.51 | 2.67e-5 / 2.3e-4 / 2.5e-5 / 2.06 | 2.68e-5 / 3.9e-4 / 1.1e-4 / 2.07 | 2.34e-3 / 0.93 / 1.3e-3 / 2.19 | |
//! | the same | fixed 1 | 8.23e-7 / 1.0e-4 / 4.8e-7 / 0.53 | 9.62e-6 / 1.0e-4 / 7.1e-7 / 0.51 | 2.53e-4 / 5.9e-3 / 4.2e-5 / 0.54 | 7.85e-2 / 4.3 / 2.9e-2 / 0.52 | 4.17 / 422 / 1.5 / 0.55 | |
//! | the same | fixed 4 | 2.96e-5 / 1.2e-4 / 5.0e-7 / 0.66 | 2.04e-5 / 1.0e-3 / 6.9e-6 / 0.67 | 1.99e-4 / 6.0e-3 / 2.3e-4 / 0.70 | 3.25e-4 / 5.9e-2 / 4.4e-2 / 0.67 | 8.03e-5 / 2.1e-2 / 0.92 / 0.69 | |
//! | the same | fixed 8 | 4.18e-5 / 1.6e-4 / 5.5e-7 / 0.85 | 2.66e-5 / 1.4e-3 / 6.5e-6 / 0.86 | 2.41e-5 / 1.4e-4 / 1.6e-4 / 0.88 | 2.43e-5 / 1.6e-4 / 1.4e-2 / 0.89 | 2.58e-5 / 5.1e-4 / 0.58 / 0.86 | |
//!
//! (Speeds of 400–460 m/s are the light tail boards thrown about; at r ≥ 1.2
//! with few sweeps the joint gaps reach 0.5–1.9 m, i.e. the tail comes
//! apart, while the handle positions, read from the rear holes, can still
//! look close. Question 1 at r = 2 was not run: r = 1.5 already fails.)
//!
//! More measurements (error control unless said):
//! - **Given enough sweeps, grading does help question 4**: with the sweep
//!   ceiling raised to 64 / 128 / 256, r = 1.1 gives 1.86e-4 / 1.38e-4 /
//!   1.49e-4 m (CPU 2.3 / 4.3 / 8.4 s), r = 1.05 at 128 gives 1.85e-4 m,
//!   r = 1.2 and 1.5 at 128 give 5.1e-4 and 3.8e-4 m, against 7.05e-4 m for
//!   the real masses at 128 (above). So a forward substitution does appear,
//!   but it needs some hundred sweeps per step to reach the tail (rapier's
//!   red–black colouring crosses one or two hinges per sweep, and N = 222),
//!   and it levels off at about 1.4e-4 m, above the 1e-4 m goal, at 3.5–7×
//!   today's CPU. At 32 sweeps the tail is solved from a head whose impulses
//!   have not reached it, and being light it takes the whole misfit as speed.
//! - **Where question 4's error sits at r = 1.05** (sampled every 0.25 s):
//!   below 1.5e-4 m (mostly 3–6e-5 m) until t = 9 s (the real masses: below
//!   2.4e-4 m until 9.5 s),
//!   then bursts at the tail: 5.9e-4 m at 9.25 s, 6.7e-3 m at 13.0 s but
//!   9.6e-5 m at 13.25 s, 3.0e-3 m at 13.75 s. At t = 13 s the error is along
//!   the path and rises from 1e-5 m at handle 60 to 6.7e-3 m at the tail,
//!   where the tail speeds are 22 % high (1.234 m/s against 1.011): the light
//!   rear third whips, and the bursts come and go within a quarter second.
//!   At 240 Hz it gives 4.0e-4 m (the real masses 6.3e-4 m), CPU 2.3 s.
//! - **Question 1 gets a noise floor at the tail** that sweeps do not remove:
//!   r = 1.05 swings between 6e-7 and 1.2e-5 m at handles 222–223 from the
//!   first second on; r = 1.1 ends at 2.67e-5 / 2.72e-5 / 2.41e-5 m with the
//!   control at 32, 128 and fixed 8 sweeps, 2.97e-5 m at 240 Hz and 1.4e-3 m
//!   with 16 substeps. Only r = 1.05 at 240 Hz is back to 7.9e-7 m (1.05 s
//!   CPU, twice today's).
//! - **The serpentine is the one scene it helps**: r = 1.1 with the control
//!   gives 3.1e-5 m over 30 s (the real masses 2.5e-4), spread between mid
//!   chain (handles 109–127) and the tail at 1.4–3.1e-5 m every second; its
//!   cheaper forms keep some of that: 1.19e-4 m at 60 Hz (2.1 s CPU) and
//!   7.4e-5 m with 2 substeps (2.3 s CPU), and the joint gap at r = 1.2 is
//!   already 6e-4 m, close to the 1e-3 m tolerance.
//!
//! So no r meets the bar for a default (question 4 ≤ 1e-4 m over −3–16 s
//! with question 1 ≤ 1e-6 m over 30 s, at today's CPU): at the default
//! sweeps every r > 1 makes question 4 worse (2.5–23×) and question 1
//! worse (12–2,800×); with 3.5–7× the CPU question 4 levels off at 1.4e-4 m
//! while question 1 stays 30× over. The default stays `mass_grading` = 1;
//! the setting is kept for formations like the serpentine (r = 1.1: eight
//! times smaller error, same CPU). The loads studies refuse r ≠ 1
//! (`loads.rs`): their forces are read from joint impulses, which scale
//! with the masses.
//!
//! # The control
//!
//! Hence sweeps on demand. The residuals that show the unconverged rows are
//! the joint gaps and the handles' distances from the path: after every step,
//! the largest of them above `residual_target` doubles the sweeps of the next
//! step (up to `max_pgs_iterations`), one below an eighth of it halves them
//! (down to `pgs_iterations`). The control is feedback, not a retake: a step
//! that missed the target is kept, and rapier's position correction closes its
//! gaps in the next step, which is then solved with more sweeps. On question 1
//! the residual stays below 5e-7 m and every step keeps one sweep; on question
//! 4 and the formations it holds every run well inside the joint and path
//! tolerances, so each runs to its end (at one sweep question 4 stopped at
//! t = 10.26 s with a 1.008e-3 m gap at handle 2).

use super::EngineSettings;
use crate::units::Meter;

/// How the sweep count was used over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SweepStats {
    /// Steps solved with more than the fewest sweeps.
    pub raised_steps: u64,
    /// Times the count was doubled.
    pub raises: u64,
    /// Largest sweep count used.
    pub max_used: usize,
    /// Sum over steps of the sweeps per substep (for the mean).
    pub total_sweeps: u64,
}

/// The sweep count of the next step and its history.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SweepControl {
    level: usize,
    min: usize,
    max: usize,
    target: Meter,
    pub stats: SweepStats,
}

impl SweepControl {
    /// Starts at the fewest sweeps of `settings`.
    pub fn new(settings: &EngineSettings) -> Self {
        Self {
            level: settings.pgs_iterations,
            min: settings.pgs_iterations,
            max: settings.max_pgs_iterations,
            target: settings.residual_target,
            stats: SweepStats::default(),
        }
    }

    /// Sweeps per substep for the next step.
    pub fn level(&self) -> usize {
        self.level
    }

    /// Records a step solved at the current level whose largest residual
    /// (joint gap or path distance) was `residual` (m), and sets the level
    /// of the next step.
    pub fn after_step(&mut self, residual: Meter) {
        self.stats.total_sweeps += self.level as u64;
        self.stats.max_used = self.stats.max_used.max(self.level);
        if self.level > self.min {
            self.stats.raised_steps += 1;
        }
        if (residual.is_nan() || residual > self.target) && self.level < self.max {
            self.level = (2 * self.level).min(self.max);
            self.stats.raises += 1;
        } else if residual < self.target / 8.0 && self.level > self.min {
            self.level = (self.level / 2).max(self.min);
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn sweeps_double_above_the_target_and_halve_well_below_it() {
        let settings = EngineSettings {
            pgs_iterations: 1,
            max_pgs_iterations: 8,
            residual_target: 1e-6,
            ..EngineSettings::default()
        };
        let mut c = SweepControl::new(&settings);
        for expected in [2, 4, 8, 8] {
            c.after_step(1e-5);
            assert_eq!(c.level(), expected);
        }
        c.after_step(5e-7);
        assert_eq!(c.level(), 8, "between target/8 and target the level holds");
        for expected in [4, 2, 1, 1] {
            c.after_step(1e-8);
            assert_eq!(c.level(), expected);
        }
        assert_eq!(c.stats.raises, 3);
        assert_eq!(c.stats.max_used, 8);
        c.after_step(f64::NAN);
        assert_eq!(c.level(), 2, "a NaN residual counts as above the target");
    }
}
