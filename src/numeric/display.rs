//! Numbers in messages, printed readably: `{}` of an f64 writes every
//! digit (1e300 as 301 characters, 5e-324 as 326), so messages print
//! numbers through [`readable`], and the binary passes every error through
//! [`readable_numbers`] as a last step, so that no message, wherever it was
//! formatted, shows a number hundreds of digits long.

use std::fmt;

/// `x` as `{}` prints it where that is short (1e-4 ≤ |x| < 1e16, or 0),
/// else in exponent form (`1e300`, `5e-324`). Both forms round-trip.
pub fn readable(x: f64) -> impl fmt::Display {
    Readable(x)
}

struct Readable(f64);

impl fmt::Display for Readable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e16).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// Longest run of digits left as it is: u64's 20 digits. A longer run can
/// only be an f64 printed with `{}`.
const MAX_PLAIN_DIGITS: usize = 20;

/// `text` with every decimal number of more than 20 digits (`1000…0`,
/// `0.000…05`) rewritten in exponent form.
pub fn readable_numbers(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        if !bytes[i].is_ascii_digit() || (i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'.')) {
            let c = text[i..].chars().next().unwrap_or_default();
            out.push(c);
            i += c.len_utf8().max(1);
            continue;
        }
        // A number: digits, optionally `.` and digits.
        let start = i;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
        }
        if i + 1 < bytes.len() && bytes[i] == b'.' && bytes[i + 1].is_ascii_digit() {
            i += 1;
            while i < bytes.len() && bytes[i].is_ascii_digit() {
                i += 1;
            }
        }
        let token = &text[start..i];
        let digits = token.bytes().filter(u8::is_ascii_digit).count();
        match token.parse::<f64>() {
            Ok(x) if digits > MAX_PLAIN_DIGITS => out.push_str(&format!("{x:e}")),
            _ => out.push_str(token),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_numbers_are_shortened_and_others_kept() {
        let big = format!("{}", 1e300);
        let tiny = format!("{}", -5e-324);
        let text = format!("pitch {big} m, step {tiny} s, count 18446744073709551615, 0.55 m, board9, v1.2");
        assert_eq!(
            readable_numbers(&text),
            "pitch 1e300 m, step -5e-324 s, count 18446744073709551615, 0.55 m, board9, v1.2"
        );
        assert_eq!(readable(1e300).to_string(), "1e300");
        assert_eq!(readable(0.55).to_string(), "0.55");
        assert_eq!(readable(5e-324).to_string(), "5e-324");
        assert_eq!(readable(f64::NAN).to_string(), "NaN");
    }
}
