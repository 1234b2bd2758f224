//! Measurement harness for the engine model (all tests ignored): runs one
//! scene in both models over a chosen span with chosen settings and prints
//! the largest errors and where they occurred.
//!
//! `PROBE_SCENE=q4_turnaround PROBE_T0=-20 PROBE_T1=30 PROBE_HZ=120 PROBE_SUB=4
//!  cargo test --release --test engine_probe -- --ignored --nocapture`

use benchdragon::compare::compare_states;
use benchdragon::run::{run_analytic, run_engine};
use benchdragon::scene::{load_scene, Study};
use std::time::Instant;

/// User plus system CPU time of this process so far (s), from
/// `/proc/self/stat` (Linux; 100 clock ticks per second assumed), so that
/// the engine's CPU can be told from the analytic model's.
fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let after_name = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = after_name.split_whitespace().collect();
    let utime: f64 = fields.get(11)?.parse().ok()?;
    let stime: f64 = fields.get(12)?.parse().ok()?;
    Some((utime + stime) / 100.0)
}

fn env_f(k: &str) -> Option<f64> {
    std::env::var(k).ok().and_then(|s| s.parse().ok())
}

#[test]
#[ignore = "measurement; configure with PROBE_* variables"]
fn probe() {
    let name = std::env::var("PROBE_SCENE").unwrap_or_else(|_| "q4_turnaround".into());
    let p = format!("{}/scenes/{name}.ron", env!("CARGO_MANIFEST_DIR"));
    let mut scene = load_scene(std::path::Path::new(&p)).expect("scene");
    let t0 = env_f("PROBE_T0").unwrap_or(scene.times[0]);
    let t1 = env_f("PROBE_T1").unwrap_or(scene.t_end);
    let dt = env_f("PROBE_DT").unwrap_or(1.0);
    let n = ((t1 - t0) / dt).round() as usize;
    scene.times = (0..=n).map(|k| t0 + k as f64 * dt).collect();
    scene.t_end = t1;
    match &mut scene.study {
        Study::Trajectory { report_times, .. } | Study::Turnaround { report_times, .. } => report_times.clear(),
        _ => {}
    }
    if let Some(v) = env_f("PROBE_HZ") {
        scene.engine.step_hz = v;
    }
    if let Some(v) = env_f("PROBE_SUB") {
        scene.engine.substeps = v as usize;
    }
    if let Some(v) = env_f("PROBE_PGS") {
        scene.engine.pgs_iterations = v as usize;
    }
    if let Some(v) = env_f("PROBE_WARM") {
        scene.engine.warmstart_joints = v != 0.0;
    }
    if let Some(v) = env_f("PROBE_MAXPGS") {
        scene.engine.max_pgs_iterations = v as usize;
    }
    if let Some(v) = env_f("PROBE_CHUNK") {
        scene.engine.chunk_boards = v as usize;
    }
    if let Some(v) = env_f("PROBE_GRADE") {
        scene.engine.mass_grading = v;
    }
    if let Some(v) = env_f("PROBE_TARGET") {
        scene.engine.residual_target = v;
    }
    scene.engine.joint_tolerance = env_f("PROBE_JTOL").unwrap_or(f64::INFINITY);
    scene.engine.path_tolerance = env_f("PROBE_PTOL").unwrap_or(f64::INFINITY);
    let analytic = run_analytic(&scene).expect("analytic");
    let start = Instant::now();
    let cpu0 = process_cpu_seconds();
    let (engine, fig) = run_engine(&scene).expect("engine");
    let cpu = process_cpu_seconds().zip(cpu0).map(|(b, a)| b - a);
    let wall = start.elapsed().as_secs_f64();
    let c = compare_states(&analytic.states, &engine.states);
    println!("{:?}", fig.sweeps);
    let worst = c
        .rows
        .iter()
        .max_by(|a, b| a.position_error.total_cmp(&b.position_error))
        .copied();
    let worst_v = c
        .rows
        .iter()
        .max_by(|a, b| a.speed_error.abs().total_cmp(&b.speed_error.abs()))
        .copied();
    println!(
        "{name} {t0}..{t1} {:?}: pos {:.3e} m at {:?}; speed {:.3e} m/s at {:?}; joint {:.2e} path {:.2e}; {wall:.2} s wall, {:.2} s CPU",
        scene.engine, c.max_position_error, worst.map(|r| (r.t, r.handle)), c.max_speed_error,
        worst_v.map(|r| (r.t, r.handle)), fig.max_joint_error, fig.max_path_error, cpu.unwrap_or(f64::NAN)
    );
    if let Some(td) = env_f("PROBE_DUMP_T") {
        for r in c.rows.iter().filter(|r| (r.t - td).abs() < 1e-9) {
            let a = analytic.states.iter().find(|s| (s.t - td).abs() < 1e-9).expect("state");
            let e = engine.states.iter().find(|s| (s.t - td).abs() < 1e-9).expect("state");
            let d = e.position[r.handle] - a.position[r.handle];
            let along = d.dot(&a.tangent[r.handle]);
            println!(
                "h {:3} s {:9.4} v_a {:.6} v_e {:.6} err {:.3e} along {:+.3e} normal {:+.3e} kappa {:.4}",
                r.handle,
                a.s[r.handle],
                a.speed[r.handle],
                e.speed[r.handle],
                r.position_error,
                along,
                (d.norm_squared() - along * along).max(0.0).sqrt(),
                scene.path.curvature(a.s[r.handle])
            );
        }
    }
    if std::env::var("PROBE_PER_TIME").is_ok() {
        for (t, p, v) in &c.per_time {
            let h = c
                .rows
                .iter()
                .filter(|r| r.t == *t)
                .max_by(|a, b| a.position_error.total_cmp(&b.position_error))
                .map(|r| r.handle);
            println!("t {t:8.3}  pos {p:.3e} at {h:?}  speed {v:.3e}");
        }
    }
}

/// Inserts a fixed body at the origin and `n` boxes 1 m long (density 1)
/// in a straight line from it at angle `angle` (rad), each pinned to the one
/// before by a revolute joint at their shared end, the first to the fixed
/// body; returns the boxes, first to last.
fn chain_of_boxes(
    w: &mut rapier2d_f64::prelude::PhysicsWorld,
    n: usize,
    angle: f64,
) -> Vec<rapier2d_f64::prelude::RigidBodyHandle> {
    use rapier2d_f64::prelude::*;
    let ground = w.insert_body(RigidBodyBuilder::fixed());
    let dir = Vector::new(angle.cos(), angle.sin());
    let mut prev = ground;
    let mut boxes = Vec::with_capacity(n);
    for k in 0..n {
        let (b, _) = w.insert(
            RigidBodyBuilder::dynamic()
                .translation(dir * (k as f64 + 0.5))
                .rotation(angle)
                .can_sleep(false),
            ColliderBuilder::cuboid(0.5, 0.05).density(1.0),
        );
        let anchor1 = if k == 0 { Vector::ZERO } else { Vector::new(0.5, 0.0) };
        w.impulse_joints.insert(
            prev,
            b,
            RevoluteJointBuilder::new()
                .local_anchor1(anchor1)
                .local_anchor2(Vector::new(-0.5, 0.0))
                .contacts_enabled(false),
            true,
        );
        prev = b;
        boxes.push(b);
    }
    boxes
}

/// Does rapier 0.36 use joint warm starting at all? A chain of 20 boxes
/// hanging from a fixed body under gravity, stepped with
/// `warmstart_coefficient` 1 and 0: if joint impulses were carried between
/// steps and substeps, the two runs would differ.
#[test]
#[ignore = "measurement"]
fn rapier_joint_warm_start_changes_a_hanging_chain() {
    use rapier2d_f64::prelude::*;
    let run = |coeff: f64, warm: bool| {
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::new(0.0, -9.81);
        w.integration_parameters.warmstart_joints = warm;
        w.integration_parameters.warmstart_coefficient = coeff;
        let boxes = chain_of_boxes(&mut w, 20, 0.0);
        for _ in 0..200 {
            w.step();
        }
        w.bodies[boxes[19]].translation()
    };
    println!("warm 1: {:?}", run(1.0, true));
    println!("warm 0: {:?}", run(0.0, true));
    println!("off   : {:?}", run(1.0, false));
}

/// A chain of `PROBE_N` boxes hanging straight down from a fixed body under
/// gravity, started at rest in its equilibrium pose: the tail's sag below
/// its exact place and the largest speed after 2 s, with rapier's joint warm
/// start on and off (`PROBE_SUB` substeps, `PROBE_PGS` sweeps, 120 Hz).
/// Unpatched rapier gives the same with it on and off for 10 to 300 boxes.
#[test]
#[ignore = "measurement"]
fn rapier_hanging_chain_settles() {
    use rapier2d_f64::prelude::*;
    let n = env_f("PROBE_N").unwrap_or(100.0) as usize;
    let sub = env_f("PROBE_SUB").unwrap_or(4.0) as usize;
    let pgs = env_f("PROBE_PGS").unwrap_or(1.0) as usize;
    let run = |warm: bool, coeff: f64| {
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::new(0.0, -9.81);
        w.integration_parameters.dt = 1.0 / 120.0;
        w.integration_parameters.num_solver_iterations = sub;
        w.integration_parameters.num_internal_pgs_iterations = pgs;
        w.integration_parameters.warmstart_joints = warm;
        w.integration_parameters.warmstart_coefficient = coeff;
        let bodies = chain_of_boxes(&mut w, n, -std::f64::consts::FRAC_PI_2);
        for _ in 0..240 {
            w.step();
        }
        let tail = w.bodies[bodies[n - 1]].translation();
        let vmax = bodies
            .iter()
            .map(|&b| w.bodies[b].linvel().length())
            .fold(0.0, f64::max);
        (-(n as f64) + 0.5 - tail.y, vmax)
    };
    for (warm, c) in [(false, 1.0), (true, 1.0), (true, 0.9), (true, 0.5)] {
        let (sag, v) = run(warm, c);
        println!("n {n} sub {sub} pgs {pgs} warm {warm} coeff {c}: tail sag {sag:.3e} m, max speed {v:.3e} m/s");
    }
}

/// The impulses rapier stores in the two joints of two 1 kg boxes hanging
/// under gravity from a fixed body (at rest they would be 2 m g Δt and
/// m g Δt per substep), step by step, with the joint warm start off and on.
/// With rapier patched so that its warm start acts (`src/engine/adaptive.rs`)
/// the stored impulse is seen to carry the position correction of the step
/// before; unpatched, both runs agree to round-off.
#[test]
#[ignore = "measurement"]
fn rapier_stored_joint_impulse_of_a_hanging_box() {
    use rapier2d_f64::prelude::*;
    for (warm, sub) in [(false, 1usize), (true, 1)] {
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::new(0.0, -10.0);
        w.integration_parameters.dt = 0.01;
        w.integration_parameters.num_solver_iterations = sub;
        w.integration_parameters.warmstart_joints = warm;
        let ground = w.insert_body(RigidBodyBuilder::fixed());
        let mut prev = ground;
        let mut js = vec![];
        for k in 0..2 {
            let b = w.insert_body(
                RigidBodyBuilder::dynamic()
                    .additional_mass_properties(MassProperties::new(Vector::ZERO, 1.0, 1.0))
                    .translation(Vector::new(0.0, -1.0 - 2.0 * k as f64))
                    .can_sleep(false),
            );
            let a1 = if k == 0 { Vector::ZERO } else { Vector::new(0.0, -1.0) };
            js.push(
                w.impulse_joints.insert(
                    prev,
                    b,
                    RevoluteJointBuilder::new()
                        .local_anchor1(a1)
                        .local_anchor2(Vector::new(0.0, 1.0)),
                    true,
                ),
            );
            prev = b;
        }
        for k in 0..6 {
            w.step();
            println!(
                "warm {warm} sub {sub} step {k}: impulses {:?} {:?} (m g dt/sub = {}), vy {:.3e}",
                w.impulse_joints.get(js[0]).map(|j| j.impulses.y),
                w.impulse_joints.get(js[1]).map(|j| j.impulses.y),
                10.0 * 0.01 / sub as f64,
                w.bodies[prev].linvel().y
            );
        }
    }
}

/// How accurately does rapier 0.36 integrate a free multibody? Four boards
/// of the dragon's size (1.65 m between holes, 7.4 kg) in a straight line,
/// spinning at 0.11 rad/s (the dragon's turning rate on question 1) about
/// their common centre of mass, with no other force: the exact motion is a
/// rigid rotation about the resting centre. Built once from impulse
/// revolute joints and once as one multibody (`src/engine/chunks.rs`),
/// stepped for 1 s at 120, 240 and 480 Hz × 4 substeps. Measured: the
/// multibody keeps its shape to 1e-15 rad but the whole chain drifts
/// 3.1e-5 / 1.6e-5 / 7.8e-6 m, the impulse chain 7.1e-7 / 3.2e-7 /
/// 1.6e-7 m: rapier's multibody free motion is first order in the step and
/// about 45 times less accurate than its rigid bodies'.
#[test]
#[ignore = "measurement"]
fn rapier_free_multibody_spin_drifts_with_the_step() {
    use rapier2d_f64::prelude::*;
    let run = |multibody: bool, hz: f64| -> f64 {
        let mut w = PhysicsWorld::new();
        w.gravity = Vector::ZERO;
        w.integration_parameters.dt = 1.0 / hz;
        w.integration_parameters.num_solver_iterations = 4;
        let (n, half, omega) = (4, 0.825, 0.11);
        let (mass, inertia) = (7.4, 7.4 * 1.65 * 1.65 / 12.0);
        let xs: Vec<f64> = (0..n).map(|k| -2.0 * half * k as f64).collect();
        let cx = xs.iter().sum::<f64>() / n as f64;
        let boards: Vec<_> = xs
            .iter()
            .map(|&x| {
                w.insert_body(
                    RigidBodyBuilder::dynamic()
                        .translation(Vector::new(x, 0.0))
                        .linvel(Vector::new(0.0, omega * (x - cx)))
                        .angvel(omega)
                        .additional_mass_properties(MassProperties::new(Vector::ZERO, mass, inertia))
                        .can_sleep(false),
                )
            })
            .collect();
        for k in 1..n {
            let hinge = RevoluteJointBuilder::new()
                .local_anchor1(Vector::new(-half, 0.0))
                .local_anchor2(Vector::new(half, 0.0))
                .contacts_enabled(false);
            if multibody {
                w.multibody_joints
                    .insert(boards[k - 1], boards[k], hinge, true)
                    .expect("joint");
            } else {
                w.impulse_joints.insert(boards[k - 1], boards[k], hinge, true);
            }
        }
        if multibody {
            let link = *w.multibody_joints.rigid_body_link(boards[0]).expect("root");
            let mb = w.multibody_joints.get_multibody_mut(link.multibody).expect("multibody");
            mb.damping_mut().fill(0.0);
            let mut v = mb.generalized_velocity_mut();
            v[1] = omega * (xs[0] - cx);
            v[2] = omega;
        }
        let steps = hz as usize;
        for _ in 0..steps {
            w.step();
        }
        let a = omega * steps as f64 / hz;
        xs.iter()
            .zip(&boards)
            .map(|(&x, &b)| {
                let exact = Vector::new(cx + (x - cx) * a.cos(), (x - cx) * a.sin());
                (w.bodies[b].translation() - exact).length()
            })
            .fold(0.0, f64::max)
    };
    for hz in [120.0, 240.0, 480.0] {
        let (impulse, multibody) = (run(false, hz), run(true, hz));
        println!("{hz} Hz: impulse chain {impulse:.3e} m, multibody {multibody:.3e} m after 1 s");
        assert!(
            multibody > 10.0 * impulse,
            "the multibody drift is gone: {multibody:e} m"
        );
    }
}
