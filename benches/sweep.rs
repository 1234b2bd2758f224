//! Throughput of question 2's pitch sweep on both cores (points per
//! second), written as the `sweep` command writes it: each point streamed
//! to `shard-1-of-1.csv` as it finishes, then `sweep.csv` and `sweep.svg`.
//!
//! The issue asks for 10,000 points; one such run takes minutes (each
//! point is a whole question 2: about 16 ms of CPU), too long for
//! criterion's repeated samples. So criterion times a 200-point grid
//! (throughput in elements/s = points/s) and the 10,000-point figure and its
//! peak memory are measured once with `/usr/bin/time -v` on the binary
//! (command in `docs/cluster.md`, figures in the README).

use benchdragon::scene::parse_set;
use benchdragon::sweep::sweep_to_folder;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::time::Duration;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `sweep` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn q2_sweep(c: &mut Criterion) {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q2_collision.ron");
    let source = std::fs::read_to_string(file).unwrap();
    // 200 pitches from 0.41 m to 0.609 m: contacts early and late.
    let sets = [parse_set("path.pitch=0.41:0.6095:0.001").unwrap()];
    let tmp = tempfile::tempdir().unwrap();
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    g.throughput(Throughput::Elements(200));
    g.bench_function("q2_pitch_200_points_streamed", |b| {
        b.iter(|| sweep_to_folder(&source, file, &sets, &tmp.path().join("q2-sweep"), None, false, &|_| ()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, q2_sweep);
criterion_main!(benches);
