//! The `path` section and the head's start on it, checked.

use super::{Checker, MAX_SIZE};
use crate::dragon::DragonSpec;
use crate::path::{self as formations, Path, Spiral};
use crate::scene::checked::{turn_field, SceneError};
use crate::scene::config::{HeadStart, PathConfig};
use crate::scene::limits;

impl Checker<'_> {
    pub(super) fn path(&self, p: &PathConfig) -> Result<Box<dyn Path>, SceneError> {
        match p {
            PathConfig::Spiral {
                pitch,
                direction,
                rotation,
                mirrored,
            } => {
                self.size("path.pitch", *pitch, false, "the pitch")?;
                self.num("path.rotation", *rotation, true, "")?;
                Ok(Box::new(Spiral::new(*pitch, *direction, *rotation, *mirrored)))
            }
            PathConfig::Turnaround { .. } => Err(self.err("path", "a Turnaround path is built from its S-curve")),
            PathConfig::Circle { radius, laps } => {
                self.count("path.laps", *laps, 1000)?;
                self.size("path.radius", *radius, false, "the radius")?;
                Ok(Box::new(
                    formations::circle(*radius, *laps).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::FigureEight { radius, laps } => {
                self.count("path.laps", *laps, 1000)?;
                self.size("path.radius", *radius, false, "the radius")?;
                Ok(Box::new(
                    formations::figure_eight(*radius, *laps).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::Serpentine { radius, arcs, lead_in } => {
                self.count("path.arcs", *arcs, 10_000)?;
                self.size("path.radius", *radius, false, "the radius")?;
                self.size("path.lead_in", *lead_in, true, "the lead-in")?;
                Ok(Box::new(
                    formations::serpentine(*radius, *arcs, *lead_in).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::DoubleSpiral {
                pitch,
                circle_radius,
                ratio,
            } => {
                self.size("path.pitch", *pitch, false, "the pitch")?;
                self.size("path.circle_radius", *circle_radius, false, "the circle radius")?;
                self.ratio("path.ratio", *ratio)?;
                self.limit(limits::scurve(*pitch, *circle_radius, None))?;
                Ok(Box::new(
                    formations::double_spiral(*pitch, *circle_radius, *ratio).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::Spline {
                points,
                closed,
                laps,
                lead_in,
            } => self.spline(points, *closed, *laps, *lead_in),
        }
    }

    /// A spline through at most 10,000 points of coordinates within ±1e9 m.
    fn spline(
        &self,
        points: &[(f64, f64)],
        closed: bool,
        laps: u32,
        lead_in: f64,
    ) -> Result<Box<dyn Path>, SceneError> {
        if points.len() > 10_000 {
            return Err(self.err("path.points", "at most 10,000 points"));
        }
        self.count("path.laps", laps, 1000)?;
        for &(x, y) in points {
            for v in [x, y] {
                self.num(
                    "path.points",
                    v,
                    v.abs() <= MAX_SIZE,
                    "coordinates must lie in -1e9..=1e9 m",
                )?;
            }
        }
        self.size("path.lead_in", lead_in, true, "the lead-in")?;
        let pts: Vec<nalgebra::Point2<f64>> = points.iter().map(|&(x, y)| nalgebra::Point2::new(x, y)).collect();
        let opts = formations::SplineOptions { closed, laps, lead_in };
        Ok(Box::new(
            formations::spline(&pts, opts).map_err(|e| self.formation_err(&e))?,
        ))
    }

    pub(super) fn head_start(
        &self,
        cfg: &PathConfig,
        path: &dyn Path,
        dragon: &DragonSpec,
        start: HeadStart,
    ) -> Result<f64, SceneError> {
        let field = "head.start";
        let spiral = match cfg {
            PathConfig::Spiral {
                pitch,
                direction,
                rotation,
                mirrored,
            } => Some(Spiral::new(*pitch, *direction, *rotation, *mirrored)),
            _ => None,
        };
        let theta = |th: f64| -> Result<f64, SceneError> {
            let sp = spiral
                .as_ref()
                .ok_or_else(|| self.err(field, "Turn and Theta need a spiral path; use ArcLength or Point"))?;
            self.num(field, th, th >= 0.0, "the polar angle must be ≥ 0 rad")?;
            Ok(sp.q_of_theta(th))
        };
        match start {
            HeadStart::Turn(n) => {
                self.num(field, n, n >= 0.0, "the turn number must be ≥ 0")?;
                theta(2.0 * std::f64::consts::PI * n)
            }
            HeadStart::Theta(th) => theta(th),
            HeadStart::ArcLength(s) => {
                let (lo, hi) = path.s_range();
                self.num(
                    field,
                    s,
                    s >= lo && s <= hi,
                    &format!("the arc length must lie on the path, {lo}..={hi} m"),
                )?;
                Ok(path.q_of_s(s))
            }
            HeadStart::Fit => {
                let s = formations::start_for(path, dragon.spacings()).map_err(|e| match e {
                    // No start helps a path tighter than a board: its size is to change.
                    formations::FormationError::TooCurved { .. } => self.err(turn_field(cfg), e),
                    _ => self.err(field, e),
                })?;
                Ok(path.q_of_s(s))
            }
            HeadStart::Point(x, y) => {
                self.num(field, x, true, "")?;
                self.num(field, y, true, "")?;
                let p = nalgebra::Point2::new(x, y);
                let q = match &spiral {
                    Some(sp) => sp.theta_of_point(p, 1e-6).map(|th| sp.q_of_theta(th)),
                    None => path.nearest_q(p, path.q_of_s(0.0)),
                };
                match q {
                    Some(q) if (path.sample(q).point - p).norm() <= 1e-6 => Ok(q),
                    _ => Err(self.err(
                        field,
                        format!("the point ({x}, {y}) is not on the path (within 1e-6 m)"),
                    )),
                }
            }
        }
    }
}
