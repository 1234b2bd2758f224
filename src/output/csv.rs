//! `trajectory.csv`: one row per sample and handle, `t,handle,x,y,speed`.
//!
//! Numbers are written with 12 decimals, exactly as `format!("{:.12}", x)`
//! writes them (the determinism hash holds these bytes), but about six times
//! faster: a double `m·2^e` below 1e6 in size is scaled by 10^12 in 128-bit
//! integers, exactly, and rounded half to even as the standard library
//! rounds. `ryu` and `zmij` write the shortest form only, not a fixed
//! number of decimals, so they cannot give these bytes. Samples are
//! formatted on all cores in runs of a fixed size and joined in order.

use super::Report;
use crate::chain::ChainState;
use rayon::prelude::*;
use std::fmt::Write as _;

/// Decimals of every number in `trajectory.csv`.
const DECIMALS: u32 = 12;

/// Samples formatted per parallel task (fixed, so the output does not
/// depend on the thread count; it would not anyway, the runs are joined in
/// order).
const SAMPLES_PER_TASK: usize = 16;

/// Appends `x` with [`DECIMALS`] decimals, the bytes of `format!("{x:.12}")`.
fn push_fixed(out: &mut String, x: f64) {
    const SCALE: u128 = 10u128.pow(DECIMALS);
    if !x.is_finite() || x.abs() >= 1e6 {
        // Out of the exact integer path's range (2^20 · 10^12 · 2^53 would
        // not fit in 128 bits): the standard library's own formatting.
        let _ = write!(out, "{x:.12}");
        return;
    }
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = u128::from(bits & ((1u64 << 52) - 1));
    // x = m · 2^e exactly.
    let (m, e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u128 << 52), biased - 1075)
    };
    let p = m * SCALE; // < 2^53 · 2^40
    let q = if e >= 0 {
        // |x| < 1e6 < 2^20 with m ≥ 2^52 means e ≤ -32: never reached for
        // normal numbers, kept for completeness.
        p << e
    } else {
        let s = e.unsigned_abs();
        if s >= 128 {
            0 // p < 2^93 ≤ 2^(s−1): below a half, rounds to 0
        } else {
            let q = p >> s;
            let rem = p & ((1u128 << s) - 1);
            let half = 1u128 << (s - 1);
            // Round half to even, as the standard library does.
            if rem > half || (rem == half && q & 1 == 1) {
                q + 1
            } else {
                q
            }
        }
    };
    if x.is_sign_negative() {
        out.push('-');
    }
    // Both parts fit 64 bits (q < 1e6 · 1e12 + 1); itoa formats them
    // without the formatting machinery's per-call cost.
    let mut digits = itoa::Buffer::new();
    out.push_str(digits.format((q / SCALE) as u64));
    out.push('.');
    let fraction = digits.format((q % SCALE) as u64);
    for _ in fraction.len()..DECIMALS as usize {
        out.push('0');
    }
    out.push_str(fraction);
}

/// The rows of one sample.
fn push_sample(out: &mut String, st: &ChainState) {
    let t = format!("{}", st.t);
    let mut digits = itoa::Buffer::new();
    for h in 0..st.len() {
        out.push_str(&t);
        out.push(',');
        out.push_str(digits.format(h));
        out.push(',');
        push_fixed(out, st.position[h].x);
        out.push(',');
        push_fixed(out, st.position[h].y);
        out.push(',');
        push_fixed(out, st.speed[h]);
        out.push('\n');
    }
}

/// The tidy trajectory table as bytes: seconds, handle index, metres, m/s,
/// with 12 decimals (at least 10 significant digits for anything above 1 mm).
///
/// No field needs quoting (numbers only), so the rows are written directly.
pub fn trajectory_csv(report: &Report) -> Vec<u8> {
    let runs: Vec<String> = report
        .states
        .par_chunks(SAMPLES_PER_TASK)
        .map(|chunk| {
            let rows: usize = chunk.iter().map(ChainState::len).sum();
            let mut out = String::with_capacity(rows * 56);
            for st in chunk {
                push_sample(&mut out, st);
            }
            out
        })
        .collect();
    let mut bytes = Vec::with_capacity(runs.iter().map(String::len).sum::<usize>() + 24);
    bytes.extend_from_slice(b"t,handle,x,y,speed\n");
    for run in &runs {
        bytes.extend_from_slice(run.as_bytes());
    }
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixed(x: f64) -> String {
        let mut s = String::new();
        push_fixed(&mut s, x);
        s
    }

    /// A small deterministic generator (xorshift), so the test needs no crate.
    fn xorshift(state: &mut u64) -> u64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        *state
    }

    #[test]
    fn fixed_decimals_equal_the_standard_library_on_a_million_values() {
        let mut s = 0x9e37_79b9_7f4a_7c15;
        for i in 0..1_000_000u32 {
            let r = xorshift(&mut s);
            let x = match i % 4 {
                // Uniform in the table's range.
                0 => ((r >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 40.0,
                // Any bit pattern whose value is below 1e6 in size.
                1 => f64::from_bits(r) % 1e6,
                // Near the exact path's limit.
                2 => (1e6 - (r % 1000) as f64 * 1e-7) * if r & 1 == 0 { 1.0 } else { -1.0 },
                // Tiny and subnormal values.
                _ => f64::from_bits(r >> (r % 64)),
            };
            if x.is_nan() {
                continue;
            }
            assert_eq!(fixed(x), format!("{x:.12}"), "x = {x:e} ({:#x})", x.to_bits());
        }
    }

    #[test]
    fn ties_signs_and_the_limits_match_the_standard_library() {
        let cases = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            2f64.powi(-13), // 0.0001220703125: an exact tie at 12 decimals
            3.0 * 2f64.powi(-13),
            -(2f64.powi(-13)),
            2f64.powi(-14),
            2f64.powi(-41),
            0.5e-12,
            -0.5e-12,
            1e-12,
            f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
            999_999.999_999_999_9,
            1e6,
            -1e6,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            8.8,
            5.799_209_365_123,
        ];
        for x in cases {
            assert_eq!(fixed(x), format!("{x:.12}"), "x = {x:e}");
        }
    }
}
