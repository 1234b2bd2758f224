//! `EngineModel`: the dragon simulated by rapier2d, sampled as the same
//! [`ChainState`]s the analytic model produces.
//!
//! The model is started from the chain placed on the path at `t_start` (the
//! chain solver and velocity projection of [`crate::chain`]), so both models
//! share their initial state, then advanced by rapier alone: the kinematic
//! head and the path joints of `drive.rs` are its only inputs. After every
//! step the health checks of `health.rs` run.

use super::adaptive::{SweepControl, SweepStats};
use super::contacts::{ContactWatch, StartedPairs};
use super::drive::Driver;
use super::health::{self, HealthFigures};
use super::projection::OnPath;
use super::world::ChainWorld;
use super::{EngineContact, EngineError, EngineSettings};
use crate::cancel::CancelToken;
use crate::chain::{handle_speeds, solve_chain, ChainState};
use crate::dragon::DragonSpec;
use crate::motion::HeadMotion;
use crate::numeric::Tolerance;
use crate::path::Path;
use crate::units::{Meter, Second};

/// The engine model of a dragon on a path.
pub struct EngineModel<'a> {
    path: &'a dyn Path,
    head: HeadMotion,
    settings: EngineSettings,
    pub(super) cw: ChainWorld,
    pub(super) driver: Driver,
    /// Nearest path parameter and path sample of each handle now.
    now: OnPath,
    /// Current time (s).
    t: Second,
    /// Steps taken.
    steps: u64,
    /// Largest health figures seen since the start.
    worst: HealthFigures,
    /// Sweeps per substep of the next step (`adaptive.rs`).
    sweeps: SweepControl,
    /// Checked before every step.
    cancel: CancelToken,
    /// The boards' momentum (kg·m/s) before the last step (`loads.rs`).
    pub(super) momentum_before: nalgebra::Vector2<f64>,
}

impl std::fmt::Debug for EngineModel<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EngineModel")
            .field("t", &self.t)
            .field("steps", &self.steps)
            .field("settings", &self.settings)
            .finish_non_exhaustive()
    }
}

impl<'a> EngineModel<'a> {
    /// The dragon placed on `path` with the head where `head` puts it at
    /// `t_start` (s), every handle moving at its analytic speed.
    pub fn new(
        path: &'a dyn Path,
        dragon: &DragonSpec,
        head: HeadMotion,
        settings: EngineSettings,
        t_start: Second,
    ) -> Result<Self, EngineError> {
        settings.validate()?;
        let q_head = head.q_at(path, t_start)?;
        let mut state = ChainState::default();
        solve_chain(path, dragon.spacings(), q_head, None, Tolerance::default(), &mut state)
            .map_err(|source| EngineError::InitialChain { t: t_start, source })?;
        state.t = t_start;
        handle_speeds(&mut state, head.speed_at(t_start));
        Self::from_state(path, dragon, head, settings, &state)
    }

    /// The dragon started from a given state of all its handles (positions,
    /// path tangents and speeds at time `initial.t`).
    pub fn from_state(
        path: &'a dyn Path,
        dragon: &DragonSpec,
        head: HeadMotion,
        settings: EngineSettings,
        initial: &ChainState,
    ) -> Result<Self, EngineError> {
        settings.validate_for_boards(dragon.board_count())?;
        let n = dragon.handle_count();
        let lens = [
            initial.q.len(),
            initial.position.len(),
            initial.tangent.len(),
            initial.speed.len(),
        ];
        if dragon.board_count() == 0 || lens.iter().any(|&l| l != n) {
            return Err(EngineError::StateMismatch {
                expected: n,
                found: lens.iter().copied().min().unwrap_or(0),
            });
        }
        let mut cw = ChainWorld::build(dragon, initial, &settings);
        let driver = Driver::new(&mut cw, initial, settings.path_correction);
        Ok(Self {
            path,
            head,
            settings,
            cw,
            driver,
            now: OnPath::from_q(path, &initial.q),
            t: initial.t,
            steps: 0,
            worst: HealthFigures::default(),
            sweeps: SweepControl::new(&settings),
            cancel: CancelToken::default(),
            momentum_before: nalgebra::Vector2::zeros(),
        })
    }

    /// The model stops with [`EngineError::Cancelled`] at the first step
    /// after `token` is cancelled.
    pub fn with_cancel(mut self, token: CancelToken) -> Self {
        self.cancel = token;
        self
    }

    /// Current simulated time (s).
    pub fn time(&self) -> Second {
        self.t
    }
    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The settings in use.
    pub fn settings(&self) -> &EngineSettings {
        &self.settings
    }
    /// Largest gap (m) seen at any handle joint since the start.
    pub fn max_joint_gap(&self) -> Meter {
        self.worst.max_joint_gap
    }
    /// Largest distance (m) of any handle from the path since the start.
    pub fn max_path_distance(&self) -> Meter {
        self.worst.max_path_distance
    }
    /// The head's speed along the path (m/s).
    pub fn head_speed(&self) -> f64 {
        self.head.speed()
    }
    /// How the error control used rapier's Gauss–Seidel sweeps so far.
    pub fn sweep_stats(&self) -> SweepStats {
        self.sweeps.stats
    }

    /// One step of `dt` (s) ending at `t_end` (s), reporting events to `events`.
    fn step_to(
        &mut self,
        t_end: Second,
        dt: Second,
        events: &dyn rapier2d_f64::pipeline::EventHandler,
    ) -> Result<(), EngineError> {
        if self.cancel.is_cancelled() {
            return Err(EngineError::Cancelled { t: self.t });
        }
        let q_head = self.head.q_at(self.path, t_end)?;
        self.driver
            .prepare(&mut self.cw, self.path, &self.now, q_head, self.t, dt)?;
        self.cw.world.integration_parameters.dt = dt;
        self.cw.world.integration_parameters.num_internal_pgs_iterations = self.sweeps.level();
        self.momentum_before = self.cw.momentum();
        self.cw.world.step_with_events(&(), events);
        self.cw.after_step();
        self.t = t_end;
        self.steps += 1;
        let fig = health::check(
            &self.cw,
            self.path,
            &self.settings,
            self.t,
            &self.driver.predicted,
            &mut self.now,
        )?;
        self.worst.max_joint_gap = self.worst.max_joint_gap.max(fig.max_joint_gap);
        self.worst.max_path_distance = self.worst.max_path_distance.max(fig.max_path_distance);
        self.sweeps.after_step(fig.max_joint_gap.max(fig.max_path_distance));
        Ok(())
    }

    /// One step of the nominal length `1 / step_hz` (s).
    pub fn step(&mut self) -> Result<(), EngineError> {
        let dt = self.settings.dt();
        self.step_to(self.t + dt, dt, &())
    }

    /// Advances to time `target` (s) in equal steps no longer than
    /// `1 / step_hz`, the last one ending exactly at `target`.
    pub fn advance_to(&mut self, target: Second) -> Result<(), EngineError> {
        if !target.is_finite() {
            return Err(EngineError::NonFiniteTime { requested: target });
        }
        let remaining = target - self.t;
        let eps = 1e-12 * (1.0 + self.t.abs());
        if remaining.is_nan() || remaining < -eps {
            return Err(EngineError::SampleInPast {
                requested: target,
                now: self.t,
            });
        }
        if remaining <= eps {
            return Ok(());
        }
        let n = (remaining * self.settings.step_hz - 1e-9).ceil().max(1.0);
        let h = remaining / n;
        let t0 = self.t;
        let count = n as u64;
        for j in 1..=count {
            let t_end = if j == count { target } else { t0 + j as f64 * h };
            self.step_to(t_end, h, &())?;
        }
        Ok(())
    }

    /// The state of every handle now: positions of the holes as carried by
    /// the boards, speeds as the magnitudes of their velocities, and the
    /// nearest path parameter, arc length and path tangent.
    pub fn state(&self) -> ChainState {
        let n = self.cw.handle_count();
        let mut st = ChainState {
            t: self.t,
            q: self.now.q.clone(),
            s: Vec::with_capacity(n),
            position: Vec::with_capacity(n),
            tangent: Vec::with_capacity(n),
            speed: Vec::with_capacity(n),
        };
        for i in 0..n {
            let (x, v) = self.cw.handle_motion(i);
            st.s.push(self.path.s_of_q(self.now.q[i]));
            st.position.push(x);
            st.tangent.push(self.now.at[i].tangent());
            st.speed.push(v.norm());
        }
        st
    }

    /// States at every time of `sample_times` (s), which must not decrease
    /// and must not lie before the current time.
    pub fn run(&mut self, sample_times: &[Second]) -> Result<Vec<ChainState>, EngineError> {
        let mut out = Vec::with_capacity(sample_times.len());
        for &t in sample_times {
            self.advance_to(t)?;
            out.push(self.state());
        }
        Ok(out)
    }

    /// Steps at the nominal length until two non-neighbouring boards touch
    /// or `t_end` (s) is reached. Collision events raise the alarm; the
    /// contact-manifold distance of each alarmed pair, stamped with the time
    /// before the step that computed it, is interpolated to its zero (see
    /// `contacts.rs`). Boards already touching at the start are the contact,
    /// at the start. Returns `None` if no contact happens by `t_end`.
    ///
    /// On return the model stands one step past the reading that showed the
    /// overlap; for the state at the contact time, run a fresh model to
    /// `contact.time` with [`Self::run`].
    pub fn first_contact(&mut self, t_end: Second) -> Result<Option<EngineContact>, EngineError> {
        if !t_end.is_finite() {
            return Err(EngineError::NonFiniteTime { requested: t_end });
        }
        let dt = self.settings.dt();
        let recycling = self.cw.world.integration_parameters.contact_recycling;
        self.cw.world.integration_parameters.contact_recycling = false;
        self.cw.set_collisions(true);
        let events = StartedPairs::default();
        let mut watch = ContactWatch::default();
        let mut found = None;
        let mut result = Ok(());
        let t_search = self.t;
        while self.t < t_end {
            let t_before = self.t;
            let t_next = (t_before + dt).min(t_end);
            if let Err(e) = self.step_to(t_next, t_next - t_before, &events) {
                result = Err(e);
                break;
            }
            let first = t_before == t_search;
            if let Some(c) = watch.after_step(&self.cw, &events.take(), t_before, first) {
                found = Some(c);
                break;
            }
        }
        self.cw.world.integration_parameters.contact_recycling = recycling;
        self.cw.set_collisions(false);
        result.map(|()| found)
    }
}
