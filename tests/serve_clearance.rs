//! The explorer's smallest clearance over several frames
//! (`analytic::min_separation_over`, pruned by the best gap so far) is the
//! brute force's to the last bit: every non-neighbour pair whose bounding
//! circles come within the margin, its full separating-axis gap, the
//! smallest gap, then the earliest frame, then the first pair. Checked on
//! frames of the analytic model over random spirals and on random chains
//! that fold over themselves (overlaps, every orientation), with 30 to 700
//! boards (the direct pair test below 512 boards, the grid above).

use benchdragon::analytic::{min_separation_of, min_separation_over, PairGap};
use benchdragon::chain::ChainState;
use benchdragon::dragon::{sat_gap, DragonSpec};
use benchdragon::run::run_analytic;
use benchdragon::scene::parse_scene;
use nalgebra::{Point2, Vector2};

/// A small deterministic generator (SplitMix64), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// Every pair, no broad phase: the pairs (a, b ≥ a + 2) whose bounding
/// circles come within `margin` (the broad phase's own test, written out),
/// the smallest (gap, time, pair).
fn brute_force(dragon: &DragonSpec, frames: &[&ChainState], margin: f64) -> Option<PairGap> {
    let mut best: Option<PairGap> = None;
    for st in frames {
        let poses: Vec<_> = (0..st.len() - 1).map(|k| st.board(dragon, k)).collect();
        for a in 0..poses.len() {
            for b in a + 2..poses.len() {
                let (pa, pb) = (&poses[a], &poses[b]);
                let reach = pa.bounding_radius() + pb.bounding_radius() + margin;
                let (ex, ey) = (pb.centre.x - pa.centre.x, pb.centre.y - pa.centre.y);
                if ex * ex + ey * ey >= reach * reach {
                    continue;
                }
                let cand = PairGap {
                    t: st.t,
                    gap: sat_gap(pa, pb),
                    boards: (a, b),
                };
                let better = best.is_none_or(|cur| {
                    cand.gap
                        .total_cmp(&cur.gap)
                        .then(cand.t.total_cmp(&cur.t))
                        .then(cand.boards.cmp(&cur.boards))
                        .is_lt()
                });
                if better {
                    best = Some(cand);
                }
            }
        }
    }
    best
}

fn assert_same(what: &str, got: Option<PairGap>, want: Option<PairGap>) {
    match (got, want) {
        (None, None) => {}
        (Some(g), Some(w)) => assert!(
            g.gap.to_bits() == w.gap.to_bits() && g.t.to_bits() == w.t.to_bits() && g.boards == w.boards,
            "{what}: pruned {g:?}, brute force {w:?}"
        ),
        _ => panic!("{what}: pruned {got:?}, brute force {want:?}"),
    }
}

/// A chain of `handles` handles at `spacings`, each board turned from the
/// last by a random angle up to `turn` (rad), so that it folds over itself.
fn random_chain(rng: &mut Rng, spacings: &[f64], turn: f64, t: f64) -> ChainState {
    let mut st = ChainState {
        t,
        ..ChainState::default()
    };
    let mut p = Point2::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0));
    let mut heading = rng.range(0.0, std::f64::consts::TAU);
    st.position.push(p);
    for &l in spacings {
        heading += rng.range(-turn, turn);
        p += Vector2::new(heading.cos(), heading.sin()) * l;
        st.position.push(p);
    }
    let n = st.position.len();
    st.q = vec![0.0; n];
    st.s = vec![0.0; n];
    st.tangent = vec![Vector2::x(); n];
    st.speed = vec![1.0; n];
    st
}

#[test]
fn random_folded_chains_match_the_brute_force() {
    let mut rng = Rng(15);
    let mut compared = 0;
    for case in 0..120 {
        let bodies = match case % 6 {
            5 => 520 + (rng.next() * 180.0) as usize,
            _ => 30 + (rng.next() * 200.0) as usize,
        };
        let dragon = DragonSpec::standard(
            rng.range(1.0, 4.0),
            rng.range(0.5, 3.0),
            rng.range(0.5, 3.0),
            bodies,
            rng.range(0.05, 0.6),
            0.1,
        );
        let turn = rng.range(0.05, 1.5);
        let frames: Vec<ChainState> = (0..1 + case % 5)
            .map(|k| random_chain(&mut rng, dragon.spacings(), turn, k as f64))
            .collect();
        let refs: Vec<&ChainState> = frames.iter().collect();
        let margin = [0.0, 0.3, 1.0, 5.0][case % 4];
        let got = min_separation_over(&dragon, &refs, margin);
        assert_same(
            &format!("case {case} ({bodies} bodies)"),
            got,
            brute_force(&dragon, &refs, margin),
        );
        // And the one-frame search, minimised over the frames.
        let per_frame = refs
            .iter()
            .filter_map(|f| min_separation_of(&dragon, f, margin))
            .min_by(|a, b| a.gap.total_cmp(&b.gap).then(a.t.total_cmp(&b.t)));
        assert_same(&format!("case {case}, one frame at a time"), got, per_frame);
        compared += 1;
    }
    assert_eq!(compared, 120);
}

#[test]
fn frames_of_the_model_on_random_spirals_match_the_brute_force() {
    let mut rng = Rng(0x5EED);
    let base = "Scene(path: Spiral(pitch: PITCH), head: (start: Turn(16.0)), time: (start: 0.0, end: END, step: 1.0), study: Trajectory(report_times: [0.0]))";
    let mut compared = 0;
    for case in 0..12 {
        let pitch = rng.range(0.45, 1.2);
        let end = rng.range(20.0, 200.0).round();
        let text = base
            .replace("PITCH", &format!("{pitch:.4}"))
            .replace("END", &format!("{end:.1}"));
        let scene = parse_scene(&text, "random.ron").expect("the scene parses");
        let report = run_analytic(&scene).expect("the scene runs");
        let n = report.states.len();
        let picked: Vec<&ChainState> = (0..16).map(|k| &report.states[k * (n - 1) / 15]).collect();
        for margin in [0.0, 1.0] {
            assert_same(
                &format!("spiral {case}, pitch {pitch:.4} m, margin {margin} m"),
                min_separation_over(&scene.dragon, &picked, margin),
                brute_force(&scene.dragon, &picked, margin),
            );
            compared += 1;
        }
    }
    assert_eq!(compared, 24);
}
