//! Fuzzing of the parsers users feed the lab (issue 13, "A fuzz target"), on stable Rust with
//! proptest: configuration TOML (`Sources` → `Validated`), sweep plans, `analyze`'s CSV/TSV,
//! `records.jsonl`, the `--ladder` and `--shard` flags, estimator names, and the results
//! readers (`ReproduceDir::read` and a study's typed readers, given mutated valid result
//! files: byte flips, truncations, inserted and deleted fields and lines). Every input must be refused with a
//! clean one-line error or accepted with finite results: never a panic or an abort.
//!
//! `cargo test` runs a bounded number of cases per target (seconds), the same inputs every
//! time. A longer run sets the case count per target with `ENTROBOT_FUZZ_CASES` (new inputs
//! each run; `ENTROBOT_FUZZ_SEED=N` repeats one):
//!
//! ```text
//! ENTROBOT_FUZZ_CASES=20000 cargo test --release -p entrobot-lab --test fuzz_parsers
//! ```
//!
//! A crash found here becomes a named regression test at the end of this file.

use std::path::Path;
use std::sync::OnceLock;
use std::sync::atomic::AtomicBool;

use entrobot_fuzz_support::{Edit, cases};
use entrobot_lab::analysis::{AnalysisOptions, analyze_bytes, parse_estimator};
use entrobot_lab::config::{Origin, Sources};
use entrobot_lab::effects::parse_ladder;
use entrobot_lab::experiment::reproduce;
use entrobot_lab::results::reproduce::{ReproduceRows, write_reproduction};
use entrobot_lab::results::study as files;
use entrobot_lab::results::{Invocation, ReproduceDir};
use entrobot_lab::study::{self, Job, RecordsReader, RunOptions, Shard, parse_plan};
use entrobot_lab::{ConfigError, ExperimentConfig};
use proptest::prelude::*;

/// Fragments inserted by [`mutate`]: separators, quotes, extreme and non-finite numbers,
/// control characters, non-ASCII text.
const FRAGMENTS: &[&str] = &[
    ",",
    "\n",
    "\r\n",
    "\t",
    "\"",
    "'",
    "=",
    "[",
    "]",
    "{",
    "}",
    ":",
    ".",
    "-",
    "+",
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e309",
    "5e-324",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "18446744073709551615",
    "18446744073709551616",
    "99999999999999999999999",
    "4294967296",
    "-0",
    "0x10",
    "true",
    "null",
    "\u{0}",
    "\u{1b}[31m",
    "é",
    "\u{feff}",
    ",,",
    "a,b",
    "\n\n",
    "#",
    "x",
    "  ",
];

/// One to four edits inserting [`FRAGMENTS`].
fn edits() -> impl Strategy<Value = Vec<Edit>> {
    entrobot_fuzz_support::edits(FRAGMENTS.len(), 4)
}

/// `bytes` with `edits` applied, inserting [`FRAGMENTS`].
fn mutate(bytes: &[u8], edits: &[Edit]) -> Vec<u8> {
    entrobot_fuzz_support::mutate(bytes, edits, FRAGMENTS)
}

/// An error says what is wrong. (A message may quote user input holding a newline or a
/// control character, such as a CSV header's quoted field: the command line prints every
/// error as one line with control characters escaped, so only emptiness is refused here.)
fn one_line(message: &str) {
    assert!(!message.trim().is_empty(), "an empty error message");
}

// ---------------------------------------------------------------------------------------------
// Configuration TOML: Sources → Validated.

/// Every key of a configuration (dotted), from the defaults.
fn config_keys() -> &'static [String] {
    static KEYS: OnceLock<Vec<String>> = OnceLock::new();
    KEYS.get_or_init(|| {
        let v = toml::Value::try_from(ExperimentConfig::default()).unwrap();
        let mut out = Vec::new();
        fn walk(prefix: &str, v: &toml::Value, out: &mut Vec<String>) {
            match v {
                toml::Value::Table(t) => {
                    for (k, v) in t {
                        let key = if prefix.is_empty() {
                            k.clone()
                        } else {
                            format!("{prefix}.{k}")
                        };
                        walk(&key, v, out);
                    }
                }
                _ => out.push(prefix.to_string()),
            }
        }
        walk("", &v, &mut out);
        // Optional keys left out of the defaults' serialisation.
        for k in ["world.start_x", "world.start_y"] {
            if !out.iter().any(|o| o == k) {
                out.push(k.to_string());
            }
        }
        out
    })
}

/// TOML values for [`config_keys`]: extremes, non-finite numbers, wrong types.
const VALUES: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "3",
    "0.5",
    "0.0",
    "-0.0",
    "1e-12",
    "1e308",
    "-1e308",
    "5e-324",
    "nan",
    "inf",
    "-inf",
    "9223372036854775807",
    "1000000000",
    "12.0",
    "100.0",
    "0.24",
    "0.25",
    "\"x\"",
    "\"paper\"",
    "\"first\"",
    "\"both\"",
    "\"checkpoints\"",
    "\"q\"",
    "true",
    "[1, 2]",
    "{ a = 1 }",
];

/// The shipped configuration files and the commented defaults: valid seeds to mutate.
fn config_seeds() -> Vec<String> {
    let d = ExperimentConfig::default().validate().unwrap();
    vec![
        d.to_commented_toml(),
        include_str!("../../../examples/learners-base.toml").to_string(),
        "seed = 3\n[world]\nturn_noise_max = 0.24\n[evaluation]\nruns = 2\nmoves = 20\n".into(),
    ]
}

/// Validates `text` as `--config` does; an accepted configuration must read back from its
/// own commented TOML and run (shortened) to finite results.
fn check_config_text(text: &str) {
    let mut sources = Sources::new();
    let validated = match sources
        .text(text, Origin::File("fuzz.toml".into()))
        .and_then(|s| s.validate())
    {
        Ok(v) => v,
        Err(e) => return one_line(&e.to_string()),
    };
    let back = Sources::new()
        .text(
            &validated.to_commented_toml(),
            Origin::File("again.toml".into()),
        )
        .and_then(|s| s.validate())
        .unwrap_or_else(|e| panic!("an accepted configuration does not read back: {e}\n{text}"));
    assert_eq!(back.config(), validated.config(), "{text}");
    run_shortened(validated.into_config(), text);
}

/// Runs `config` with its sizes cut down (the world and learner as given) and checks every
/// number of the result is finite.
fn run_shortened(mut config: ExperimentConfig, what: &str) {
    config.learning.moves = config.learning.moves.min(120);
    config.evaluation.runs = config.evaluation.runs.min(2);
    config.evaluation.moves = config.evaluation.moves.min(40);
    let Ok(config) = config.validate() else {
        return; // the sizes cut down clash with another key: nothing to run
    };
    let rep = reproduce(config.config(), 0);
    // What the writer writes, its reader reads back (the report's rules are the writer's).
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("r");
    write_reproduction(&dir, &rep, invocation())
        .unwrap_or_else(|e| panic!("an accepted configuration cannot be written: {e}\n{what}"));
    ReproduceDir::read(&dir)
        .unwrap_or_else(|e| panic!("a fresh result is refused by its reader: {e}\n{what}"));
    let rows = ReproduceRows::of(
        &rep,
        Invocation {
            command_line: vec![],
            wall_time_s: 0.0,
        },
    );
    for m in rows.learning.iter().chain(&rows.trajectories) {
        assert!(
            [m.x, m.y, m.heading, m.reward]
                .iter()
                .all(|v| v.is_finite()),
            "a move that is not finite: {m:?}\n{what}"
        );
    }
    for r in &rows.runs {
        assert!(
            r.measures.iter().chain(&r.sequences).all(|v| v.is_finite()),
            "a run that is not finite: {r:?}\n{what}"
        );
    }
}

fn key_values() -> impl Strategy<Value = String> {
    let n = config_keys().len();
    prop::collection::vec((0..n, 0..VALUES.len()), 1..4).prop_map(|kv| {
        kv.into_iter()
            .map(|(k, v)| format!("{} = {}\n", config_keys()[k], VALUES[v]))
            .collect::<String>()
    })
}

proptest! {
    #![proptest_config(cases(64))]

    #[test]
    fn configuration_keys_set_to_extremes_are_refused_or_run_finite(text in key_values()) {
        // Dotted keys at the top level: one key may appear twice (a TOML error).
        check_config_text(&text);
    }

    #[test]
    fn mutated_configuration_files_are_refused_cleanly(seed in 0..3usize, e in edits()) {
        let seeds = config_seeds();
        let text = String::from_utf8_lossy(&mutate(seeds[seed].as_bytes(), &e)).into_owned();
        check_config_text(&text);
    }
}

// ---------------------------------------------------------------------------------------------
// Sweep plans.

fn plan_seeds() -> Vec<&'static str> {
    vec![
        include_str!("../../../examples/noise.toml"),
        include_str!("../../../examples/learners.toml"),
        "trials = 2\n[grid]\n\"world.turn_noise_max\" = [0.0, 0.1]\n\"seed\" = [1, 2]\n",
        "[[points]]\n\"evaluation.runs\" = 2\n[[points]]\n\"evaluation.runs\" = 3\n",
    ]
}

fn check_plan(text: &str) {
    match parse_plan(text, "plan.toml", &Sources::new(), None) {
        Ok(plan) => assert!(!plan.job.points.is_empty(), "a plan of no points: {text}"),
        Err(e) => one_line(&e.to_string()),
    }
}

proptest! {
    #![proptest_config(cases(128))]

    #[test]
    fn mutated_sweep_plans_are_refused_cleanly(seed in 0..4usize, e in edits()) {
        let seeds = plan_seeds();
        let text = String::from_utf8_lossy(&mutate(seeds[seed].as_bytes(), &e)).into_owned();
        check_plan(&text);
    }

    #[test]
    fn sweep_grids_of_extreme_values_are_refused_cleanly(
        keys in prop::collection::vec((0..64usize, prop::collection::vec(0..VALUES.len(), 0..4)), 1..3),
        trials in prop::option::of(0..4u64),
    ) {
        let mut text = trials.map_or(String::new(), |t| format!("trials = {t}\n"));
        text.push_str("[grid]\n");
        for (k, vs) in keys {
            let key = &config_keys()[k % config_keys().len()];
            let vs: Vec<&str> = vs.iter().map(|&v| VALUES[v]).collect();
            text.push_str(&format!("\"{key}\" = [{}]\n", vs.join(", ")));
        }
        check_plan(&text);
    }
}

// ---------------------------------------------------------------------------------------------
// analyze: CSV and TSV.

const ANALYZE_SEEDS: &[&str] = &[
    "a,b\n0,1\n1,0\n0,0\n1,1\n0,1\n1,0\n2,1\n",
    "run\tx\ty\n0\tF\tL\n0\tL\tL\n0\tF\tR\n1\tR\tF\n1\tF\tF\n1\tA\tN\n",
    "t,x,y,heading,state,state_name,explore,action,reward,policy\n0,50,63.15,0,0,none,1,R,0,1\n1,50,63.15,4.7,0,none,0,L,0,1\n2,50,63.1,4.7,2,FR,0,A,1,2\n",
    "x\n0.5\n0.25\n0.5\n1e3\n",
];

/// Every number of `v` is finite: none is `null`.
fn assert_finite(v: &serde_json::Value, input: &[u8]) {
    match v {
        serde_json::Value::Null => panic!(
            "a value that is not finite (null) for {:?}",
            String::from_utf8_lossy(input)
        ),
        serde_json::Value::Array(a) => a.iter().for_each(|x| assert_finite(x, input)),
        serde_json::Value::Object(o) => o.values().for_each(|x| assert_finite(x, input)),
        _ => {}
    }
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn mutated_analyze_tables_are_refused_cleanly(
        seed in 0..ANALYZE_SEEDS.len(),
        e in edits(),
        tsv in any::<bool>(),
        max_block in 1..5usize,
        history in 1..3usize,
        run in any::<bool>(),
    ) {
        let bytes = mutate(ANALYZE_SEEDS[seed].as_bytes(), &e);
        let opts = AnalysisOptions {
            max_block,
            history,
            run_column: run.then(|| "run".to_string()),
            ..AnalysisOptions::default()
        };
        match analyze_bytes(&bytes, "data.csv", tsv, &opts) {
            Ok(a) => {
                let _ = a.text("data.csv");
                // serde_json writes a NaN or an infinity as `null`.
                let json = serde_json::to_value(&a).expect("an analysis serialises");
                assert_finite(&json, &bytes);
            }
            Err(e) => one_line(&e.to_string()),
        }
    }

    #[test]
    fn estimator_ladder_and_shard_texts_never_panic(text in "\\PC{0,24}", pick in 0..3u8) {
        match pick {
            0 => {
                let _ = parse_estimator(&text);
            }
            1 => match parse_ladder(&text) {
                Ok(l) => assert!(!l.is_empty(), "{text:?}"),
                Err(e) => one_line(&e.to_string()),
            },
            _ => match Shard::parse(&text) {
                Ok((i, n)) => assert!(i < n || n == 0, "{text:?}: shard {i}/{n}"),
                Err(e) => one_line(&e.to_string()),
            },
        }
    }
}

// ---------------------------------------------------------------------------------------------
// records.jsonl and the report's readers: mutated valid result files.

fn invocation() -> Invocation {
    Invocation {
        command_line: vec!["entrobot".into(), "fuzz".into()],
        wall_time_s: 0.0,
    }
}

fn small_config() -> ExperimentConfig {
    let mut c = ExperimentConfig {
        seed: 7,
        ..Default::default()
    };
    c.evaluation.runs = 3;
    c.evaluation.moves = 60;
    c.learning.moves = 200;
    c
}

/// A fresh study of three trials (its `records.jsonl`) and a fresh reproduction, made once.
fn fixtures() -> &'static (tempfile::TempDir, Vec<u8>) {
    static F: OnceLock<(tempfile::TempDir, Vec<u8>)> = OnceLock::new();
    F.get_or_init(|| {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("study");
        let job = Job::study(small_config(), 3);
        let units = job.units();
        let mut p = study::prepare_new(&dir, job, Shard::whole(units)).unwrap();
        let stop = AtomicBool::new(false);
        let opts = RunOptions {
            block: 2,
            stop: &stop,
            progress: &|_| {},
        };
        study::run_units(&mut p, &opts).unwrap();
        drop(p);
        study::finish(&dir, invocation()).unwrap().commit().unwrap();
        let records = std::fs::read(dir.join("records.jsonl")).unwrap();
        write_reproduction(
            &tmp.path().join("rep"),
            &reproduce(&small_config(), 0),
            invocation(),
        )
        .unwrap();
        (tmp, records)
    })
}

fn check_records(bytes: &[u8]) {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::write(tmp.path().join("records.jsonl"), bytes).unwrap();
    let mut r = match RecordsReader::open(tmp.path()) {
        Ok(r) => r,
        Err(e) => return one_line(&e.to_string()),
    };
    loop {
        match r.next_record() {
            Ok(Some(rec)) => assert!(rec.n_policies() > 0),
            Ok(None) => break,
            Err(e) => return one_line(&e.to_string()),
        }
    }
}

const REPRODUCE_FILES: [&str; 7] = [
    "manifest.json",
    "policies.csv",
    "learning.csv",
    "trajectories.csv",
    "runs.csv",
    "summary.csv",
    "findings.json",
];

/// Copies the fixture reproduction into `to` with `file` replaced by `bytes`.
fn damaged_copy(to: &Path, file: &str, bytes: &[u8]) {
    let from = fixtures().0.path().join("rep");
    for f in REPRODUCE_FILES {
        if f == file {
            std::fs::write(to.join(f), bytes).unwrap();
        } else {
            std::fs::copy(from.join(f), to.join(f)).unwrap();
        }
    }
}

fn check_reproduce_dir(dir: &Path) {
    match ReproduceDir::read(dir) {
        Ok(r) => {
            let mut moves = 0u64;
            r.learning_moves(|m| {
                assert!(
                    [m.x, m.y, m.heading, m.reward]
                        .iter()
                        .all(|v| v.is_finite())
                );
                moves += 1;
            })
            .expect("an accepted learning.csv streams again");
            assert_eq!(moves, r.learning.moves);
            for s in &r.summary {
                for e in s.measures.iter().chain(&s.sequences) {
                    assert!(e.first.is_finite() && e.mean.is_finite());
                    assert!(e.ci95.is_none_or(f64::is_finite));
                }
            }
            ReproduceDir::read_rows(dir).expect("an accepted directory reads as rows");
        }
        Err(e) => one_line(&e.to_string()),
    }
}

proptest! {
    #![proptest_config(cases(96))]

    #[test]
    fn mutated_records_files_are_refused_cleanly(e in edits()) {
        check_records(&mutate(&fixtures().1, &e));
    }

    #[test]
    fn mutated_reproduce_files_are_refused_cleanly(file in 0..REPRODUCE_FILES.len(), e in edits()) {
        let name = REPRODUCE_FILES[file];
        let valid = std::fs::read(fixtures().0.path().join("rep").join(name)).unwrap();
        let tmp = tempfile::tempdir().unwrap();
        damaged_copy(tmp.path(), name, &mutate(&valid, &e));
        check_reproduce_dir(tmp.path());
    }
}

/// The study files with a typed reader: name and reader (errors as text).
type StudyReader = fn(&Path) -> Result<(), String>;

const STUDY_FILES: [(&str, StudyReader); 6] = [
    (files::BY_TIME, |p| stats(p, "t")),
    (files::BY_STAGE, |p| stats(p, "stage")),
    (files::FINDINGS, |p| {
        let rows = files::read_findings(p).map_err(|e| e.to_string())?;
        let finite = |v: Option<f64>| v.is_none_or(f64::is_finite);
        assert!(
            rows.iter()
                .all(|r| finite(r.fraction) && finite(r.ci_low) && finite(r.ci_high))
        );
        Ok(())
    }),
    (files::POWER, |p| {
        files::read_power(p).map(drop).map_err(|e| e.to_string())
    }),
    (files::EFFECTS_CSV, |p| {
        files::read_effects(p).map(drop).map_err(|e| e.to_string())
    }),
    (files::SUMMARY_JSON, |p| {
        files::read_summary(p).map(drop).map_err(|e| e.to_string())
    }),
];

fn stats(path: &Path, label: &str) -> Result<(), String> {
    let rows = files::read_stats(path, label).map_err(|e| e.to_string())?;
    for r in rows {
        assert!(r.mean.is_finite(), "{r:?}");
        assert!(
            [r.sd, r.ci_low, r.ci_high]
                .iter()
                .all(|v| v.is_none_or(f64::is_finite))
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(cases(96))]

    #[test]
    fn mutated_study_files_are_refused_cleanly(file in 0..STUDY_FILES.len(), e in edits()) {
        let (name, reader) = STUDY_FILES[file];
        let valid = std::fs::read(fixtures().0.path().join("study").join(name)).unwrap();
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join(name);
        std::fs::write(&path, mutate(&valid, &e)).unwrap();
        if let Err(m) = reader(&path) {
            one_line(&m);
        }
    }
}

#[test]
fn the_fixtures_are_accepted() {
    for (name, reader) in STUDY_FILES {
        reader(&fixtures().0.path().join("study").join(name)).unwrap_or_else(|e| panic!("{e}"));
    }
    check_records(&fixtures().1);
    let r = ReproduceDir::read(&fixtures().0.path().join("rep")).unwrap();
    assert_eq!(r.learning.moves, 200);
    assert!(matches!(
        Sources::new()
            .text(
                "[world]\nrobot_width = nan\n",
                Origin::File("c.toml".into())
            )
            .and_then(|s| s.validate()),
        Err(ConfigError::Range { .. } | ConfigError::Parse { .. })
    ));
}

// ---------------------------------------------------------------------------------------------
// Regression tests: inputs the fuzzing found.

/// Found by `configuration_keys_set_to_extremes_are_refused_or_run_finite`: runs of 2 or 3
/// moves (`evaluation.moves = 2`, valid) gave the block entropies of 4-blocks as NaN, and
/// `reproduce` then refused its own `summary.csv` (`H3_action_first: NaN is not finite`).
/// Runs shorter than the longest block now have no sequence measures (their columns are
/// left out, as for runs of one move).
#[test]
fn regression_runs_shorter_than_the_longest_block_are_finite_and_read_back() {
    for moves in 1..=5u64 {
        check_config_text(&format!("evaluation.moves = {moves}\n"));
        let mut c = small_config();
        c.evaluation.moves = moves;
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("r");
        write_reproduction(&dir, &reproduce(&c, 0), invocation()).unwrap();
        let r = ReproduceDir::read(&dir).unwrap_or_else(|e| panic!("moves = {moves}: {e}"));
        assert_eq!(
            r.summary[0].sequences.is_empty(),
            moves < 4,
            "moves = {moves}"
        );
    }
}

/// Found by the first CLI run of `examples/learners-base.toml`, then by
/// `configuration_keys_set_to_extremes_are_refused_or_run_finite` once it read its results
/// back: with `evaluation.policies = "checkpoints"` the final policy has `T = 0` and
/// `learning.csv` numbers the history's policies, not the checkpoints; the reader must take
/// the writer's files as they are.
#[test]
fn regression_a_checkpoints_evaluation_reads_back() {
    check_config_text("evaluation.policies = \"checkpoints\"\n");
    let mut c = small_config();
    c.evaluation.policies = entrobot_lab::EvaluatedPolicies::Checkpoints;
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("r");
    write_reproduction(&dir, &reproduce(&c, 0), invocation()).unwrap();
    let r = ReproduceDir::read(&dir).unwrap();
    assert_eq!(r.policies.last().unwrap().moves, 0);
    assert_eq!(r.learning.moves, 200);
}

/// Found by `configuration_keys_set_to_extremes_are_refused_or_run_finite` (a longer run):
/// `world.forward_noise_max = 1e308` is accepted and its `summary.csv` then holds
/// `total_reward_ci95 = inf`, which the reader refuses (issue 13, item 9). The ranges of the
/// configuration's keys (`crates/lab/src/config`) now refuse it.
#[test]
fn regression_an_extreme_noise_is_refused_or_runs_finite() {
    check_config_text("world.forward_noise_max = 1e308\n");
}
