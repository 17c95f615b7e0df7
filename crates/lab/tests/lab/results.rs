//! The results schema round trip: every file of `reproduce`, `study` and `sweep` is written
//! through `lab::results` and read back by its readers equal to what was written (the
//! answer's `effects.csv`, `power.csv` and `summary.json` object, the manifest's `trial` and
//! build, and findings.json's `comparison` included).

use std::path::Path;
use std::sync::atomic::AtomicBool;

use entrobot_lab::ExperimentConfig;
use entrobot_lab::experiment::reproduce;
use entrobot_lab::results::ReproduceDir;
use entrobot_lab::results::reproduce::{ReproduceRows, write_reproduction};
use entrobot_lab::results::study as files;
use entrobot_lab::results::table::{Table, opt_cell};
use entrobot_lab::results::{Invocation, Transaction};
use entrobot_lab::study::{
    self, Aggregator, FigureSpec, Job, JobKind, Param, Point, RecordsReader, RunOptions, Shard,
    TrialRecord,
};

fn invocation() -> Invocation {
    Invocation {
        command_line: vec!["entrobot".into(), "test".into()],
        wall_time_s: 1.5,
    }
}

fn small_config(seed: u64) -> ExperimentConfig {
    let mut c = ExperimentConfig {
        seed,
        ..Default::default()
    };
    c.evaluation.runs = 3;
    c.evaluation.moves = 300;
    c
}

/// The records of `table` as cells.
fn cells(t: &Table) -> Vec<Vec<String>> {
    t.rows()
        .iter()
        .map(|(_, r)| r.iter().map(String::from).collect())
        .collect()
}

#[test]
fn every_reproduce_file_reads_back_equal_to_its_rows() {
    let rep = reproduce(&small_config(4), 2);
    let rows = ReproduceRows::of(&rep, invocation());
    assert_eq!(rows.manifest.trial, 2);
    assert_eq!(rows.findings.trial, 2);
    assert!(rows.manifest.build.rustc.starts_with("rustc "));
    let comparison = rows.findings.comparison.clone().expect("written");
    assert!(!comparison.lines.is_empty());
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("out");
    write_reproduction(&dir, &rep, invocation()).unwrap();
    let back = ReproduceDir::read_rows(&dir).unwrap();
    assert_eq!(back, rows);
    assert!(
        !back.runs[0].sequences.is_empty(),
        "sequence measures written"
    );
    assert!(back.summary.iter().all(|s| s.measures[0].ci95.is_some()));
    // The manifest's build and trial, and findings.json's comparison, are written as such.
    let manifest: serde_json::Value =
        entrobot_lab::results::table::read_json(&dir.join("manifest.json")).unwrap();
    assert_eq!(manifest["trial"], 2);
    assert_eq!(manifest["target"], rows.manifest.build.target.as_str());
    let findings: serde_json::Value =
        entrobot_lab::results::table::read_json(&dir.join("findings.json")).unwrap();
    assert_eq!(findings["comparison"]["paper_like"], comparison.paper_like);

    // Written again from what was read, every file is the same, byte for byte.
    let again = tmp.path().join("again");
    let mut tx = Transaction::whole(&again, false).unwrap();
    back.stage(&mut tx).unwrap();
    tx.commit().unwrap();
    for name in [
        "manifest.json",
        "policies.csv",
        "learning.csv",
        "trajectories.csv",
        "runs.csv",
        "summary.csv",
        "findings.json",
    ] {
        assert_eq!(
            std::fs::read(dir.join(name)).unwrap(),
            std::fs::read(again.join(name)).unwrap(),
            "{name}"
        );
    }
}

fn run_job(dir: &Path, job: Job) {
    let units = job.units();
    let mut p = study::prepare_new(dir, job, Shard::whole(units)).unwrap();
    let stop = AtomicBool::new(false);
    let opts = RunOptions {
        block: 4,
        stop: &stop,
        progress: &|_| {},
    };
    study::run_units(&mut p, &opts).unwrap();
    drop(p);
    study::finish(dir, invocation()).unwrap().commit().unwrap();
}

/// Every record of `dir`, checked against a fresh run of its unit.
fn records(dir: &Path, job: &Job) -> Vec<TrialRecord> {
    let mut r = RecordsReader::open(dir).unwrap();
    let mut out = Vec::new();
    while let Some(rec) = r.next_record().unwrap() {
        let (p, t) = job.unit(rec.unit);
        assert_eq!(
            rec,
            TrialRecord::run(
                &job.points[p].config,
                rec.unit,
                p,
                t,
                &job.ladder(p).unwrap()
            ),
            "unit {}",
            rec.unit
        );
        out.push(rec);
    }
    assert_eq!(out.len() as u64, job.units());
    out
}

#[test]
fn every_study_file_reads_back_equal_to_its_rows() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("study");
    let job = Job::study(small_config(5), 6);
    run_job(&dir, job.clone());
    let recs = records(&dir, &job);
    let mut agg = Aggregator::new(job.points[0].config.learning.moves, job.ladder(0).unwrap());
    recs.iter().for_each(|r| agg.push(r));

    // Each table has the schema's columns and the aggregate's rows.
    let expected = [
        agg.power_effects().power_rows(),
        agg.by_time_rows(),
        agg.by_stage_rows(),
        agg.findings_rows(false),
        agg.findings_rows(true),
        agg.distribution_rows(),
        agg.final_policy_rows(),
    ];
    let schema = files::csv_files(None);
    assert_eq!(schema[0].0, files::TRIALS);
    let trials = Table::read(&dir.join(files::TRIALS)).unwrap();
    trials.expect_header(&schema[0].1).unwrap();
    assert_eq!(trials.rows().len(), 6);
    assert_eq!(schema[1].0, files::EFFECTS_CSV);
    Table::read(&dir.join(files::EFFECTS_CSV))
        .unwrap()
        .expect_header(&schema[1].1)
        .unwrap();
    assert_eq!(schema[2].0, files::POWER);
    assert_eq!(schema.len(), 2 + expected.len());
    for ((name, header), rows) in schema[2..].iter().zip(expected) {
        let t = Table::read(&dir.join(name)).unwrap();
        t.expect_header(header).unwrap();
        assert_eq!(cells(&t), rows, "{name}");
    }

    // The typed readers give the same cells back.
    for (name, label, rows) in [
        (files::BY_TIME, "t", agg.by_time_rows()),
        (files::BY_STAGE, "stage", agg.by_stage_rows()),
    ] {
        let typed: Vec<Vec<String>> = files::read_stats(&dir.join(name), label)
            .unwrap()
            .into_iter()
            .map(|r| {
                vec![
                    r.label,
                    r.measure,
                    r.trials.to_string(),
                    r.mean.to_string(),
                    opt_cell(r.sd),
                    opt_cell(r.ci_low),
                    opt_cell(r.ci_high),
                ]
            })
            .collect();
        assert_eq!(typed, rows, "{name}");
    }
    for (name, paper) in [(files::FINDINGS, false), (files::FINDINGS_PAPER_LIKE, true)] {
        let typed: Vec<Vec<String>> = files::read_findings(&dir.join(name))
            .unwrap()
            .into_iter()
            .map(|r| {
                vec![
                    r.finding,
                    r.holds.to_string(),
                    r.trials.to_string(),
                    opt_cell(r.fraction),
                    opt_cell(r.ci_low),
                    opt_cell(r.ci_high),
                    r.runs.to_string(),
                ]
            })
            .collect();
        assert_eq!(typed, agg.findings_rows(paper), "{name}");
    }
    let typed: Vec<Vec<String>> = files::read_power(&dir.join(files::POWER))
        .unwrap()
        .into_iter()
        .map(|r| {
            vec![
                r.runs.to_string(),
                r.finding,
                r.holds.to_string(),
                r.trials.to_string(),
                opt_cell(r.fraction),
                opt_cell(r.ci_low),
                opt_cell(r.ci_high),
            ]
        })
        .collect();
    assert_eq!(typed, agg.power_effects().power_rows(), "power.csv");
    assert!(!typed.is_empty());
    // effects.csv: one row per trial, each effect's value and standard error as recorded.
    let effects = files::read_effects(&dir.join(files::EFFECTS_CSV)).unwrap();
    assert_eq!(effects.len(), recs.len());
    for (row, rec) in effects.iter().zip(&recs) {
        assert_eq!(row.trial, rec.trial);
        let recorded: Vec<(Option<f64>, Option<f64>)> =
            rec.effects.iter().map(|e| (e.value, e.se)).collect();
        assert_eq!(row.effects, recorded, "trial {}", rec.trial);
    }
    let c = &job.points[0].config;
    let summary: serde_json::Value =
        entrobot_lab::results::table::read_json(&dir.join(files::SUMMARY_JSON)).unwrap();
    assert_eq!(summary, agg.summary_json(c.seed));
    // The answer object, typed, is the answer the aggregate states.
    let typed = files::read_summary(&dir.join(files::SUMMARY_JSON)).unwrap();
    assert_eq!(
        serde_json::to_value(&typed.answer).unwrap(),
        agg.summary_json(c.seed)["answer"]
    );
    assert_eq!(typed.answer.trials, 6);
    assert_eq!(typed.answer.seed, c.seed);
    assert_eq!(typed.answer.runs, c.evaluation.runs);
    assert!(typed.answer.text.len() > 1);
    assert_eq!(typed.findings.len(), 7);
    assert_eq!(
        std::fs::read_to_string(dir.join(files::SUMMARY_TXT)).unwrap(),
        agg.summary_text(c.seed, c.evaluation.runs)
    );
    let manifest: serde_json::Value =
        entrobot_lab::results::table::read_json(&dir.join("manifest.json")).unwrap();
    assert_eq!(manifest["kind"], "study");
    assert_eq!(manifest["invocation"]["wall_time_s"], 1.5);
}

#[test]
fn every_sweep_file_reads_back_equal_to_its_rows() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("sweep");
    let key = "world.turn_noise_max".to_string();
    let points: Vec<Point> = ["0.0", "0.12"]
        .iter()
        .map(|v| {
            let mut config = small_config(7);
            config.world.turn_noise_max = v.parse().unwrap();
            Point {
                params: vec![Param {
                    key: key.clone(),
                    value: v.to_string(),
                }],
                config,
            }
        })
        .collect();
    let job = Job {
        kind: JobKind::Sweep,
        trials: 3,
        points,
        figure: Some(FigureSpec {
            x: key.clone(),
            measure: "C2s".into(),
        }),
        power_ladder: Some(vec![1, 3]),
    };
    run_job(&dir, job.clone());
    let recs = records(&dir, &job);
    let keys = job.param_keys();
    let rungs = job.ladder(0).unwrap();
    assert_eq!(rungs, [1, 3]);
    let schema = files::csv_files(Some((&keys, &rungs)));
    assert_eq!(schema.len(), 5);
    for (name, header) in &schema {
        Table::read(&dir.join(name))
            .unwrap()
            .expect_header(header)
            .unwrap();
    }
    let trials = Table::read(&dir.join(files::SWEEP_TRIALS)).unwrap();
    assert_eq!(trials.rows().len(), 6);
    let points = files::read_points(&dir.join(files::POINTS), &keys).unwrap();
    let rows = cells(&points);
    assert_eq!(rows.len(), 2);
    for (p, row) in rows.iter().enumerate() {
        let mut agg = Aggregator::new(job.points[p].config.learning.moves, job.ladder(p).unwrap());
        recs.iter()
            .filter(|r| r.point == p)
            .for_each(|r| agg.push(r));
        assert_eq!(row[0], p.to_string());
        assert_eq!(row[1], job.points[p].params[0].value);
        assert_eq!(row[2], agg.trials().to_string());
        let findings = Table::read(&dir.join(files::POINT_FINDINGS)).unwrap();
        let mine: Vec<Vec<String>> = cells(&findings)
            .into_iter()
            .filter(|r| r[0] == p.to_string())
            .map(|r| r[2..].to_vec())
            .collect();
        assert_eq!(mine, agg.findings_rows(false));
        let power = Table::read(&dir.join(files::POINT_POWER)).unwrap();
        let mine: Vec<Vec<String>> = cells(&power)
            .into_iter()
            .filter(|r| r[0] == p.to_string())
            .map(|r| r[2..].to_vec())
            .collect();
        assert_eq!(mine, agg.power_effects().power_rows());
        let effects = Table::read(&dir.join(files::SWEEP_EFFECTS)).unwrap();
        let mine: Vec<Vec<String>> = cells(&effects)
            .into_iter()
            .filter(|r| r[0] == p.to_string())
            .collect();
        let point_recs: Vec<&TrialRecord> = recs.iter().filter(|r| r.point == p).collect();
        assert_eq!(mine.len(), point_recs.len());
        for (row, rec) in mine.iter().zip(point_recs) {
            assert_eq!(row[2], rec.trial.to_string());
            let recorded: Vec<String> = rec
                .effects
                .iter()
                .flat_map(|e| [opt_cell(e.value), opt_cell(e.se)])
                .collect();
            assert_eq!(row[3..], recorded[..]);
        }
    }
}
