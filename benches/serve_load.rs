//! Load test of `benchdragon serve` on loopback: N clients (1, 2, 4, 8)
//! editing question-1-sized scenes at once (the pitch nudged by 0.1 mm, as
//! a dragged control does), in two modes:
//!
//! - **paced** (what the page does, and what the 50 ms goal is judged on):
//!   each client types continuously, and its page sends the scene once per
//!   debounce interval at most: one edit every 150 ms (`DEBOUNCE_MS` in
//!   `src/serve/assets/app.js`) plus a jitter of 0–50 ms, each client
//!   starting at a random phase. As on the page, an edit is sent on time
//!   even if the last is still running, and the server cancels the older
//!   run (`superseded`, counted apart; only answered edits have a latency).
//! - **closed loop** (saturation): each client sends its next edit as soon
//!   as the last is answered, with no pause, so 8 clients keep both cores
//!   busy and each edit waits behind the others: the worst case, which no
//!   typist produces.
//!
//! Reports the latency of an answered edit (request sent → whole drawing
//! read) at p50, p99 and max, the edits answered a second, and the CPU per
//! edit (of this process, which runs the server). Bounded in count (`EDITS`
//! per client) and time (each request times out after 30 s).
//!
//! Each answered edit's latency is also split by the server's
//! `Server-Timing` header (`src/serve/edit_timing.rs`) into the run
//! queue's wait, the parse, the model run, the drawing, and the rest (HTTP,
//! the body's transfer, thread hand-offs: the client's latency less the
//! server's phases), at p50 and p99 and averaged over the slowest 5 %.
//!
//! Beside each row, the CPU that other processes took during it (cores,
//! from `/proc/stat` less this process): a run beside a build is not a
//! measure of the server.
//!
//! `cargo bench --bench serve_load` runs both modes with 1, 2, 4 and 8
//! clients; options after `--`: `--quick` (10 edits a client),
//! `--clients N` (only N clients), `--mode paced|closed` (one mode),
//! `--runs N` (the server's run slots, `ServeLimits::runs`, instead of one
//! per core), `--help`. The load average at the start is printed, since the figures
//! depend on what else runs on the machine.

use benchdragon::serve::{EditTiming, ServeOptions, Server};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The binary's allocator (see `Cargo.toml`), so that the bench times what `serve` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

const EDITS: usize = 40;
/// Edits per client before the timed rows, not counted (see `main`).
const WARMUP_EDITS: usize = 5;
const CLIENTS: [usize; 4] = [1, 2, 4, 8];
/// The page's debounce (ms), `DEBOUNCE_MS` in `src/serve/assets/app.js`.
const DEBOUNCE_MS: u64 = 150;
/// Most extra time (ms) between a paced client's edits.
const JITTER_MS: u64 = 50;

fn percentile(sorted: &[Duration], p: f64) -> Duration {
    let i = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[i]
}

/// CPU time (user + system) of this process so far: the server runs in it,
/// so this is the edits' cost, less distorted by other jobs than wall time.
fn cpu_time() -> Duration {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let fields: Vec<&str> = stat.rsplit(')').next().unwrap_or("").split_whitespace().collect();
    let ticks: u64 = fields
        .get(11..13)
        .map_or(0, |f| f.iter().filter_map(|x| x.parse::<u64>().ok()).sum());
    // Linux reports in clock ticks of 1/100 s.
    Duration::from_millis(ticks * 10)
}

/// Busy CPU time of the whole machine so far (all processes, from the
/// first line of `/proc/stat`, in clock ticks of 1/100 s): less this
/// process's [`cpu_time`], what other jobs took during a run.
fn machine_busy() -> Duration {
    let stat = std::fs::read_to_string("/proc/stat").unwrap_or_default();
    let ticks: Vec<u64> = stat
        .lines()
        .next()
        .unwrap_or("")
        .split_whitespace()
        .skip(1)
        .filter_map(|x| x.parse().ok())
        .collect();
    // user nice system idle iowait irq softirq steal: all but idle and iowait.
    let busy: u64 = ticks
        .iter()
        .take(8)
        .enumerate()
        .filter(|(i, _)| *i != 3 && *i != 4)
        .map(|(_, t)| t)
        .sum();
    Duration::from_millis(busy * 10)
}

/// A small deterministic generator (SplitMix64) for the jitter and phases.
struct Jitter(u64);

impl Jitter {
    fn next_ms(&mut self, below: u64) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) % below.max(1)
    }
}

/// One edit's outcome.
enum Outcome {
    /// Answered with a drawing after this long, its phases as the server
    /// timed them.
    Drawn(Duration, EditTiming),
    /// Cancelled by the same client's newer edit: skipped in the queue
    /// (`superseded`) or stopped while it ran (`cancelled`).
    Superseded,
    /// Refused at once because the run queue was full (`busy`): the server
    /// is swamped, by this bench or by other jobs on the machine.
    Busy,
}

/// Sends edit `k` of client `c` and waits for the whole answer.
fn edit(agent: &ureq::Agent, url: &str, text: &str, c: usize, k: usize) -> Outcome {
    let pitch = 0.55 + 0.0001 * (k + 1) as f64 + 0.00001 * c as f64;
    let body = text.replacen("pitch: 0.55", &format!("pitch: {pitch:.5}"), 1);
    let t = Instant::now();
    let mut resp = agent
        .post(url)
        .header("x-client", &format!("bench-{c}"))
        .send(&body)
        .expect("the edit is answered");
    let timing = resp
        .headers()
        .get("server-timing")
        .and_then(|v| v.to_str().ok())
        .and_then(EditTiming::parse_header);
    let bytes = resp
        .body_mut()
        .with_config()
        .limit(64 << 20)
        .read_to_vec()
        .expect("the answer's body");
    if bytes.starts_with(b"BDR1") {
        let elapsed = t.elapsed();
        return Outcome::Drawn(elapsed, timing.expect("a drawing carries its Server-Timing header"));
    }
    let text = String::from_utf8_lossy(&bytes);
    if text.contains("\"busy\"") {
        return Outcome::Busy;
    }
    assert!(
        text.contains("\"superseded\"") || text.contains("\"cancelled\""),
        "a drawing, a superseded (or cancelled) or a busy edit, got {text}"
    );
    Outcome::Superseded
}

fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .timeout_global(Some(Duration::from_secs(30)))
        .http_status_as_error(false)
        .build()
        .into()
}

/// Each of `n` clients sends its next edit as soon as the last is answered.
fn closed_loop(url: &str, text: &str, n: usize, edits: usize) -> Vec<Outcome> {
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..n)
            .map(|c| {
                scope.spawn(move || {
                    let agent = agent();
                    (0..edits).map(|k| edit(&agent, url, text, c, k)).collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().expect("a client")).collect()
    })
}

/// Each of `n` clients sends an edit every debounce interval plus jitter,
/// whether or not the last one was answered (as the page does).
fn paced(url: &str, text: &str, n: usize, edits: usize) -> Vec<Outcome> {
    let outcomes = Mutex::new(Vec::with_capacity(n * edits));
    std::thread::scope(|scope| {
        for c in 0..n {
            let outcomes = &outcomes;
            scope.spawn(move || {
                let mut jitter = Jitter(0x5EED + c as u64);
                let agent = agent();
                let mut next = Instant::now() + Duration::from_millis(jitter.next_ms(DEBOUNCE_MS));
                std::thread::scope(|inner| {
                    for k in 0..edits {
                        std::thread::sleep(next.saturating_duration_since(Instant::now()));
                        let agent = agent.clone();
                        inner.spawn(move || {
                            let o = edit(&agent, url, text, c, k);
                            outcomes.lock().expect("outcomes").push(o);
                        });
                        next += Duration::from_millis(DEBOUNCE_MS + jitter.next_ms(JITTER_MS + 1));
                    }
                });
            });
        }
    });
    outcomes.into_inner().expect("outcomes")
}

fn report(
    n: usize,
    outcomes: &[Outcome],
    wall: Duration,
    cpu: Duration,
    others: Duration,
) -> Vec<(Duration, EditTiming)> {
    let mut timed: Vec<(Duration, EditTiming)> = outcomes
        .iter()
        .filter_map(|o| match o {
            Outcome::Drawn(d, t) => Some((*d, *t)),
            Outcome::Superseded | Outcome::Busy => None,
        })
        .collect();
    timed.sort_by_key(|(d, _)| *d);
    let drawn: Vec<Duration> = timed.iter().map(|(d, _)| *d).collect();
    let busy = outcomes.iter().filter(|o| matches!(o, Outcome::Busy)).count();
    let superseded = outcomes.len() - drawn.len() - busy;
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!(
        "| {n} | {} | {superseded} | {busy} | {:.1} | {:.1} | {:.1} | {:.0} | {:.1} | {:.2} |",
        drawn.len(),
        ms(percentile(&drawn, 0.5)),
        ms(percentile(&drawn, 0.99)),
        ms(*drawn.last().expect("at least one edit answered")),
        drawn.len() as f64 / wall.as_secs_f64(),
        ms(cpu) / outcomes.len() as f64,
        others.as_secs_f64() / wall.as_secs_f64()
    );
    timed
}

/// The phases of the answered edits (sorted by latency): p50 and p99 of
/// each, and their means over the slowest 5 %.
fn breakdown(n: usize, timed: &[(Duration, EditTiming)]) {
    /// One column: an edit's latency or one of its phases.
    type Phase = fn(&(Duration, EditTiming)) -> Duration;
    let phases: [Phase; 6] = [
        |(d, _)| *d,
        |(_, t)| t.wait,
        |(_, t)| t.parse,
        |(_, t)| t.model,
        |(_, t)| t.draw,
        |(d, t)| d.saturating_sub(t.wait + t.parse + t.model + t.draw),
    ];
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let slow = &timed[timed.len() - timed.len().div_ceil(20)..];
    let cells: Vec<String> = phases
        .iter()
        .map(|f| {
            let mut v: Vec<Duration> = timed.iter().map(f).collect();
            v.sort();
            let mean = slow.iter().map(f).sum::<Duration>() / slow.len() as u32;
            format!(
                "{:.1} / {:.1} / {:.1}",
                ms(percentile(&v, 0.5)),
                ms(percentile(&v, 0.99)),
                ms(mean)
            )
        })
        .collect();
    println!("| {n} | {} |", cells.join(" | "));
}

/// The value after `--name`, if given.
fn option(name: &str) -> Option<String> {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

fn main() {
    if std::env::args().any(|a| a == "--help" || a == "-h") {
        println!(
            "serve_load [--quick] [--clients N] [--mode paced|closed] [--runs N]: see the header of benches/serve_load.rs"
        );
        return;
    }
    let quick = std::env::args().any(|a| a == "--quick");
    let edits = if quick { 10 } else { EDITS };
    let clients: Vec<usize> = match option("--clients") {
        Some(n) => vec![n.parse().expect("--clients takes a number of clients")],
        None => CLIENTS.to_vec(),
    };
    let only = option("--mode");
    assert!(
        only.as_deref().is_none_or(|m| m == "paced" || m == "closed"),
        "--mode is paced or closed"
    );
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/q1_coil_in.ron");
    let text = std::fs::read_to_string(&scene).expect("scenes/q1_coil_in.ron");
    assert!(
        text.contains("pitch: 0.55"),
        "question 1's pitch is where the bench edits it"
    );
    let mut options = ServeOptions::default();
    if let Some(r) = option("--runs") {
        options.limits.runs = r.parse().expect("--runs takes a number of run slots");
    }
    let server = Server::start(options).expect("start the server");
    let url = format!("{}api/run", server.url());
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "serve_load: question 1 edits ({} bytes each), {edits} per client; load average at start: {}",
        text.len(),
        load.trim()
    );
    // Warm-up, not counted: a fresh server's first edits are its run
    // threads' and heaps' first use. Without it, the first run after the
    // machine had idled a few seconds had its p99 at 51-59 ms, and the runs
    // straight after it 24-35 ms; with it, runs after the same pauses stayed
    // at 26-38 ms (8 paced clients, idle machine, 22 December 2026). A
    // server left running serves warm; the rows below measure that.
    let warm_clients = clients.iter().copied().max().unwrap_or(1);
    let _ = paced(&url, &text, warm_clients, WARMUP_EDITS);
    type Mode = fn(&str, &str, usize, usize) -> Vec<Outcome>;
    let modes: [(&str, &str, Mode); 2] = [
        (
            "paced",
            "paced: one edit per client every 150-200 ms, as the page sends them (the goal's measure)",
            paced,
        ),
        (
            "closed",
            "closed loop: each client's next edit as soon as the last is answered (saturation)",
            closed_loop,
        ),
    ];
    for (name, title, mode) in modes {
        if only.as_deref().is_some_and(|m| m != name) {
            continue;
        }
        println!("\n{title}\n");
        println!(
            "| clients | answered | superseded | busy | p50 (ms) | p99 (ms) | max (ms) | answered/s | CPU per edit (ms) | other jobs' CPU (cores) |"
        );
        println!("|---|---|---|---|---|---|---|---|---|---|");
        let mut timed = Vec::new();
        for &n in &clients {
            let start = Instant::now();
            let (cpu0, busy0) = (cpu_time(), machine_busy());
            let outcomes = mode(&url, &text, n, edits);
            let cpu = cpu_time() - cpu0;
            let others = (machine_busy() - busy0).saturating_sub(cpu);
            timed.push((n, report(n, &outcomes, start.elapsed(), cpu, others)));
        }
        println!("\nwhere the answered edits' time went (ms): p50 / p99 / mean of the slowest 5 %; rest = latency less the server's phases\n");
        println!("| clients | latency | queue wait | parse | model | draw | rest (HTTP, hand-offs) |");
        println!("|---|---|---|---|---|---|---|");
        for (n, t) in &timed {
            breakdown(*n, t);
        }
    }
}
