//! Where an edit's time went, sent with its drawing as a standard
//! `Server-Timing` header (`wait;dur=…, parse;dur=…, model;dur=…,
//! draw;dur=…`, milliseconds) so the load bench (and a browser's network
//! panel) can split an edit's latency into the run queue's wait, the scene
//! parse, the analytic run and the drawing; what the client measures beyond
//! their sum is HTTP, the body's transfer and the scheduling of the
//! server's async threads. The drawing's bytes do not change.

use std::time::Duration;

/// The phases of one answered edit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EditTiming {
    /// From the handler asking the run queue for a permit to the run
    /// starting on its thread (the queue's wait and the thread hand-off).
    pub wait: Duration,
    /// Parsing the scene text.
    pub parse: Duration,
    /// The analytic run (`run_analytic_unsearched`: no table contact search).
    pub model: Duration,
    /// The drawing: clearance, path, speed ratios and packing (`drawing.rs`).
    pub draw: Duration,
}

impl EditTiming {
    /// The `Server-Timing` header's value.
    pub fn header_value(&self) -> String {
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        format!(
            "wait;dur={:.3}, parse;dur={:.3}, model;dur={:.3}, draw;dur={:.3}",
            ms(self.wait),
            ms(self.parse),
            ms(self.model),
            ms(self.draw)
        )
    }

    /// Reads a header written by [`EditTiming::header_value`]; `None` if a
    /// phase is missing or not a number.
    pub fn parse_header(value: &str) -> Option<Self> {
        let mut t = Self::default();
        let mut seen = 0;
        for part in value.split(',') {
            let (name, dur) = part.trim().split_once(";dur=")?;
            let d = Duration::from_secs_f64(dur.trim().parse::<f64>().ok()?.max(0.0) / 1e3);
            match name {
                "wait" => t.wait = d,
                "parse" => t.parse = d,
                "model" => t.model = d,
                "draw" => t.draw = d,
                _ => continue,
            }
            seen += 1;
        }
        (seen == 4).then_some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_reads_back() {
        let t = EditTiming {
            wait: Duration::from_micros(1500),
            parse: Duration::from_micros(200),
            model: Duration::from_micros(7250),
            draw: Duration::from_micros(1125),
        };
        let back = EditTiming::parse_header(&t.header_value()).unwrap();
        for (a, b) in [
            (t.wait, back.wait),
            (t.parse, back.parse),
            (t.model, back.model),
            (t.draw, back.draw),
        ] {
            assert!(a.abs_diff(b) <= Duration::from_nanos(500), "{a:?} {b:?}");
        }
        assert_eq!(EditTiming::parse_header("wait;dur=1"), None);
    }
}
