//! Timing of the turnaround designer (issue 16) on question 4's set-up with
//! its defaults: a 4 × 4 starting grid, Nelder–Mead, the polish, the probes
//! and a 7-point front, every design checked for followability and
//! collisions and timed by the fastest passage. Goal: under 60 s on the
//! project's 2-core machine.

use benchdragon::dragon::DragonSpec;
use benchdragon::studies::{turnaround_design, TurnaroundDesignOptions};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;

/// The binary's allocator (see `Cargo.toml`), so that the bench times what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn designer(c: &mut Criterion) {
    let dragon = DragonSpec::contest();
    let mut g = c.benchmark_group("turnaround_design");
    // Criterion's fewest samples; one run is tens of seconds.
    g.sample_size(10).measurement_time(Duration::from_secs(60));
    g.bench_function("designer_q4_defaults", |b| {
        b.iter(|| {
            turnaround_design(&dragon, &TurnaroundDesignOptions::default())
                .unwrap()
                .evaluations
        })
    });
    g.finish();
}

criterion_group!(benches, designer);
criterion_main!(benches);
