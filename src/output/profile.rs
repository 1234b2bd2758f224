//! `profile.csv`: the fastest passage's head speed profile, one row per
//! point (every grid sample, kink and switching point), handles 0-based as
//! everywhere in the library's figures (0 = the head's front handle).

use std::fmt::Write as _;

/// One point of a head speed profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileRow {
    /// Head arc length (m).
    pub s: f64,
    /// Time since the start of the passage (s).
    pub t: f64,
    /// Head speed (m/s).
    pub head_speed: f64,
    /// The velocity limit curve (m/s).
    pub v_lim: f64,
    /// The handle with the largest speed ratio (0 = head).
    pub binding_handle: usize,
    /// What holds the speed down from here to the next row
    /// (`handle_speed`, `head_speed`, `accelerate`, `brake`).
    pub bound: &'static str,
}

/// The rows as CSV: `s,t,head_speed,v_lim,binding_handle,bound`, lengths
/// in m, times in s, speeds in m/s, to 1e-12.
pub fn profile_csv(rows: &[ProfileRow]) -> String {
    let mut csv = String::from("s,t,head_speed,v_lim,binding_handle,bound\n");
    for r in rows {
        let _ = writeln!(
            csv,
            "{:.12},{:.12},{:.12},{:.12},{},{}",
            r.s, r.t, r.head_speed, r.v_lim, r.binding_handle, r.bound
        );
    }
    csv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_is_written_with_its_header() {
        let csv = profile_csv(&[ProfileRow {
            s: -1.5,
            t: 0.25,
            head_speed: 2.0,
            v_lim: 2.0,
            binding_handle: 0,
            bound: "handle_speed",
        }]);
        assert_eq!(
            csv,
            "s,t,head_speed,v_lim,binding_handle,bound\n\
             -1.500000000000,0.250000000000,2.000000000000,2.000000000000,0,handle_speed\n"
        );
    }
}
