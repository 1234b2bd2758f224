//! Load test of `benchdragon serve` on loopback: N clients (1, 2, 4, 8)
//! editing question-1-sized scenes at once, each sending its next edit
//! (the pitch nudged by 0.1 mm, as a dragged control does) as soon as the
//! last is answered, for a fixed number of edits. Reports the latency of an
//! edit (request sent → whole drawing read) at p50, p99 and max, and the
//! throughput. Bounded in count (`EDITS` per client) and time (each request
//! times out after 30 s). Goal: p99 under 50 ms with 8 clients.
//!
//! `cargo bench --bench serve_load` (add `-- --quick` for 10 edits a
//! client). The load average at the start is printed, since the figures
//! depend on what else runs on the machine.

use benchdragon::serve::{ServeOptions, Server};
use std::time::{Duration, Instant};

/// The binary's allocator (see `Cargo.toml`), so that the bench times what `serve` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

const EDITS: usize = 40;
const CLIENTS: [usize; 4] = [1, 2, 4, 8];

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

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let edits = if quick { 10 } else { EDITS };
    let scene = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/q1_coil_in.ron");
    let text = std::fs::read_to_string(&scene).expect("scenes/q1_coil_in.ron");
    assert!(
        text.contains("pitch: 0.55"),
        "question 1's pitch is where the bench edits it"
    );
    let server = Server::start(ServeOptions::default()).expect("start the server");
    let url = format!("{}api/run", server.url());
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "serve_load: question 1 edits ({} bytes each), {edits} per client; load average at start: {}",
        text.len(),
        load.trim()
    );
    println!("| clients | edits | p50 (ms) | p99 (ms) | max (ms) | edits/s | CPU per edit (ms) |");
    println!("|---|---|---|---|---|---|---|");
    for &n in &CLIENTS {
        let start = Instant::now();
        let cpu0 = cpu_time();
        let mut all: Vec<Duration> = std::thread::scope(|scope| {
            let handles: Vec<_> = (0..n)
                .map(|c| {
                    let (url, text) = (&url, &text);
                    scope.spawn(move || {
                        let agent: ureq::Agent = ureq::Agent::config_builder()
                            .timeout_global(Some(Duration::from_secs(30)))
                            .build()
                            .into();
                        let client = format!("bench-{c}");
                        (0..edits)
                            .map(|k| {
                                let pitch = 0.55 + 0.0001 * (k + 1) as f64 + 0.00001 * c as f64;
                                let body = text.replacen("pitch: 0.55", &format!("pitch: {pitch:.5}"), 1);
                                let t = Instant::now();
                                let mut resp = agent
                                    .post(url)
                                    .header("x-client", &client)
                                    .send(&body)
                                    .expect("the edit is answered");
                                let bytes = resp
                                    .body_mut()
                                    .with_config()
                                    .limit(64 << 20)
                                    .read_to_vec()
                                    .expect("the drawing");
                                assert!(bytes.starts_with(b"BDR1"), "a drawing");
                                t.elapsed()
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles.into_iter().flat_map(|h| h.join().expect("a client")).collect()
        });
        let wall = start.elapsed();
        let cpu = cpu_time() - cpu0;
        all.sort();
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        println!(
            "| {n} | {} | {:.1} | {:.1} | {:.1} | {:.0} | {:.1} |",
            all.len(),
            ms(percentile(&all, 0.5)),
            ms(percentile(&all, 0.99)),
            ms(*all.last().unwrap()),
            all.len() as f64 / wall.as_secs_f64(),
            ms(cpu) / all.len() as f64
        );
    }
}
