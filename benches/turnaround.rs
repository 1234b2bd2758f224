//! Timings of the studies of questions 3–5: the minimum pitch (target
//! under 0.5 s), the question-4 table of 201 instants (target under 10 ms)
//! and the S-curve length table, and the largest head speed (target under
//! 0.2 s).

use benchdragon::dragon::DragonSpec;
use benchdragon::path::{SCurve, TurnaroundSpec};
use benchdragon::studies::{
    max_head_speed, min_pitch, q4_trajectory, shortening_study, MinPitchOptions, ShorteningOptions, SpeedLimitOptions,
};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn studies(c: &mut Criterion) {
    let dragon = DragonSpec::contest();
    let mut g = c.benchmark_group("turnaround");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("q3_min_pitch", |b| {
        b.iter(|| min_pitch(&dragon, &MinPitchOptions::default()).unwrap().min_pitch)
    });
    g.bench_function("q4_table_201_instants", |b| {
        b.iter(|| {
            q4_trajectory(&dragon, TurnaroundSpec::default(), 1.0, (-100.0, 100.0, 1.0))
                .unwrap()
                .states
                .len()
        })
    });
    let lengths_only = ShorteningOptions {
        check_collisions: false,
        ..ShorteningOptions::default()
    };
    g.bench_function("q4_length_table", |b| {
        b.iter(|| shortening_study(&dragon, black_box(&lengths_only)).unwrap().rows.len())
    });
    let sc = SCurve::design(TurnaroundSpec::default()).unwrap();
    let path = sc.path().unwrap();
    g.bench_function("q5_max_head_speed", |b| {
        b.iter(|| {
            max_head_speed(&path, sc.length(), &dragon, &SpeedLimitOptions::default())
                .unwrap()
                .max_head_speed
        })
    });
    g.finish();
}

criterion_group!(benches, studies);
criterion_main!(benches);
