//! `trajectory.csv`: one row per sample and handle, `t,handle,x,y,speed`.
//!
//! Numbers are written with 12 decimals, exactly as `format!("{:.12}", x)`
//! writes them (the determinism hash holds these bytes), but about six times
//! faster: a double `m·2^e` below 1e6 in size is scaled by 10^12 in 128-bit
//! integers, exactly, and rounded half to even as the standard library
//! rounds; the rounded number fits 64 bits, whose divisions by constants
//! are multiplications, and its twelve decimals are written two digits at a
//! time into bytes (no UTF-8 check). `ryu` and `zmij` write the shortest
//! form only, not a fixed number of decimals, so they cannot give these
//! bytes. Samples are formatted on all cores in runs of a fixed size and
//! joined in order.

use super::Report;
use crate::chain::ChainState;
use rayon::prelude::*;
use std::io::Write as _;

/// Decimals of every number in `trajectory.csv`.
const DECIMALS: u32 = 12;

/// Samples formatted per parallel task (fixed, so the output does not
/// depend on the thread count; it would not anyway, the runs are joined in
/// order).
const SAMPLES_PER_TASK: usize = 16;

/// Appends `x` with [`DECIMALS`] decimals, the bytes of `format!("{x:.12}")`.
fn push_fixed(out: &mut Vec<u8>, x: f64) {
    const SCALE: u128 = 10u128.pow(DECIMALS);
    if !x.is_finite() || x.abs() >= 1e6 {
        // Out of the exact integer path's range (2^20 · 10^12 · 2^53 would
        // not fit in 128 bits): the standard library's own formatting.
        // Writing into a Vec cannot fail.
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
    // q < 10^6 · 10^12 + 1 < 2^60: the rest is 64-bit arithmetic, whose
    // divisions by constants compile to multiplications.
    let q = q as u64;
    let scale = SCALE as u64;
    if x.is_sign_negative() {
        out.push(b'-');
    }
    let mut digits = itoa::Buffer::new();
    out.extend_from_slice(digits.format(q / scale).as_bytes());
    out.push(b'.');
    let fraction = q % scale;
    let mut buf = [0u8; DECIMALS as usize];
    let (high, low) = buf.split_at_mut(DECIMALS as usize / 2);
    six_digits(high, (fraction / 1_000_000) as u32);
    six_digits(low, (fraction % 1_000_000) as u32);
    out.extend_from_slice(&buf);
}

/// The two-digit pairs 00..99, for writing digits two at a time.
const PAIRS: &[u8; 200] = b"\
    0001020304050607080910111213141516171819\
    2021222324252627282930313233343536373839\
    4041424344454647484950515253545556575859\
    6061626364656667686970717273747576777879\
    8081828384858687888990919293949596979899";

/// Writes `n < 10^6` as exactly six digits, zero-padded, into `out`.
fn six_digits(out: &mut [u8], n: u32) {
    debug_assert!(n < 1_000_000 && out.len() == 6);
    let pairs = [n / 10_000, n / 100 % 100, n % 100];
    for (slot, p) in out.chunks_exact_mut(2).zip(pairs) {
        let i = 2 * p as usize;
        slot.copy_from_slice(&PAIRS[i..i + 2]);
    }
}

/// The rows of one sample.
fn push_sample(out: &mut Vec<u8>, st: &ChainState) {
    let t = format!("{},", st.t);
    let mut digits = itoa::Buffer::new();
    for h in 0..st.len() {
        out.extend_from_slice(t.as_bytes());
        out.extend_from_slice(digits.format(h).as_bytes());
        out.push(b',');
        push_fixed(out, st.position[h].x);
        out.push(b',');
        push_fixed(out, st.position[h].y);
        out.push(b',');
        push_fixed(out, st.speed[h]);
        out.push(b'\n');
    }
}

/// The tidy trajectory table as bytes: seconds, handle index, metres, m/s,
/// with 12 decimals (at least 10 significant digits for anything above 1 mm).
///
/// No field needs quoting (numbers only), so the rows are written directly.
pub fn trajectory_csv(report: &Report) -> Vec<u8> {
    let runs: Vec<Vec<u8>> = report
        .states
        .par_chunks(SAMPLES_PER_TASK)
        .map(|chunk| {
            let rows: usize = chunk.iter().map(ChainState::len).sum();
            let mut out = Vec::with_capacity(rows * 56);
            for st in chunk {
                push_sample(&mut out, st);
            }
            out
        })
        .collect();
    let mut bytes = Vec::with_capacity(runs.iter().map(Vec::len).sum::<usize>() + 24);
    bytes.extend_from_slice(b"t,handle,x,y,speed\n");
    for run in &runs {
        bytes.extend_from_slice(run);
    }
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixed(x: f64) -> String {
        let mut s = Vec::new();
        push_fixed(&mut s, x);
        String::from_utf8(s).expect("ASCII")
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
