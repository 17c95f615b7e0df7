//! Criterion benchmarks of the frozen-policy evaluation loop (the scalar kernel and the lane
//! kernel on each instruction set this CPU has) and of a learning trial of 10^6 moves per
//! learner (the loops `entrobot bench` times), and of a whole default reproduction.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use entrobot_lab::ExperimentConfig;
use entrobot_lab::bench::{evaluation_loop, lanes_evaluation_loop, learning_loop};
use entrobot_lab::experiment::{learning_trial, reproduce};
use entrobot_sim::lanes::Isa;
use entrobot_sim::{LearnerKind, LearnerParams, Policy};

fn evaluation(c: &mut Criterion) {
    let config = ExperimentConfig::default();
    let learned = learning_trial(&config, 0).history.last().policy.clone();
    let moves = 1_000_000;
    let mut g = c.benchmark_group("evaluation_loop");
    g.throughput(Throughput::Elements(moves));
    g.bench_function("random_policy", |b| {
        b.iter(|| evaluation_loop(&config, &Policy::random(16), moves))
    });
    g.bench_function("learned_policy", |b| {
        b.iter(|| evaluation_loop(&config, &learned, moves))
    });
    for isa in [Isa::Avx512, Isa::Avx2, Isa::Baseline] {
        if !isa.available() {
            continue;
        }
        g.bench_function(format!("lanes_{}_random_policy", isa.name()), |b| {
            b.iter(|| lanes_evaluation_loop(&config, isa, &Policy::random(16), moves))
        });
        g.bench_function(format!("lanes_{}_learned_policy", isa.name()), |b| {
            b.iter(|| lanes_evaluation_loop(&config, isa, &learned, moves))
        });
    }
    g.finish();
}

fn learning(c: &mut Criterion) {
    let moves = 1_000_000;
    let mut g = c.benchmark_group("learning_trial");
    g.throughput(Throughput::Elements(moves));
    for kind in LearnerKind::ALL {
        let config = ExperimentConfig {
            learner: LearnerParams::of_kind(kind),
            ..ExperimentConfig::default()
        };
        g.bench_function(kind.name(), |b| b.iter(|| learning_loop(&config, moves, 0)));
    }
    g.finish();
}

fn whole_reproduction(c: &mut Criterion) {
    let config = ExperimentConfig::default();
    c.bench_function("reproduce_default", |b| b.iter(|| reproduce(&config, 0)));
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = evaluation, learning, whole_reproduction
}
criterion_main!(benches);
