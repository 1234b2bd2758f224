//! The engine model's numbers are pinned bit for bit: question 1 from 0 to
//! 30 s and question 4 from −3 to 16 s (across the S-curve's curvature jump
//! and the speed-ratio peak, where the error control raises the sweeps) run
//! through `run_engine` at the default settings, and every f64 of every
//! state (time, path parameter, arc length, position, tangent, speed) and
//! of the run's figures (joint and path errors, steps, sweeps) is hashed
//! by its bits (FNV-1a, 64 bits) and compared with a stored constant, as
//! `tests/determinism.rs` does for the analytic model.
//!
//! Contract: a change made for speed alone (the re-anchoring of the path
//! joints, the health checks, the projection, rapier's settings) leaves
//! these hashes unchanged. A change of the constants is a change of the
//! engine's physics or of its numerics: say why in the commit that renews
//! them (for example a new chain layout or other default settings).

use benchdragon::run::{run_engine, EngineFigures};
use benchdragon::scene::{load_scene, Study};

/// FNV-1a 64 of question 1's engine states at t = 0, 1, …, 30 s.
const Q1_0_30_FNV1A: u64 = 0xe711_0fac_f0ec_3eb4;
/// FNV-1a 64 of question 4's engine states at t = −3, −2, …, 16 s.
const Q4_M3_16_FNV1A: u64 = 0xef35_dd18_b31e_98c3;

/// FNV-1a, 64 bits, fed one f64 at a time by its bits.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn f64(&mut self, x: f64) {
        self.bytes(&x.to_bits().to_le_bytes());
    }
    fn u64(&mut self, x: u64) {
        self.bytes(&x.to_le_bytes());
    }
}

/// The hash of `stem`'s engine run over the whole seconds `t0..=t1` (s).
fn engine_hash(stem: &str, t0: i32, t1: i32) -> (u64, EngineFigures) {
    let p = format!("{}/scenes/{stem}.ron", env!("CARGO_MANIFEST_DIR"));
    let mut scene = load_scene(std::path::Path::new(&p)).expect("scene");
    scene.times = (t0..=t1).map(f64::from).collect();
    scene.t_end = f64::from(t1);
    match &mut scene.study {
        Study::Trajectory { report_times, .. } | Study::Turnaround { report_times, .. } => report_times.clear(),
        _ => panic!("{stem} is not a trajectory"),
    }
    let (report, figures) = run_engine(&scene).expect("the engine runs");
    assert_eq!(report.states.len(), (t1 - t0 + 1) as usize);
    let mut h = Fnv::new();
    for st in &report.states {
        h.f64(st.t);
        for i in 0..st.len() {
            for x in [
                st.q[i],
                st.s[i],
                st.position[i].x,
                st.position[i].y,
                st.tangent[i].x,
                st.tangent[i].y,
                st.speed[i],
            ] {
                h.f64(x);
            }
        }
    }
    h.f64(figures.max_joint_error);
    h.f64(figures.max_path_error);
    for n in [
        figures.steps,
        figures.sweeps.raised_steps,
        figures.sweeps.raises,
        figures.sweeps.max_used as u64,
        figures.sweeps.total_sweeps,
    ] {
        h.u64(n);
    }
    (h.0, figures)
}

#[test]
fn question_one_in_the_engine_matches_its_stored_hash() {
    let (h, figures) = engine_hash("q1_coil_in", 0, 30);
    assert_eq!(h, Q1_0_30_FNV1A, "FNV-1a of q1 0..30 s is {h:#018x} ({figures:?})");
}

#[test]
fn question_four_in_the_engine_matches_its_stored_hash() {
    let (h, figures) = engine_hash("q4_turnaround", -3, 16);
    assert!(figures.sweeps.raised_steps > 0, "the error control was not exercised");
    assert_eq!(h, Q4_M3_16_FNV1A, "FNV-1a of q4 −3..16 s is {h:#018x} ({figures:?})");
}
