//! Criterion benchmark of the comparison figures on a 10^7-symbol 5-symbol i.i.d. series
//! (seeded Xoshiro256PlusPlus; `y[t] = min(x[t], x[t−1])`): plug-in H, block entropies
//! L = 1..8, AIS k = 3, MI(x; y), TE(x → y) k = 1.
//!
//! `cargo bench -p entrobot-info --bench measures` (set `ENTROBOT_BENCH_N` for another length).

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use entrobot_info as info;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

fn data() -> (Vec<u8>, Vec<u8>) {
    let n: usize = std::env::var("ENTROBOT_BENCH_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000_000);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
    let x: Vec<u8> = (0..n).map(|_| rng.random_range(0..5u8)).collect();
    let mut y = x.clone();
    for t in 1..n {
        y[t] = x[t].min(x[t - 1]);
    }
    (x, y)
}

fn figures(c: &mut Criterion) {
    let (x, y) = data();
    let mut g = c.benchmark_group("figures_1e7");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    g.bench_function("plugin_entropy", |b| {
        b.iter(|| info::measures::entropy(black_box(&x)).unwrap())
    });
    g.bench_function("block_entropies_1_to_8", |b| {
        b.iter(|| info::block_entropies(black_box(&x), 8).unwrap())
    });
    g.bench_function("active_information_k3", |b| {
        b.iter(|| info::active_information(black_box(&x), 3).unwrap())
    });
    g.bench_function("mutual_information_xy", |b| {
        b.iter(|| info::mutual_information(black_box(&x), black_box(&y)).unwrap())
    });
    g.bench_function("transfer_entropy_x_to_y_k1", |b| {
        b.iter(|| info::transfer_entropy(black_box(&x), black_box(&y), 1).unwrap())
    });
    g.finish();
}

criterion_group!(benches, figures);
criterion_main!(benches);
