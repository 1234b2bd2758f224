//! Clipping to a window of the plane: what of a line or a board lies inside
//! the chart, so that pictures zoomed on part of the dragon draw only that.

/// A window of the plane ((x₀, x₁), (y₀, y₁)) (m).
pub(super) type Window = ((f64, f64), (f64, f64));

/// Whether `p` lies in `w` (edges included).
pub(super) fn inside(p: (f64, f64), w: Window) -> bool {
    p.0 >= w.0 .0 && p.0 <= w.0 .1 && p.1 >= w.1 .0 && p.1 <= w.1 .1
}

/// The runs of a polyline whose points lie inside `w` (plotters does not
/// clip; a point outside would be drawn on the chart's edge).
pub(super) fn runs_inside(line: &[(f64, f64)], w: Window) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![Vec::new()];
    for &p in line {
        if inside(p, w) {
            runs.last_mut().expect("one run at least").push(p);
        } else if !runs.last().expect("one run at least").is_empty() {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| r.len() > 1);
    runs
}

/// A convex polygon clipped to `w` (Sutherland–Hodgman, one edge of the
/// window at a time); fewer than three points when nothing is inside.
pub(super) fn clip_convex(polygon: &[(f64, f64)], w: Window) -> Vec<(f64, f64)> {
    let mut pts = polygon.to_vec();
    // Each edge as (axis, bound, keep the side above the bound).
    for (axis, bound, above) in [
        (0, w.0 .0, true),
        (0, w.0 .1, false),
        (1, w.1 .0, true),
        (1, w.1 .1, false),
    ] {
        let coord = |p: (f64, f64)| if axis == 0 { p.0 } else { p.1 };
        let keep = |p: (f64, f64)| if above { coord(p) >= bound } else { coord(p) <= bound };
        let mut out = Vec::with_capacity(pts.len() + 2);
        for i in 0..pts.len() {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            if keep(a) {
                out.push(a);
            }
            if keep(a) != keep(b) {
                let f = (bound - coord(a)) / (coord(b) - coord(a));
                out.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
            }
        }
        pts = out;
        if pts.is_empty() {
            break;
        }
    }
    pts
}
